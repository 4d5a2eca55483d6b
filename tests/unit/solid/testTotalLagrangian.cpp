// The total-Lagrangian elastic solid (solid/TotalLagrangianSolid.hpp): a uniform stretch gives
// the exact F and St Venant-Kirchhoff P everywhere and no net force away from the surfaces;
// linear momentum is conserved to round-off on a random cloud (viscosity on); the elastic force
// is minus the derivative of the discrete strain energy (central finite differences); the
// artificial viscosity only removes energy, and a step conserves the energy it does not remove.
#define BOOST_TEST_MODULE testTotalLagrangian
#include <boost/test/unit_test.hpp>

#include "TotalLagrangianChecks.hpp"

#include <cmath>
#include <random>

using namespace sph;
using namespace tlchecks;
using Solid = SolidOf<2>;

BOOST_AUTO_TEST_CASE(uniformStretchGivesExactStressAndNoForceInside)
{
    auto s = cloud<2>(20, 0.0);
    Tensor<2> F0;
    F0 << 1.02, 0.01, -0.005, 0.99;
    for (std::size_t i = 0; i < s.size(); ++i) s.positions()[i] = F0 * s.referencePositions()[i];
    s.refresh();
    const auto p = properties<2>();
    const Tensor<2> E = 0.5 * (F0.transpose() * F0 - Tensor<2>::Identity());
    const Tensor<2> P0 = F0 * (p.lambda * E.trace() * Tensor<2>::Identity() + 2 * p.mu * E);
    // B0 differs from the lattice's within one support of a surface, so the net force is zero
    // two supports in
    const Real reach = 2 * 2.6 * dx;
    int inside = 0;
    for (std::size_t i = 0; i < s.size(); ++i)
    {
        // exact everywhere, the surfaces included (the kernel correction)
        BOOST_CHECK_SMALL((s.deformationGradient(i) - F0).cwiseAbs().maxCoeff(), 1e-12);
        BOOST_CHECK_SMALL((s.firstPiola(i) - P0).cwiseAbs().maxCoeff(), 1e-6 * P0.norm());
        const Vec<2>& X = s.referencePositions()[i];
        if (X.minCoeff() > reach && X.maxCoeff() < 19 * dx - reach)
        {
            ++inside;
            // P / dx / rho0 is the scale of one pair's contribution
            BOOST_CHECK_SMALL(s.accelerations()[i].norm(), 1e-10 * P0.norm() / dx / p.rho0);
        }
    }
    BOOST_CHECK_EQUAL(inside, 64);
    // and the surfaces are pulled back: the right-hand column is accelerated towards -x
    BOOST_CHECK_LT(s.accelerations()[s.size() - 10][0], 0.0);
}

BOOST_AUTO_TEST_CASE(linearMomentumIsConservedOnARandomCloud)
{
    auto s = cloud<2>(12, 0.3, 1.0);
    deform<2>(s, 0.1);
    checkLinearMomentum<2>(s);
}

BOOST_AUTO_TEST_CASE(elasticForceIsMinusTheStrainEnergysDerivative)
{
    auto s = cloud<2>(10, 0.3);
    deform<2>(s, 0.2);
    checkForceIsMinusEnergyDerivative<2>(s, {0, 13, 44, 57, 99}, 0.1);  // V0 = 1e-4 m^2
}

BOOST_AUTO_TEST_CASE(energyIsConservedWithoutViscosityAndOnlyFallsWithIt)
{
    checkEnergyBalance<2>(10, 2000);
}

// A checkpoint's state (positions, velocities, the step's accelerations: their viscous part used
// the half-step velocity) restored into a fresh solid continues bit-identically; recomputing the
// accelerations from the full-step velocity instead (refresh()) does not, which is why the
// checkpoint holds them.
BOOST_AUTO_TEST_CASE(restoredStateContinuesBitIdentically)
{
    Solid a = cloud<2>(8, 0.2, 1.0);
    deform<2>(a, 0.05, 1);
    for (int k = 0; k < 20; ++k) a.step(2e-5);
    Solid b = cloud<2>(8, 0.2, 1.0), c = cloud<2>(8, 0.2, 1.0);
    b.restore(a.positions(), a.velocities(), a.accelerations(), a.viscousAccelerations());
    c.positions() = a.positions();
    c.velocities() = a.velocities();
    c.refresh();
    Real powerA = 0, powerB = 0, powerC = 0;
    for (int k = 0; k < 20; ++k)
    {
        powerA += a.step(2e-5);
        powerB += b.step(2e-5);
        powerC += c.step(2e-5);
    }
    BOOST_CHECK(a.positions() == b.positions());
    BOOST_CHECK(a.velocities() == b.velocities());
    BOOST_CHECK_EQUAL(powerA, powerB);
    BOOST_CHECK(a.velocities() != c.velocities());
    BOOST_CHECK_NE(powerA, powerC);
}
