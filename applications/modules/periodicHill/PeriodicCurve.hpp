// PeriodicCurve: points spaced evenly by arc length along a wall y = f(x) that is periodic in x
// with period L, or along a curve parallel to it at a normal distance 'offset' (positive = below,
// into the wall). This is how the boundary particles of a curved wall are laid: the interface
// layer on the wall itself, each wall layer on the parallel curve one spacing further in, each
// resampled by its own arc length so the spacing along every layer is the same (seed §4.2 asks
// for interface particles on the surface and wall particles filling the kernel support).
// Offsetting is exact as long as |offset| stays below the smallest radius of curvature of the
// convex parts (1.3 h at the periodic hill's crest; the layers reach 3 dx at most).
#pragma once

#include "sph/core/Types.hpp"

#include <cmath>
#include <cstddef>
#include <functional>
#include <vector>

namespace sph::modules
{

struct CurvePoint
{
    Vec<2> x;        // position (x wrapped into [0, L))
    Vec<2> normal;   // unit normal of the wall, pointing up, out of the wall into the fluid
};

// 'height' and 'slope' give f and f'; 'samples' is the resolution of the dense polyline the arc
// length is measured on (its error is O(samples^-2) of the curve length).
inline std::vector<CurvePoint> evenlySpacedAlong(const std::function<Real(Real)>& height,
                                                 const std::function<Real(Real)>& slope,
                                                 Real period, Real offset, Real spacing,
                                                 std::size_t samples = 20000)
{
    std::vector<CurvePoint> dense(samples + 1);
    for (std::size_t k = 0; k <= samples; ++k)
    {
        const Real x = period * Real(k) / Real(samples);
        const Real s = slope(x);
        const Vec<2> n = Vec<2>(-s, 1.0) / std::sqrt(1.0 + s * s);
        dense[k] = {Vec<2>(x, height(x)) - offset * n, n};
    }
    std::vector<Real> arc(samples + 1, 0.0);
    for (std::size_t k = 1; k <= samples; ++k) arc[k] = arc[k - 1] + (dense[k].x - dense[k - 1].x).norm();
    const Real total = arc[samples];
    const std::size_t count = std::max<std::size_t>(1, std::lround(total / spacing));
    const Real ds = total / Real(count);

    std::vector<CurvePoint> points;
    points.reserve(count);
    std::size_t k = 0;
    for (std::size_t i = 0; i < count; ++i)
    {
        const Real s = i * ds;
        while (arc[k + 1] < s) ++k;
        const Real t = (s - arc[k]) / (arc[k + 1] - arc[k]);
        CurvePoint p;
        p.x = (1 - t) * dense[k].x + t * dense[k + 1].x;
        p.normal = ((1 - t) * dense[k].normal + t * dense[k + 1].normal).normalized();
        p.x[0] = std::fmod(p.x[0], period);
        if (p.x[0] < 0) p.x[0] += period;
        points.push_back(p);
    }
    return points;
}

} // namespace sph::modules
