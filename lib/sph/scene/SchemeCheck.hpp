// SchemeCheck: the words of system/sphSchemes must match what the application was compiled
// with (its Model). A mismatch stops the run with a message naming the file, line, key, what
// the program has and what the case asked for, in the spirit of OpenFOAM's
// "Unknown type X. Valid types are: (...)".
#pragma once

#include "sph/io/Dictionary.hpp"

#include <string>
#include <vector>

namespace sph
{

// 'key' must be present and equal to one of 'compiled'.
inline void checkSchemeWord(const io::Dictionary& schemes, const std::string& program,
                            const std::string& key, const std::vector<std::string>& compiled)
{
    const std::string asked = schemes.get<std::string>(key);
    for (const auto& c : compiled)
        if (c == asked) return;
    std::string valid, offered;
    for (std::size_t k = 0; k < compiled.size(); ++k)
    {
        valid += (k == 0 ? "" : " ") + compiled[k];
        offered += (k == 0 ? "" : (k + 1 == compiled.size() ? " or " : ", ")) + compiled[k];
    }
    schemes.fatal(key, program + (compiled.size() > 1 ? " offers " : " was compiled with ") + key +
                           " " + offered + "; the case asks for '" + asked + "'. Valid: (" +
                           valid + ")");
}

} // namespace sph
