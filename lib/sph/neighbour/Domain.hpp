// Domain: the box the particles live in, with the axes along which it is periodic.
// Periodic axes wrap positions into [lower, upper) and use the minimum-image separation
// (no copies of particles are made). Along non-periodic axes the box is only informative:
// walls and ghost particles are handled by the boundary conditions.
#pragma once

#include "sph/core/Types.hpp"

#include <array>
#include <cmath>

namespace sph
{

template <int Dim>
struct Domain
{
    Vec<Dim> lower = Vec<Dim>::Zero();
    Vec<Dim> upper = Vec<Dim>::Zero();
    std::array<bool, Dim> periodic{};

    static Domain box(const Vec<Dim>& lo, const Vec<Dim>& hi, std::array<bool, Dim> periodicAxes)
    {
        Domain d;
        d.lower = lo;
        d.upper = hi;
        d.periodic = periodicAxes;
        return d;
    }

    Real length(int axis) const { return upper[axis] - lower[axis]; }

    // r_i - r_j with the minimum image along periodic axes.
    Vec<Dim> separation(const Vec<Dim>& xi, const Vec<Dim>& xj) const
    {
        Vec<Dim> r = xi - xj;
        for (int a = 0; a < Dim; ++a)
        {
            if (!periodic[a]) continue;
            const Real L = length(a);
            if (r[a] > 0.5 * L) r[a] -= L;
            else if (r[a] < -0.5 * L) r[a] += L;
        }
        return r;
    }

    // Bring a position back into [lower, upper) along periodic axes.
    void wrap(Vec<Dim>& x) const
    {
        for (int a = 0; a < Dim; ++a)
        {
            if (!periodic[a]) continue;
            const Real L = length(a);
            if (x[a] < lower[a] || x[a] >= upper[a])
            {
                x[a] = lower[a] + (x[a] - lower[a]) - L * std::floor((x[a] - lower[a]) / L);
                if (x[a] >= upper[a]) x[a] = lower[a];  // round-off at the upper edge
            }
        }
    }
};

} // namespace sph
