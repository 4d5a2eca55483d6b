// Walls that never pull (materials/WeaklyCompressibleFluid): fluid at rest at rho0 above a
// boundary-particle wall (surface row of WallInterface particles, three Wall layers behind),
// with the surface's density 1% below rho0, as 'interfaceDensity evolving' lets it drift where
// fluid draws away. The surface particle's pressure is floored at p0 like a wall layer's, so
// the fluid above feels no force towards the wall; with wall suction allowed (internal flows)
// the same surface pulls it in.
#define BOOST_TEST_MODULE testWallFloor
#include <boost/test/unit_test.hpp>

#include "sph/boundary/BoundaryParticles.hpp"
#include "sph/eos/Tait.hpp"
#include "sph/integrators/PredictorCorrector.hpp"
#include "sph/kernels/CubicSpline.hpp"
#include "sph/scene/FluidScene.hpp"
#include "sph/terms/ContinuityEquation.hpp"
#include "sph/terms/PressureGradient.hpp"
#include "sph/terms/TermList.hpp"

using namespace sph;

namespace
{
struct WallModel
{
    static constexpr int dim = 2;
    using Kernel = kernels::CubicSpline<2>;
    using Eos = eos::Tait;
    using Terms = terms::TermList<terms::ContinuityEquation, terms::PressureGradient>;
    using Boundary = boundary::BoundaryParticles<2>;
    using Integrator = integrators::PredictorCorrector<2>;
};

constexpr double dx = 1e-3, rho0 = 1000.0;
constexpr int nx = 12;

// Rows j = -3..-1 wall layers, j = 0 the surface at y = 0, j = 1..4 fluid; periodic along x.
FluidScene<WallModel> fluidAboveWall(double surfaceDensity)
{
    ParticleSet<2> ps;
    for (int j = -3; j <= 4; ++j)
        for (int i = 0; i < nx; ++i)
        {
            const ParticleType type = j < 0    ? ParticleType::Wall
                                      : j == 0 ? ParticleType::WallInterface
                                               : ParticleType::Fluid;
            ps.addReal(Vec<2>((i + 0.5) * dx, j * dx), Vec<2>::Zero(),
                       j == 0 ? surfaceDensity : rho0, rho0 * dx * dx, type);
        }
    const auto d = Domain<2>::box(Vec<2>(0, -4 * dx), Vec<2>(nx * dx, 5 * dx), {true, false});
    boundary::BoundaryParticles<2> walls({boundary::PlaneWall<2>{1, 0.0, +1, Vec<2>::Zero()}});
    return FluidScene<WallModel>(std::move(ps), d, kernels::CubicSpline<2>(1.3 * dx),
                                 eos::Tait(rho0, 10.0, 7.0, 0.0),
                                 WallModel::Terms(terms::ContinuityEquation{},
                                                  terms::PressureGradient{}),
                                 std::move(walls));
}

// The largest pull towards the wall (-dv_y/dt) on a fluid particle of the first row.
double largestPull(FluidScene<WallModel>& scene)
{
    scene.computeRates(0.0);
    const auto& ps = scene.particles();
    double pull = 0;
    for (std::size_t i = 0; i < ps.realCount(); ++i)
        if (ps.type[i] == static_cast<int>(ParticleType::Fluid) && ps.x[i][1] < 1.5 * dx)
            pull = std::max(pull, -scene.rates()[i].dvdt[1]);
    return pull;
}
} // namespace

BOOST_AUTO_TEST_CASE(an_evolving_wall_surface_below_rho0_does_not_pull_the_fluid)
{
    auto scene = fluidAboveWall(0.99 * rho0);
    scene.evolveInterfaceDensity(true);
    BOOST_TEST(largestPull(scene) == 0.0);
    for (std::size_t i = 0; i < scene.particles().realCount(); ++i)
        BOOST_TEST(scene.particles().p[i] >= 0.0);
}

BOOST_AUTO_TEST_CASE(with_wall_suction_allowed_the_same_surface_pulls)
{
    // The floor is what holds the fluid off: without it the surface at 0.99 rho0 (p = -B(1 -
    // 0.99^7) ~ -1.0e3 Pa at c0 = 10 m/s) draws the first row in, by 392 m/s^2 at dx = 1 mm.
    auto scene = fluidAboveWall(0.99 * rho0);
    scene.evolveInterfaceDensity(true);
    scene.allowWallSuction(true);
    BOOST_TEST(largestPull(scene) > 10.0);
}

// 'wallDensityFloor yes': a wall the fluid drained from (all boundary particles 1% below rho0,
// the fluid 1% below rho0 too) is raised to rho0 at the step's start; the fluid keeps its state.
BOOST_AUTO_TEST_CASE(the_density_floor_raises_drained_wall_particles_to_rho0)
{
    auto scene = fluidAboveWall(0.99 * rho0);
    auto& ps = scene.particles();
    for (std::size_t i = 0; i < ps.realCount(); ++i) ps.rho[i] = 0.99 * rho0;
    scene.evolveInterfaceDensity(true);
    scene.floorWallDensity(true);
    scene.beginStep(1e-5);
    for (std::size_t i = 0; i < ps.realCount(); ++i)
    {
        const bool fluid = ps.type[i] == static_cast<int>(ParticleType::Fluid);
        BOOST_TEST(ps.rho[i] == (fluid ? 0.99 * rho0 : rho0));
    }
}

// Why: fluid coming back onto a drained wall. The first fluid row moves towards the wall at
// 0.5 m/s; every other particle is at rho0 except the drained wall (0.99 rho0). After one step
// the wall with the floor is compressed above rho0 and pushes (p > p0 on its particles next to
// the fluid); without the floor it is still below rho0, its pressure held at p0: soft.
BOOST_AUTO_TEST_CASE(a_floored_wall_pushes_back_at_once_when_the_fluid_returns)
{
    auto stepOnto = [](bool floor) {
        auto scene = fluidAboveWall(0.99 * rho0);
        auto& ps = scene.particles();
        for (std::size_t i = 0; i < ps.realCount(); ++i)
        {
            if (ps.type[i] != static_cast<int>(ParticleType::Fluid)) ps.rho[i] = 0.99 * rho0;
            else if (ps.x[i][1] < 1.5 * dx) ps.v[i] = Vec<2>(0, -0.5);
        }
        scene.evolveInterfaceDensity(true);
        scene.floorWallDensity(floor);
        integrators::PredictorCorrector<2> integrator;
        integrator.step(scene, 0.0, 2e-5);
        scene.computeRates(2e-5);  // pressures of the new state
        double pMax = 0;
        for (std::size_t i = 0; i < ps.realCount(); ++i)
            if (ps.type[i] != static_cast<int>(ParticleType::Fluid)) pMax = std::max(pMax, ps.p[i]);
        return pMax;
    };
    BOOST_TEST(stepOnto(false) == 0.0);
    BOOST_TEST(stepOnto(true) > 1.0);  // [Pa]: B (1+e)^7 - B with e = dt drho/dt / rho0
}
