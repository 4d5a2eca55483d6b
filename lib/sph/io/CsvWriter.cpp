#include "sph/io/CsvWriter.hpp"

#include "sph/core/FatalError.hpp"
#include "sph/io/VtpWriter.hpp"

#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fcntl.h>
#include <fstream>
#include <sstream>
#include <unistd.h>

namespace sph::io
{

namespace
{
std::string formatValue(double v)
{
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.10g", v);
    return buf;
}
} // namespace

CsvWriter::CsvWriter(const std::filesystem::path& file, const std::vector<std::string>& columns,
                     double resumeAfter, const std::vector<std::string>& commentLines)
    : path_(file), columns_(columns.size())
{
    std::error_code ec;
    std::filesystem::create_directories(file.parent_path(), ec);
    std::string header;
    for (const auto& c : commentLines) header += "# " + c + '\n';
    std::string columnLine;
    for (const auto& c : columns) columnLine += (columnLine.empty() ? "" : ",") + c;
    header += columnLine + '\n';

    bool fresh = true;
    if (resumeAfter >= 0 && std::filesystem::exists(file, ec))
    {
        // Keep the header and the rows up to the restart time, as they were printed.
        std::ifstream in(file, std::ios::binary);
        std::string line, kept;
        for (std::size_t k = 0; k <= commentLines.size(); ++k)
        {
            if (!std::getline(in, line)) line.clear();
            kept += line + '\n';
        }
        if (kept != header)
            throw FatalError(file.string(), 1, "",
                             "this monitor file has other columns than the run writes (" +
                                 columnLine + "): move it away to restart");
        const double limit = std::strtod(formatValue(resumeAfter).c_str(), nullptr);
        while (std::getline(in, line))
        {
            if (in.eof()) break;  // a last line without its newline is not a complete row
            char* end = nullptr;
            const double t = std::strtod(line.c_str(), &end);
            if (end == line.c_str() || t > limit) break;
            kept += line + '\n';
        }
        VtpWriter::writeFileAtomically(file, kept);
        fresh = false;
    }
    fd_ = ::open(file.c_str(), O_WRONLY | O_CREAT | O_APPEND | O_CLOEXEC | (fresh ? O_TRUNC : 0),
                 0644);
    if (fd_ < 0) throw FatalError("cannot write " + file.string() + ": " + std::strerror(errno));
    if (fresh) append(header);
}

CsvWriter::~CsvWriter()
{
    if (fd_ >= 0) ::close(fd_);
}

void CsvWriter::append(const std::string& text)
{
    const off_t before = ::lseek(fd_, 0, SEEK_END);
    std::size_t done = 0;
    while (done < text.size())
    {
        const ssize_t n = ::write(fd_, text.data() + done, text.size() - done);
        if (n < 0 && errno == EINTR) continue;
        if (n <= 0)
        {
            const std::string why = n < 0 ? std::strerror(errno) : "nothing written";
            if (before >= 0 && ::ftruncate(fd_, before) != 0) { /* nothing more to do */ }
            throw FatalError("writing " + path_.string() + " failed (" + why +
                             "; disk full or file size limit?); its complete rows are kept");
        }
        done += static_cast<std::size_t>(n);
    }
}

void CsvWriter::row(const std::vector<double>& values)
{
    if (values.size() != columns_)
        throw FatalError("CsvWriter: row of " + std::to_string(values.size()) + " values for " +
                         std::to_string(columns_) + " columns in " + path_.string());
    // Build the line first and write it in one call: no half rows on disk.
    std::string line;
    for (std::size_t k = 0; k < values.size(); ++k)
    {
        if (k) line += ',';
        line += formatValue(values[k]);
    }
    line += '\n';
    append(line);
}

} // namespace sph::io
