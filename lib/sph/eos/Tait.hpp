// Tait: the weakly-compressible equation of state of the seed paper, eqs. (7)-(8),
//   p = p0 + K [ (rho / rho0)^Gamma - 1 ],   K = rho0 c0^2 / Gamma,
// with its inverse (used to start a column in hydrostatic balance).
//
// Usage (constant/equationOfState):
//   equationOfState Tait;  c0 0.01;  gamma 7;  p0 0;   // rho0 from transportProperties
#pragma once

#include "sph/core/Types.hpp"

#include <cmath>

namespace sph::eos
{

class Tait
{
public:
    static constexpr const char* name = "Tait";

    Tait(Real rho0, Real c0, Real gamma, Real p0)
        : rho0_(rho0), c0_(c0), gamma_(gamma), p0_(p0), K_(rho0 * c0 * c0 / gamma),
          integerGamma_(gamma == std::floor(gamma) && gamma >= 1 && gamma <= 16
                            ? static_cast<int>(gamma)
                            : 0)
    {
    }

    Real pressure(Real rho) const { return p0_ + K_ * (power(rho / rho0_) - 1.0); }

    // rho such that pressure(rho) = p.
    Real density(Real p) const { return rho0_ * std::pow(1.0 + (p - p0_) / K_, 1.0 / gamma_); }

    // Local sound speed c = sqrt(dp/drho) = c0 (rho/rho0)^((Gamma-1)/2).
    Real soundSpeed(Real rho) const { return c0_ * std::pow(rho / rho0_, 0.5 * (gamma_ - 1.0)); }

    Real rho0() const { return rho0_; }
    Real c0() const { return c0_; }
    Real gamma() const { return gamma_; }
    Real p0() const { return p0_; }
    Real bulkModulus() const { return K_; }

private:
    // (rho/rho0)^Gamma; for a whole Gamma (7 for water) by squaring, several times cheaper than
    // std::pow, which was 2% of a dam-break run.
    Real power(Real ratio) const
    {
        if (integerGamma_ == 0) return std::pow(ratio, gamma_);
        Real result = 1.0, base = ratio;
        for (int e = integerGamma_; e > 0; e >>= 1)
        {
            if (e & 1) result *= base;
            base *= base;
        }
        return result;
    }

    Real rho0_, c0_, gamma_, p0_, K_;
    int integerGamma_;  // 0: Gamma is not a whole number
};

} // namespace sph::eos
