// CsvWriter: a time series under <case>/postProcessing/, one header line then one row per
// call, the first column being the time. Each row is formatted whole and handed to the kernel
// in one write(2); should that write fail or be cut short (disk full, file size limit), the file
// is truncated back to its last complete row and a FatalError names the file. A script reading
// the file while the run goes on, or after it was killed, sees only complete lines.
//
// Restart: constructed with resumeAfter = t >= 0, an existing file with the same header keeps
// its rows up to time t (as printed) and the run appends after them; rows of the interrupted run
// after t are dropped (the trimmed file replaces the old one atomically). A missing file starts
// afresh; a file with another header is an error.
//
// Comment lines ('# ...', e.g. the probe locations of a probes file) may precede the column
// line; they are part of the header (a restarted file must have the same ones).
#pragma once

#include <filesystem>
#include <string>
#include <vector>

namespace sph::io
{

class CsvWriter
{
public:
    CsvWriter(const std::filesystem::path& file, const std::vector<std::string>& columns,
              double resumeAfter = -1.0, const std::vector<std::string>& commentLines = {});
    ~CsvWriter();
    CsvWriter(const CsvWriter&) = delete;
    CsvWriter& operator=(const CsvWriter&) = delete;

    void row(const std::vector<double>& values);
    const std::filesystem::path& path() const { return path_; }

private:
    void append(const std::string& text);

    std::filesystem::path path_;
    std::size_t columns_;
    int fd_ = -1;
};

} // namespace sph::io
