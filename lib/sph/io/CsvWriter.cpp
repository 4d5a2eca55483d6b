#include "sph/io/CsvWriter.hpp"

#include "sph/core/FatalError.hpp"

#include <cstdio>
#include <sstream>

namespace sph::io
{

CsvWriter::CsvWriter(const std::filesystem::path& file, const std::vector<std::string>& columns)
    : path_(file), columns_(columns.size())
{
    std::error_code ec;
    std::filesystem::create_directories(file.parent_path(), ec);
    out_.open(file, std::ios::trunc);
    if (!out_) throw FatalError("cannot write " + file.string());
    std::string header;
    for (const auto& c : columns) header += (header.empty() ? "" : ",") + c;
    out_ << header << '\n' << std::flush;
}

void CsvWriter::row(const std::vector<double>& values)
{
    if (values.size() != columns_)
        throw FatalError("CsvWriter: row of " + std::to_string(values.size()) + " values for " +
                         std::to_string(columns_) + " columns in " + path_.string());
    // Build the line first and write it in one call: no half rows on disk.
    std::string line;
    char buf[32];
    for (std::size_t k = 0; k < values.size(); ++k)
    {
        std::snprintf(buf, sizeof buf, "%.10g", values[k]);
        if (k) line += ',';
        line += buf;
    }
    line += '\n';
    out_ << line << std::flush;
    if (!out_) throw FatalError("writing " + path_.string() + " failed (disk full?)");
}

} // namespace sph::io
