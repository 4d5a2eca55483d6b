// str(x): a number as a user reads it in a message (%g: 1e-06, 0.004, 12.5), not
// std::to_string's fixed six decimals.
#pragma once

#include <cstdio>
#include <string>

namespace sph
{

inline std::string str(double x)
{
    char b[32];
    std::snprintf(b, sizeof b, "%g", x);
    return b;
}

} // namespace sph
