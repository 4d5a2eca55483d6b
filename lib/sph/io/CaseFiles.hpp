// CaseFiles: the dictionaries of one case folder (system/controlDict, system/sphSchemes,
// constant/...), each read once on first use and kept for the run.
#pragma once

#include "sph/io/Dictionary.hpp"

#include <filesystem>
#include <map>
#include <string>

namespace sph::io
{

class CaseFiles
{
public:
    explicit CaseFiles(std::filesystem::path caseDir) : dir_(std::move(caseDir)) {}

    const std::filesystem::path& dir() const { return dir_; }
    // The case's name: its folder name (used for output file names).
    std::string name() const
    {
        auto p = std::filesystem::absolute(dir_).lexically_normal();
        if (p.filename().empty()) p = p.parent_path();
        return p.filename().string();
    }

    // The dictionary at 'relativePath' (e.g. "system/controlDict"); read on first use.
    const Dictionary& dict(const std::string& relativePath)
    {
        auto it = cache_.find(relativePath);
        if (it == cache_.end())
            it = cache_.emplace(relativePath, Dictionary::fromFile(dir_ / relativePath)).first;
        return it->second;
    }

private:
    std::filesystem::path dir_;
    std::map<std::string, Dictionary> cache_;
};

} // namespace sph::io
