// The total-Lagrangian elastic solid in 3D (solid/TotalLagrangianSolid.hpp with the 3D cubic
// spline; St Venant-Kirchhoff with the 3D Lame constants): a uniform deformation gives the
// exact F and P everywhere and no net force two supports inside the surfaces; linear momentum
// is conserved to round-off on a jittered cloud (viscosity on); the elastic force is minus the
// derivative of the discrete strain energy (central differences); a kick-drift-kick run keeps
// E = E0 + viscous work. Its scene (solid/TotalLagrangianScene.hpp) in 2D and 3D: the
// solidEnergy split volumetric + shear is the solid's strain energy, p = -tr(sigma) / 3, and the
// particles follow the solid. What is not tested here (and not advertised): a 3D run against a
// plate or beam period.
#define BOOST_TEST_MODULE testTotalLagrangian3D
#include <boost/test/unit_test.hpp>

#include "../solid/TotalLagrangianChecks.hpp"
#include "sph/solid/TotalLagrangianScene.hpp"

#include <cmath>
#include <random>

using namespace sph;
using namespace tlchecks;

BOOST_AUTO_TEST_CASE(uniformDeformationGivesExactStressAndNoForceInside)
{
    const int n = 14;
    auto s = cloud<3>(n, 0.0);
    Tensor<3> F0;
    F0 << 1.02, 0.01, -0.005, 0.003, 0.99, 0.008, -0.004, 0.006, 1.01;
    for (std::size_t i = 0; i < s.size(); ++i) s.positions()[i] = F0 * s.referencePositions()[i];
    s.refresh();
    const auto p = properties<3>();
    const Tensor<3> E = 0.5 * (F0.transpose() * F0 - Tensor<3>::Identity());
    const Tensor<3> P0 = F0 * (p.lambda * E.trace() * Tensor<3>::Identity() + 2 * p.mu * E);
    const Real reach = 2 * 2.6 * dx;
    int inside = 0;
    for (std::size_t i = 0; i < s.size(); ++i)
    {
        BOOST_CHECK_SMALL((s.deformationGradient(i) - F0).cwiseAbs().maxCoeff(), 1e-12);
        BOOST_CHECK_SMALL((s.firstPiola(i) - P0).cwiseAbs().maxCoeff(), 1e-6 * P0.norm());
        const Vec<3>& X = s.referencePositions()[i];
        if (X.minCoeff() > reach && X.maxCoeff() < (n - 1) * dx - reach)
        {
            ++inside;
            BOOST_CHECK_SMALL(s.accelerations()[i].norm(), 1e-10 * P0.norm() / dx / p.rho0);
        }
    }
    BOOST_CHECK_EQUAL(inside, 8);
    // the faces are pulled back: the particle at the far corner is accelerated inwards along x
    BOOST_CHECK_LT(s.accelerations()[s.size() - 1][0], 0.0);
}

BOOST_AUTO_TEST_CASE(linearMomentumIsConservedOnAJitteredCloud)
{
    auto s = cloud<3>(7, 0.3, 1.0);
    deform<3>(s, 0.1);
    checkLinearMomentum<3>(s);
}

BOOST_AUTO_TEST_CASE(elasticForceIsMinusTheStrainEnergysDerivative)
{
    auto s = cloud<3>(6, 0.3);
    deform<3>(s, 0.2);
    checkForceIsMinusEnergyDerivative<3>(s, {0, 43, 100, 129, 215}, 1e-3);  // V0 = 1e-6 m^3
}

BOOST_AUTO_TEST_CASE(energyIsConservedWithoutViscosityAndOnlyFallsWithIt)
{
    checkEnergyBalance<3>(6, 1000);
}

// The scene's energies and particle fields against the solid's own figures, in 2D (plane
// strain) and 3D; a scene whose split were wrong (e.g. the shear part without its tr^2 / 3)
// would fail the first check by a fraction of the volumetric energy.
template <int Dim>
void checkScene()
{
    using Kernel = kernels::CubicSpline<Dim>;
    const int n = Dim == 2 ? 12 : 6;
    std::mt19937 rng(3);
    std::uniform_real_distribution<Real> u(-1, 1);
    ParticleSet<Dim> ps;
    const auto mat = material();
    const Real volume = std::pow(dx, Dim);
    for (int i = 0; i < std::pow(n, Dim); ++i)
    {
        Vec<Dim> x;
        int rest = i;
        for (int k = 0; k < Dim; ++k, rest /= n) x[k] = (rest % n) * dx;
        Vec<Dim> v;
        for (int k = 0; k < Dim; ++k) v[k] = u(rng);
        const bool fixed = i < n;  // a row held in place, at rest (as the generators give it)
        ps.addReal(x, fixed ? Vec<Dim>::Zero() : v, mat.rho0, mat.rho0 * volume,
                   fixed ? ParticleType::SolidFixed : ParticleType::Solid);
    }
    Vec<Dim> lo = Vec<Dim>::Zero(), hi = Vec<Dim>::Constant((n - 1) * dx);
    std::array<bool, Dim> periodic{};
    solid::TotalLagrangianScene<Kernel> scene(ps, std::vector<int>(ps.realCount(), 0),
                                              Domain<Dim>::box(lo, hi, periodic),
                                              Kernel(1.3 * dx), mat, 1.0, 1.0);
    for (int k = 0; k < 50; ++k) scene.step(2e-6);
    const auto e = scene.energies();
    const auto& s = scene.solid();
    BOOST_CHECK_GT(s.strainEnergy(), 0.0);
    BOOST_CHECK_CLOSE(e.volumetric + e.shear, s.strainEnergy(), 1e-9);
    BOOST_CHECK_CLOSE(e.kinetic, s.kineticEnergy(), 1e-12);
    BOOST_CHECK_CLOSE(e.viscousWork, -scene.viscousWork(), 1e-12);
    BOOST_CHECK_GT(e.viscousWork, 0.0);
    for (std::size_t i = 0; i < s.size(); ++i)
    {
        BOOST_CHECK(scene.particles().x[i] == s.positions()[i]);
        BOOST_CHECK_EQUAL(scene.particles().rho[i], s.density(i));
        if (i < std::size_t(n))
        {
            BOOST_CHECK(scene.particles().v[i] == Vec<Dim>::Zero());
            BOOST_CHECK(s.positions()[i] == s.referencePositions()[i]);
        }
    }
    // p = -tr(sigma) / 3: in 3D the trace itself, in 2D with sigma_zz = lambda tr E / det F
    const std::size_t k = s.size() / 2;
    const Tensor<Dim> sigma = s.cauchyStress(k);
    Real trace = sigma.trace();
    if constexpr (Dim == 2)
    {
        const Tensor<2>& F = s.deformationGradient(k);
        const Tensor<2> E = 0.5 * (F.transpose() * F - Tensor<2>::Identity());
        trace += solid::TotalLagrangianScene<Kernel>::lambda(mat) * E.trace() / F.determinant();
    }
    BOOST_CHECK_CLOSE(scene.particles().p[k], -trace / 3, 1e-9);
}

BOOST_AUTO_TEST_CASE(sceneEnergiesAndFieldsFollowTheSolid2D) { checkScene<2>(); }
BOOST_AUTO_TEST_CASE(sceneEnergiesAndFieldsFollowTheSolid3D) { checkScene<3>(); }
