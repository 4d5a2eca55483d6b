// TimeStepLimits: the explicit stability limits for a weakly-compressible viscous fluid
// (Morris, Fox & Zhu 1997, eqs. (33)-(34); Monaghan 1992):
//   acoustic (CFL)   dt <= 0.25 h / (c0 + |v|max)
//   viscous          dt <= 0.125 h^2 / nu
//   body force       dt <= 0.25 sqrt(h / |f|)
//   artificial viscosity (Monaghan 1992, when zeta1 or zeta2 > 0 are set here)
//                    dt <= 0.3 h / (c0 + 0.6 (zeta1 c0 + zeta2 2 |v|max)),
//                    2 |v|max standing for max_j |h psi_ij| (|v_ij| <= 2 |v|max, h/r ~ 1)
// The time step is safetyFactor times the smallest of these (safetyFactor 1: the published
// coefficients, which already carry their own margin). For a solid, c0 is the fastest signal,
// the longitudinal wave speed.
#pragma once

#include "sph/core/Types.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

namespace sph
{

struct TimeStepLimits
{
    Real h = 0;
    Real c0 = 0;
    Real nu = 0;             // kinematic viscosity (0: no viscous limit)
    Real bodyForce = 0;      // |f| (0: no force limit)
    Real avZeta1 = 0;        // artificial viscosity coefficients (0, 0: no such limit)
    Real avZeta2 = 0;

    Real acoustic(Real maxSpeed) const { return 0.25 * h / (c0 + maxSpeed); }
    Real viscous() const
    {
        return nu > 0 ? 0.125 * h * h / nu : std::numeric_limits<Real>::infinity();
    }
    Real force() const
    {
        return bodyForce > 0 ? 0.25 * std::sqrt(h / bodyForce)
                             : std::numeric_limits<Real>::infinity();
    }
    Real artificialViscosity(Real maxSpeed) const
    {
        if (avZeta1 <= 0 && avZeta2 <= 0) return std::numeric_limits<Real>::infinity();
        return 0.3 * h / (c0 + 0.6 * (avZeta1 * c0 + avZeta2 * 2.0 * maxSpeed));
    }
    Real stable(Real maxSpeed) const
    {
        return std::min({acoustic(maxSpeed), viscous(), force(), artificialViscosity(maxSpeed)});
    }

    // Which limit decides, for the log.
    std::string deciding(Real maxSpeed) const
    {
        const Real a = acoustic(maxSpeed), v = viscous(), f = force();
        const Real av = artificialViscosity(maxSpeed);
        if (av < a && av <= v && av <= f) return "artificial viscosity";
        if (a <= v && a <= f) return "acoustic";
        return v <= f ? "viscous" : "body force";
    }
};

} // namespace sph
