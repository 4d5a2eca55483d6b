#include "sph/core/FatalError.hpp"

namespace sph
{

namespace
{
std::string locate(const std::string& file, int line, const std::string& key,
                   const std::string& message)
{
    std::string where = "--> sphSuite FATAL ERROR";
    if (!file.empty())
    {
        where += " in file \"" + file + "\"";
        if (line > 0) where += ", line " + std::to_string(line);
    }
    if (!key.empty()) where += ", key '" + key + "'";
    return where + ":\n    " + message;
}
} // namespace

FatalError::FatalError(const std::string& message)
    : std::runtime_error("--> sphSuite FATAL ERROR:\n    " + message), reason_(message)
{
}

FatalError::FatalError(const std::string& file, int line, const std::string& key,
                       const std::string& message)
    : std::runtime_error(locate(file, line, key, message)), file_(file), line_(line), key_(key),
      reason_(message)
{
}

} // namespace sph
