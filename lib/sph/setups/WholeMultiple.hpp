// wholeMultiple: a length of a case's geometry must hold a whole number of particle spacings,
// or the lattice would not fit it. Returns that number; otherwise an error at 'reportKey'.
#pragma once

#include "sph/core/Format.hpp"
#include "sph/io/Dictionary.hpp"

#include <cmath>
#include <string>

namespace sph::setups
{

inline int wholeMultiple(const io::Dictionary& d, const std::string& reportKey,
                         const std::string& name, Real size, Real dx)
{
    const double n = size / dx, rounded = std::round(n);
    if (std::abs(n - rounded) > 1e-6 * rounded)
        d.fatal(reportKey, name + " / dx = " + str(n) + " must be a whole number of particle spacings");
    return static_cast<int>(rounded);
}

} // namespace sph::setups
