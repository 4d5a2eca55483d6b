// The first bending mode of a clamped-free beam (Euler-Bernoulli, k L = 1.875; Gray, Monaghan &
// Swift 2001 §6.1): the transverse velocity at distance s from the clamp of a beam of length L
// whose free end moves with 'tip':
//   v(s) = tip [M (cos ks - cosh ks) - N (sin ks - sinh ks)] / Q,   k = 1.875 / L,
//   M = sin kL + sinh kL, N = cos kL + cosh kL, Q = 2 (cos kL sinh kL - sin kL cosh kL)
// (v(L) = tip). The oscillating plate's start (oscillatingPlateSPH) and geometryDict's
// 'modeShape' (solidSPH) both take it from here, so they start from the same bits.
#pragma once

#include "sph/core/Types.hpp"

#include <cmath>

namespace sph::geometry
{

constexpr Real cantileverKL = 1.875;  // first clamped-free mode (1.8751...)

// 'tip': a speed or a velocity vector (Eigen), scaled by the mode's shape at s.
template <class Velocity>
Velocity cantileverModeVelocity(const Velocity& tip, Real s, Real length)
{
    const Real K = cantileverKL / length, a = cantileverKL;
    const Real M = std::sin(a) + std::sinh(a), N = std::cos(a) + std::cosh(a);
    const Real Q = 2.0 * (std::cos(a) * std::sinh(a) - std::sin(a) * std::cosh(a));
    return tip *
           (M * (std::cos(K * s) - std::cosh(K * s)) - N * (std::sin(K * s) - std::sinh(K * s))) /
           Q;
}

} // namespace sph::geometry
