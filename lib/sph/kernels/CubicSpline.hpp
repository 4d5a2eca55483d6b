// CubicSpline: the cubic B-spline smoothing function W(r, h) of Monaghan & Lattanzio (1985),
// the kernel of the seed paper (§2, ref. [6]); support radius 2h.
//
//   q = r / h,  W = sigma_d / h^d * { 1 - 3/2 q^2 + 3/4 q^3   0 <= q < 1
//                                   { 1/4 (2 - q)^3           1 <= q < 2
//                                   { 0                       q >= 2
//   sigma_1 = 2/3, sigma_2 = 10 / (7 pi), sigma_3 = 1 / pi.
//
// grad_i W_ij = dW/dr (r_ij / r), dW/dr <= 0, so r_ij . grad_i W_ij <= 0 (PHYSICS-NOTES sign
// convention). Constants are precomputed once per h: the hot loop does a few multiplies.
//
// Usage (system/sphSchemes):  kernel cubicSpline;  smoothingLengthRatio 1.3;  // h = 1.3 dx
#pragma once

#include "sph/core/Types.hpp"

#include <cmath>

namespace sph::kernels
{

template <int Dim>
class CubicSpline
{
public:
    static constexpr const char* name = "cubicSpline";
    static constexpr int dim = Dim;
    static constexpr Real supportFactor = 2.0;  // support radius = 2 h

    explicit CubicSpline(Real h)
        : h_(h), invH_(1.0 / h), norm_(sigma() / std::pow(h, Dim)),
          gradNorm_(sigma() / std::pow(h, Dim + 1))
    {
    }

    Real h() const { return h_; }
    Real support() const { return supportFactor * h_; }

    Real value(Real r) const
    {
        const Real q = r * invH_;
        if (q < 1.0) return norm_ * (1.0 - q * q * (1.5 - 0.75 * q));
        if (q < 2.0)
        {
            const Real t = 2.0 - q;
            return norm_ * 0.25 * t * t * t;
        }
        return 0.0;
    }

    // dW/dr (negative inside the support).
    Real derivative(Real r) const
    {
        const Real q = r * invH_;
        if (q < 1.0) return gradNorm_ * q * (-3.0 + 2.25 * q);
        if (q < 2.0)
        {
            const Real t = 2.0 - q;
            return -gradNorm_ * 0.75 * t * t;
        }
        return 0.0;
    }

    // grad_i W(|r_ij|) for the separation r_ij = r_i - r_j of length r > 0.
    Vec<Dim> gradient(const Vec<Dim>& rij, Real r) const
    {
        return rij * (derivative(r) / r);
    }

    static constexpr Real sigma()
    {
        if constexpr (Dim == 1) return 2.0 / 3.0;
        else if constexpr (Dim == 2) return 10.0 / (7.0 * M_PI);
        else return 1.0 / M_PI;
    }

private:
    Real h_;
    Real invH_;
    Real norm_;      // sigma / h^d
    Real gradNorm_;  // sigma / h^(d+1)
};

} // namespace sph::kernels
