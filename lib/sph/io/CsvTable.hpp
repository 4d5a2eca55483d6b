// CsvTable: a numeric CSV with a header line (the files CsvWriter and the OpenFOAM reference
// scripts write), read whole. Columns are looked up by name, as numbers or as text; a missing
// column, a short row or (in a numeric column) a field that is not a number is an error naming
// the file and line. 'nan' reads as NaN.
#pragma once

#include "sph/core/FatalError.hpp"

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace sph::io
{

class CsvTable
{
public:
    explicit CsvTable(const std::filesystem::path& file) : file_(file)
    {
        std::ifstream in(file);
        if (!in) throw FatalError(file.string(), 0, "", "cannot open the CSV file");
        std::string line;
        if (!std::getline(in, line)) throw FatalError(file.string(), 1, "", "empty file: no header");
        columns_ = split(line);
        int n = 1;
        while (std::getline(in, line))
        {
            ++n;
            if (line.empty()) continue;
            const auto fields = split(line);
            if (fields.size() != columns_.size())
                throw FatalError(file.string(), n, "",
                                 "expected " + std::to_string(columns_.size()) + " fields, found " +
                                     std::to_string(fields.size()) + " (truncated file?)");
            rows_.push_back(fields);
            lines_.push_back(n);
        }
    }

    std::size_t rows() const { return rows_.size(); }
    // The column called 'name'.
    std::vector<double> column(const std::string& name) const
    {
        const std::size_t c = index(name);
        std::vector<double> out;
        for (std::size_t r = 0; r < rows_.size(); ++r)
        {
            const std::string& f = rows_[r][c];
            char* end = nullptr;
            const double v = std::strtod(f.c_str(), &end);
            if (f.empty() || end != f.c_str() + f.size())
                throw FatalError(file_.string(), lines_[r], name, "'" + f + "' is not a number");
            out.push_back(v);
        }
        return out;
    }
    std::vector<std::string> textColumn(const std::string& name) const
    {
        const std::size_t c = index(name);
        std::vector<std::string> out;
        for (const auto& r : rows_) out.push_back(r[c]);
        return out;
    }

private:
    std::size_t index(const std::string& name) const
    {
        for (std::size_t c = 0; c < columns_.size(); ++c)
            if (columns_[c] == name) return c;
        throw FatalError(file_.string(), 1, name, "no column '" + name + "' in the header");
    }

    static std::vector<std::string> split(const std::string& line)
    {
        std::vector<std::string> out;
        std::stringstream s(line);
        std::string f;
        while (std::getline(s, f, ',')) out.push_back(f);
        if (!line.empty() && line.back() == ',') out.emplace_back();
        return out;
    }

    std::filesystem::path file_;
    std::vector<std::string> columns_;
    std::vector<std::vector<std::string>> rows_;
    std::vector<int> lines_;
};

} // namespace sph::io
