// LinearSolid: the equation of state of the elastic solid, seed paper eqs. (12)-(13),
//   p = c0^2 (rho - rho0),   K = rho0 c0^2,
// so c0 = sqrt(K / rho0) is the bulk sound speed (the longitudinal wave speed of the solid,
// sqrt((K + 4 mu / 3) / rho0), is larger; see solid/ElasticMaterial).
// The compression work per unit mass it stores, int_rho0^rho p / rho'^2 d rho', is
//   e(rho) = c0^2 (ln(rho / rho0) + rho0 / rho - 1)   (>= 0, second order in rho - rho0).
//
// Usage: built from constant/solidProperties (rho0, E, nu) by ElasticMaterial.
#pragma once

#include "sph/core/Types.hpp"

#include <cmath>

namespace sph::eos
{

class LinearSolid
{
public:
    static constexpr const char* name = "linear";

    LinearSolid(Real rho0, Real c0) : rho0_(rho0), c0_(c0), c02_(c0 * c0) {}

    Real pressure(Real rho) const { return c02_ * (rho - rho0_); }
    Real density(Real p) const { return rho0_ + p / c02_; }
    // Stored compression energy per unit mass.
    Real energyPerMass(Real rho) const
    {
        return c02_ * (std::log(rho / rho0_) + rho0_ / rho - 1.0);
    }

    Real rho0() const { return rho0_; }
    Real c0() const { return c0_; }
    Real bulkModulus() const { return rho0_ * c02_; }  // eq. (13)

private:
    Real rho0_, c0_, c02_;
};

} // namespace sph::eos
