// ElasticMaterial: an isotropic linear-elastic solid given by its density, Young's modulus E and
// Poisson's ratio nu (seed paper §2.2):
//   bulk modulus   K  = E / (3 (1 - 2 nu))      (eq. 13: K = rho0 c0^2, so c0 = sqrt(K / rho0))
//   shear modulus  mu = E / (2 (1 + nu))        (eq. 11)
//   longitudinal (P-) wave speed  cL = sqrt((K + 4 mu / 3) / rho0) > c0: the fastest signal,
//   used by the time-step limit.
// nu must lie in [0, 0.5): at 0.5 the bulk modulus, and so c0, is infinite (an incompressible
// solid that a weakly-compressible model cannot represent); below 0 is auxetic, outside the
// cases this code was validated on.
//
// Usage (constant/solidProperties):
//   rho0   1;        // [kg/m^3] reference density, > 0
//   E      1e7;      // [Pa] Young's modulus, > 0
//   nu     0.4;      // Poisson's ratio, 0 <= nu < 0.5
#pragma once

#include "sph/core/Format.hpp"
#include "sph/eos/LinearSolid.hpp"
#include "sph/io/Dictionary.hpp"

#include <cmath>

namespace sph::solid
{

struct ElasticMaterial
{
    Real rho0 = 0, E = 0, nu = 0;

    static ElasticMaterial read(const io::Dictionary& d)
    {
        d.allowKeys({"rho0", "E", "nu"});
        ElasticMaterial m;
        m.rho0 = d.getPositive("rho0");
        m.E = d.getPositive("E");
        m.nu = d.get<double>("nu");
        if (!(m.nu < 0.5))
            d.fatal("nu", "Poisson's ratio nu = " + str(m.nu) +
                              " must be below 0.5: at 0.5 the bulk modulus E / (3 (1 - 2 nu)) is "
                              "infinite (incompressible), above it negative");
        if (!(m.nu >= 0.0))
            d.fatal("nu", "Poisson's ratio nu = " + str(m.nu) +
                              " is negative (auxetic); sphSuite's solid needs 0 <= nu < 0.5");
        return m;
    }

    Real bulkModulus() const { return E / (3.0 * (1.0 - 2.0 * nu)); }
    Real shearModulus() const { return E / (2.0 * (1.0 + nu)); }
    Real c0() const { return std::sqrt(bulkModulus() / rho0); }
    Real longitudinalSpeed() const
    {
        return std::sqrt((bulkModulus() + 4.0 * shearModulus() / 3.0) / rho0);
    }
    eos::LinearSolid eos() const { return eos::LinearSolid(rho0, c0()); }
};

} // namespace sph::solid
