// The total-Lagrangian elastic solid (solid/TotalLagrangianSolid.hpp): a uniform stretch gives
// the exact F and St Venant-Kirchhoff P everywhere and no net force away from the surfaces;
// linear momentum is conserved to round-off on a random cloud (viscosity on); the elastic force
// is minus the derivative of the discrete strain energy (central finite differences); the
// artificial viscosity only removes energy, and a step conserves the energy it does not remove.
#define BOOST_TEST_MODULE testTotalLagrangian
#include <boost/test/unit_test.hpp>

#include "sph/kernels/CubicSpline.hpp"
#include "sph/solid/TotalLagrangianSolid.hpp"

#include <cmath>
#include <random>

using namespace sph;
using Solid = solid::TotalLagrangianSolid<kernels::CubicSpline<2>>;

namespace
{
constexpr Real dx = 0.01;

Solid::Properties properties(Real zeta1 = 0, Real zeta2 = 0)
{
    Solid::Properties p;
    p.rho0 = 1000;
    p.mu = 2e6 / (2 * 1.3975);                        // E 2e6, nu 0.3975
    p.lambda = 2e6 / (3 * (1 - 2 * 0.3975)) - 2 * p.mu / 3;
    p.zeta1 = zeta1;
    p.zeta2 = zeta2;
    p.c0 = 57.0;
    return p;
}

// An n x n lattice of spacing dx, jittered by 'jitter' dx (seeded), all particles moving.
Solid cloud(int n, Real jitter, Real zeta1 = 0, unsigned seed = 7)
{
    std::mt19937 rng(seed);
    std::uniform_real_distribution<Real> u(-1, 1);
    std::vector<Vec<2>> X, v;
    for (int i = 0; i < n; ++i)
        for (int j = 0; j < n; ++j)
        {
            X.emplace_back((i + jitter * u(rng)) * dx, (j + jitter * u(rng)) * dx);
            v.emplace_back(u(rng), u(rng));
        }
    return Solid(X, v, std::vector<Real>(X.size(), dx * dx), std::vector<char>(X.size(), 1),
                 kernels::CubicSpline<2>(1.3 * dx), properties(zeta1, zeta1));
}

// Displace every particle by a smooth field plus noise of 'noise' dx.
void deform(Solid& s, Real noise, Real amplitude = 1, unsigned seed = 11)
{
    std::mt19937 rng(seed);
    std::uniform_real_distribution<Real> u(-1, 1);
    for (std::size_t i = 0; i < s.size(); ++i)
    {
        const Vec<2>& X = s.referencePositions()[i];
        const Vec<2> smooth(0.05 * X[1] + 0.002 * std::sin(40 * X[0]), 0.03 * X[0]);
        s.positions()[i] = X + amplitude * smooth + noise * dx * Vec<2>(u(rng), u(rng));
    }
    s.refresh();
}
} // namespace

BOOST_AUTO_TEST_CASE(uniformStretchGivesExactStressAndNoForceInside)
{
    auto s = cloud(20, 0.0);
    Tensor<2> F0;
    F0 << 1.02, 0.01, -0.005, 0.99;
    for (std::size_t i = 0; i < s.size(); ++i) s.positions()[i] = F0 * s.referencePositions()[i];
    s.refresh();
    const auto p = properties();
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
    auto s = cloud(12, 0.3, 1.0);
    deform(s, 0.1);
    Vec<2> total = Vec<2>::Zero();
    Real scale = 0;
    for (std::size_t i = 0; i < s.size(); ++i)
    {
        total += s.volume(i) * s.accelerations()[i];
        scale += s.volume(i) * s.accelerations()[i].norm();
    }
    BOOST_TEST_MESSAGE("sum V a = " << total.norm() << " of sum V |a| = " << scale);
    BOOST_CHECK_GT(scale, 0.0);
    BOOST_CHECK_SMALL(total.norm(), 1e-13 * scale);
}

BOOST_AUTO_TEST_CASE(elasticForceIsMinusTheStrainEnergysDerivative)
{
    auto s = cloud(10, 0.3);
    deform(s, 0.2);
    const Real rho0 = properties().rho0;
    Real worst = 0;
    for (std::size_t k : {0u, 13u, 44u, 57u, 99u})
        for (int c = 0; c < 2; ++c)
        {
            const Real force = rho0 * s.volume(k) * s.accelerations()[k][c];
            const Real eps = 1e-5 * dx, x0 = s.positions()[k][c];
            s.positions()[k][c] = x0 + eps;
            s.refresh();
            const Real Up = s.strainEnergy();
            s.positions()[k][c] = x0 - eps;
            s.refresh();
            const Real Um = s.strainEnergy();
            s.positions()[k][c] = x0;
            s.refresh();
            const Real dUdx = (Up - Um) / (2 * eps);
            BOOST_CHECK_GT(std::abs(force), 1.0);  // a real force, not a zero compared with zero
            worst = std::max(worst, std::abs(force + dUdx) / std::abs(force));
        }
    BOOST_TEST_MESSAGE("largest |f + dU/dx| / |f| = " << worst);
    BOOST_CHECK_LT(worst, 1e-6);
}

BOOST_AUTO_TEST_CASE(energyIsConservedWithoutViscosityAndOnlyFallsWithIt)
{
    for (const Real zeta : {0.0, 1.0})
    {
        auto s = cloud(10, 0.0, zeta);
        for (std::size_t i = 0; i < s.size(); ++i) s.velocities()[i] *= 0.01;
        deform(s, 0.002, 0.1);
        BOOST_CHECK_LE(s.viscousPower(), 0.0);
        const Real E0 = s.kineticEnergy() + s.strainEnergy();
        Real work = 0, worst = 0;
        const Real dt = 0.02 * 1.3 * dx / 65.0;  // 0.02 h / c_longitudinal
        for (int n = 0; n < 2000; ++n)
        {
            work += dt * s.step(dt);
            const Real E = s.kineticEnergy() + s.strainEnergy();
            worst = std::max(worst, std::abs(E - work - E0) / E0);
        }
        const Real E = s.kineticEnergy() + s.strainEnergy();
        BOOST_TEST_MESSAGE("zeta " << zeta << ": E/E0 " << E / E0 << ", viscous work / E0 "
                                   << work / E0 << ", worst balance " << worst);
        if (zeta == 0) BOOST_CHECK_EQUAL(work, 0.0);
        else BOOST_CHECK_LT(work, -0.01 * E0);  // the viscosity does remove energy here
        BOOST_CHECK_LT(worst, 1e-3);            // E(t) = E0 + viscous work, to the time error
    }
}

// A checkpoint's state (positions, velocities, the step's accelerations: their viscous part used
// the half-step velocity) restored into a fresh solid continues bit-identically; recomputing the
// accelerations from the full-step velocity instead (refresh()) does not, which is why the
// checkpoint holds them.
BOOST_AUTO_TEST_CASE(restoredStateContinuesBitIdentically)
{
    Solid a = cloud(8, 0.2, 1.0);
    deform(a, 0.05, 1);
    a.refresh();
    for (int k = 0; k < 20; ++k) a.step(2e-5);
    Solid b = cloud(8, 0.2, 1.0), c = cloud(8, 0.2, 1.0);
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
