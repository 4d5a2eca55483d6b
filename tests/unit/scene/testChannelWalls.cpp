// The channels' two wall treatments (modules/channelFlow/ChannelParameters, boundary/WallChoice):
// the program picks the scene compiled for the case's wallModel; the boundary-particle walls are
// staggered rows that continue the lattice through each plate, with the distances 'noSlip
// extrapolated' needs;
// the sliding plate's rows move at its velocity under both integrators while the fixed plate's
// stay bit for bit where they are; fluid at rest between those walls stays at rest.
#define BOOST_TEST_MODULE testChannelWalls
#include <boost/test/unit_test.hpp>

#include "modules/channelFlow/ChannelParameters.hpp"
#include "sph/boundary/BoundaryParticles.hpp"
#include "sph/boundary/GhostWalls.hpp"
#include "sph/boundary/WallChoice.hpp"
#include "sph/eos/Tait.hpp"
#include "sph/integrators/Leapfrog.hpp"
#include "sph/integrators/PredictorCorrector.hpp"
#include "sph/kernels/CubicSpline.hpp"
#include "sph/scene/FluidScene.hpp"
#include "sph/terms/ContinuityEquation.hpp"
#include "sph/terms/MorrisViscosity.hpp"
#include "sph/terms/PressureGradient.hpp"
#include "sph/terms/TermList.hpp"

#include <cmath>
#include <string>
#include <type_traits>

using namespace sph;

namespace
{
struct ChannelTestModel
{
    static constexpr int dim = 2;
    using Kernel = kernels::CubicSpline<2>;
    using Eos = eos::Tait;
    using Terms = terms::TermList<terms::ContinuityEquation, terms::PressureGradient,
                                  terms::MorrisViscosity>;
    using Boundary = boundary::WallChoice<boundary::GhostWalls<2>, boundary::BoundaryParticles<2>>;
    using Integrator = integrators::PredictorCorrector<2>;
};
using WallModel = boundary::WithWalls<ChannelTestModel, boundary::BoundaryParticles<2>>;

constexpr double rho0 = 1000, nu = 1e-6, c0 = 0.01;

modules::ChannelParameters couetteChannel()
{
    modules::ChannelParameters c;
    c.width = 2e-3;
    c.length = 1e-3;
    c.dx = 1e-4;
    c.layersAcross = 20;
    c.layersAlong = 10;
    c.wallVelocity = Vec<2>(1e-3, 0);
    return c;
}

FluidScene<WallModel> sceneBetweenBoundaryParticles(const modules::ChannelParameters& c)
{
    const double h = 1.3 * c.dx;
    auto ps = c.particles(rho0);
    c.addBoundaryParticles(ps, rho0, 3);
    FluidScene<WallModel> scene(std::move(ps), c.domain(), kernels::CubicSpline<2>(h),
                                eos::Tait(rho0, c0, 7, 0),
                                WallModel::Terms(terms::ContinuityEquation{}, terms::PressureGradient{},
                                                 terms::MorrisViscosity(rho0 * nu, h, true)),
                                c.boundaryParticleWalls());
    scene.allowWallSuction(true);
    scene.slideWalls(true);
    return scene;
}
} // namespace

BOOST_AUTO_TEST_CASE(wall_choice_names_and_dispatch)
{
    const auto names = boundary::wallModelNames<ChannelTestModel::Boundary>();
    BOOST_TEST(names.size() == 2u);
    BOOST_TEST(names[0] == "ghostParticles");
    BOOST_TEST(names[1] == "boundaryParticles");
    BOOST_TEST(boundary::wallModelNames<boundary::GhostWalls<2>>().size() == 1u);

    std::string picked;
    const auto record = [&](auto model) {
        using M = typename decltype(model)::type;
        picked = M::Boundary::name;
        // the rest of the Model is kept
        static_assert(std::is_same_v<typename M::Terms, ChannelTestModel::Terms>);
    };
    boundary::withChosenWalls<ChannelTestModel>("boundaryParticles", record);
    BOOST_TEST(picked == "boundaryParticles");
    boundary::withChosenWalls<ChannelTestModel>("ghostParticles", record);
    BOOST_TEST(picked == "ghostParticles");
    BOOST_CHECK_THROW(boundary::withChosenWalls<ChannelTestModel>("fixedParticles", record), FatalError);
}

