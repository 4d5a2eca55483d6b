// The checks of the total-Lagrangian solid (solid/TotalLagrangianSolid.hpp) that hold in any
// dimension, for testTotalLagrangian (2D) and testTotalLagrangian3D: a jittered lattice cloud
// and a smooth deformation with noise; linear momentum conserved to round-off; the elastic force
// minus the derivative of the discrete strain energy (central differences); a kick-drift-kick
// run keeping E = E0 + viscous work, the work exactly 0 without viscosity and negative with it.
#pragma once

#include <boost/test/unit_test.hpp>

#include "sph/kernels/CubicSpline.hpp"
#include "sph/solid/ElasticMaterial.hpp"
#include "sph/solid/TotalLagrangianSolid.hpp"

#include <cmath>
#include <random>
#include <vector>

namespace tlchecks
{
using namespace sph;
constexpr Real dx = 0.01;
template <int Dim>
using SolidOf = solid::TotalLagrangianSolid<kernels::CubicSpline<Dim>>;

inline solid::ElasticMaterial material()
{
    solid::ElasticMaterial m;
    m.rho0 = 1000;
    m.E = 2e6;
    m.nu = 0.3975;
    return m;
}

template <int Dim>
typename SolidOf<Dim>::Properties properties(Real zeta = 0)
{
    const auto m = material();
    typename SolidOf<Dim>::Properties p;
    p.rho0 = m.rho0;
    p.mu = m.shearModulus();
    p.lambda = m.bulkModulus() - 2 * p.mu / 3;  // the 3D Lame constant (plane strain in 2D)
    p.zeta1 = p.zeta2 = zeta;
    p.c0 = m.c0();
    return p;
}

// An n^Dim lattice of spacing dx, jittered by 'jitter' dx, random velocities (seeded), all moving.
template <int Dim>
SolidOf<Dim> cloud(int n, Real jitter, Real zeta = 0, unsigned seed = 7)
{
    std::mt19937 rng(seed);
    std::uniform_real_distribution<Real> u(-1, 1);
    std::vector<Vec<Dim>> X, v;
    const int count = static_cast<int>(std::lround(std::pow(n, Dim)));
    for (int m = 0; m < count; ++m)
    {
        Vec<Dim> x, w;
        for (int k = Dim - 1, rest = m; k >= 0; --k, rest /= n)
            x[k] = (rest % n + jitter * u(rng)) * dx;
        for (int k = 0; k < Dim; ++k) w[k] = u(rng);
        X.push_back(x);
        v.push_back(w);
    }
    return SolidOf<Dim>(X, v, std::vector<Real>(X.size(), std::pow(dx, Dim)),
                        std::vector<char>(X.size(), 1), kernels::CubicSpline<Dim>(1.3 * dx),
                        properties<Dim>(zeta));
}

// Displace every particle by a smooth field times 'amplitude' plus noise of 'noise' dx.
template <int Dim>
void deform(SolidOf<Dim>& s, Real noise, Real amplitude = 1, unsigned seed = 11)
{
    std::mt19937 rng(seed);
    std::uniform_real_distribution<Real> u(-1, 1);
    for (std::size_t i = 0; i < s.size(); ++i)
    {
        const Vec<Dim>& X = s.referencePositions()[i];
        Vec<Dim> smooth, r;
        smooth[0] = 0.05 * X[1] + 0.002 * std::sin(40 * X[0]);
        smooth[1] = 0.03 * X[0];
        if constexpr (Dim == 3)
        {
            smooth[1] += 0.03 * X[2];
            smooth[2] = -0.02 * X[0];
        }
        for (int k = 0; k < Dim; ++k) r[k] = u(rng);
        s.positions()[i] = X + amplitude * smooth + noise * dx * r;
    }
    s.refresh();
}

template <int Dim>
void checkLinearMomentum(const SolidOf<Dim>& s)
{
    Vec<Dim> total = Vec<Dim>::Zero();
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

// At the particles 'which': |f + dU/dx| / |f| < 1e-6 for every component, |f| > minForce.
template <int Dim>
void checkForceIsMinusEnergyDerivative(SolidOf<Dim>& s, const std::vector<std::size_t>& which,
                                       Real minForce)
{
    const Real rho0 = material().rho0;
    Real worst = 0;
    for (std::size_t k : which)
        for (int c = 0; c < Dim; ++c)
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
            BOOST_CHECK_GT(std::abs(force), minForce);  // a real force, not zero against zero
            worst = std::max(worst, std::abs(force + (Up - Um) / (2 * eps)) / std::abs(force));
        }
    BOOST_TEST_MESSAGE("largest |f + dU/dx| / |f| = " << worst);
    BOOST_CHECK_LT(worst, 1e-6);
}

// 'steps' steps of 0.02 h / c_longitudinal from a small deformation, with and without viscosity.
template <int Dim>
void checkEnergyBalance(int n, int steps)
{
    for (const Real zeta : {0.0, 1.0})
    {
        auto s = cloud<Dim>(n, 0.0, zeta);
        for (std::size_t i = 0; i < s.size(); ++i) s.velocities()[i] *= 0.01;
        deform<Dim>(s, 0.002, 0.1);
        BOOST_CHECK_LE(s.viscousPower(), 0.0);
        const Real E0 = s.kineticEnergy() + s.strainEnergy();
        Real work = 0, worst = 0;
        const Real dt = 0.02 * 1.3 * dx / 65.0;
        for (int k = 0; k < steps; ++k)
        {
            work += dt * s.step(dt);
            const Real E = s.kineticEnergy() + s.strainEnergy();
            worst = std::max(worst, std::abs(E - work - E0) / E0);
        }
        BOOST_TEST_MESSAGE(Dim << "D, zeta " << zeta << ": viscous work / E0 " << work / E0
                               << ", worst balance " << worst);
        if (zeta == 0) BOOST_CHECK_EQUAL(work, 0.0);
        else BOOST_CHECK_LT(work, -0.01 * E0);  // the viscosity does remove energy here
        BOOST_CHECK_LT(worst, 1e-3);            // E(t) = E0 + viscous work, to the time error
    }
}

} // namespace tlchecks
