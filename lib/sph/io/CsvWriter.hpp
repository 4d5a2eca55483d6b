// CsvWriter: a time series under <case>/postProcessing/, one header line then one row per
// call. Each row is written whole and flushed, so a script reading the file while the run
// goes on (or after it was killed) sees only complete lines.
#pragma once

#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

namespace sph::io
{

class CsvWriter
{
public:
    CsvWriter(const std::filesystem::path& file, const std::vector<std::string>& columns);

    void row(const std::vector<double>& values);
    const std::filesystem::path& path() const { return path_; }

private:
    std::filesystem::path path_;
    std::size_t columns_;
    std::ofstream out_;
};

} // namespace sph::io