BOOST_AUTO_TEST_CASE(boundary_particle_rows_continue_the_lattice)
{
    const auto c = couetteChannel();
    auto ps = c.particles(rho0);
    const std::size_t nFluid = ps.realCount();
    c.addBoundaryParticles(ps, rho0, 3);
    BOOST_TEST(ps.realCount() == nFluid + 3u * 2u * 10u);
    BOOST_TEST(ps.wallDistance.size() == ps.realCount());
    for (std::size_t i = 0; i < ps.realCount(); ++i)
    {
        const double y = ps.x[i][1];
        if (ps.type[i] == static_cast<int>(ParticleType::Fluid))
        {
            BOOST_TEST(ps.wallDistance[i] == std::min(y, c.width - y), boost::test_tools::tolerance(1e-12));
            continue;
        }
        BOOST_TEST(ps.type[i] == static_cast<int>(ParticleType::Wall));
        BOOST_TEST(ps.m[i] == rho0 * c.dx * c.dx, boost::test_tools::tolerance(1e-12));
        const bool upper = y > c.width;
        const double depth = upper ? y - c.width : -y;
        // rows at (l + 1/2) dx behind the plate: the lattice continued through the wall
        const double rows = depth / c.dx - 0.5;
        BOOST_TEST(std::abs(rows - std::round(rows)) < 1e-9);
        BOOST_TEST(std::round(rows) <= 2.0);
        BOOST_TEST(ps.wallDistance[i] == depth, boost::test_tools::tolerance(1e-12));
        BOOST_TEST(ps.v[i][0] == (upper ? c.wallVelocity[0] : 0.0));
        BOOST_TEST(ps.v[i][1] == 0.0);
    }
}

// Both integrators carry the sliding plate's rows along x at its speed (wrapped into the period)
// and leave the fixed plate's rows exactly in place.
template <class Integrator>
void checkSlidingRows()
{
    const auto c = couetteChannel();
    auto scene = sceneBetweenBoundaryParticles(c);
    const auto start = scene.particles().x;
    const auto type = scene.particles().type;
    Integrator integrator;
    const double dt = 1e-3;
    const int steps = 150;  // the plate moves 0.15 mm, past the 1 mm period's end for some rows
    for (int s = 0; s < steps; ++s) integrator.step(scene, s * dt, dt);
    const auto& ps = scene.particles();
    const double shift = c.wallVelocity[0] * steps * dt;
    for (std::size_t i = 0; i < ps.realCount(); ++i)
    {
        if (type[i] == static_cast<int>(ParticleType::Fluid)) continue;
        BOOST_TEST(ps.x[i][1] == start[i][1]);
        if (start[i][1] < 0)
            BOOST_TEST(ps.x[i][0] == start[i][0]);
        else
        {
            const double expected = std::fmod(start[i][0] + shift, c.length);
            BOOST_TEST(ps.x[i][0] == expected, boost::test_tools::tolerance(1e-9));
        }
    }
    // and the fluid next to the sliding plate is dragged along (no-slip through the wall rows)
    double topSpeed = 0;
    for (std::size_t i = 0; i < ps.realCount(); ++i)
        if (ps.type[i] == static_cast<int>(ParticleType::Fluid) && ps.x[i][1] > c.width - c.dx)
            topSpeed = std::max(topSpeed, ps.v[i][0]);
    BOOST_TEST(topSpeed > 0.1 * c.wallVelocity[0]);
}

BOOST_AUTO_TEST_CASE(sliding_plate_rows_move_with_the_plate_predictor_corrector)
{
    checkSlidingRows<integrators::PredictorCorrector<2>>();
}

BOOST_AUTO_TEST_CASE(sliding_plate_rows_move_with_the_plate_leapfrog)
{
    checkSlidingRows<integrators::Leapfrog<2>>();
}

// A lattice at rest between two fixed boundary-particle plates stays at rest: the staggered rows
// balance the fluid's kernel sums exactly (no spurious wall force).
BOOST_AUTO_TEST_CASE(fluid_at_rest_between_boundary_particle_walls_stays_at_rest)
{
    auto c = couetteChannel();
    c.wallVelocity = Vec<2>::Zero();
    auto scene = sceneBetweenBoundaryParticles(c);
    integrators::PredictorCorrector<2> integrator;
    for (int s = 0; s < 200; ++s) integrator.step(scene, s * 1e-3, 1e-3);
    const auto& ps = scene.particles();
    double vmax = 0, drho = 0;
    for (std::size_t i = 0; i < ps.realCount(); ++i)
    {
        vmax = std::max(vmax, ps.v[i].norm());
        drho = std::max(drho, std::abs(ps.rho[i] - rho0));
    }
    // round-off only: against c0 = 1e-2 m/s and rho0 = 1000
    BOOST_TEST(vmax < 1e-12);
    BOOST_TEST(drho < 1e-9);
}
