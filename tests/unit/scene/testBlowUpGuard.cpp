// BlowUpGuard: each failure is found and named (non-finite position/velocity/density, density
// outside the band, a wall crossed, the domain left), the first failing particle is reported
// with its neighbours, and a healthy state passes.
#define BOOST_TEST_MODULE testBlowUpGuard
#include <boost/test/unit_test.hpp>

#include "sph/boundary/BoundaryParticles.hpp"
#include "sph/scene/BlowUpGuard.hpp"

#include <limits>

using namespace sph;

namespace
{
ParticleSet<2> lattice()
{
    ParticleSet<2> ps;
    for (int j = 0; j < 4; ++j)
        for (int i = 0; i < 4; ++i)
            ps.addReal(Vec<2>(0.1 + 0.2 * i, 0.1 + 0.2 * j), Vec<2>::Zero(), 1000, 1, ParticleType::Fluid);
    return ps;
}
const auto noWall = [](const Vec<2>&) { return false; };
BlowUpGuard<2> guard()
{
    BlowUpGuard<2> g(500, 1500);
    g.setDomain(Domain<2>::box(Vec<2>(0, 0), Vec<2>(0.8, 0.8), {true, false}));
    return g;
}
} // namespace

BOOST_AUTO_TEST_CASE(healthyStatePasses)
{
    BOOST_TEST(!guard().check(lattice(), noWall));
}

BOOST_AUTO_TEST_CASE(eachFailureIsNamed)
{
    const double nan = std::numeric_limits<double>::quiet_NaN();
    struct Case
    {
        const char* expected;
        void (*edit)(ParticleSet<2>&, double);
    };
    const Case cases[] = {
        {"position is not finite", [](ParticleSet<2>& ps, double n) { ps.x[5][1] = n; }},
        {"velocity is not finite", [](ParticleSet<2>& ps, double) { ps.v[5][0] = std::numeric_limits<double>::infinity(); }},
        {"density is not finite", [](ParticleSet<2>& ps, double n) { ps.rho[5] = n; }},
        {"density 1600 left the band [500, 1500]", [](ParticleSet<2>& ps, double) { ps.rho[5] = 1600; }},
        {"density 400 left the band", [](ParticleSet<2>& ps, double) { ps.rho[5] = 400; }},
        {"left the domain", [](ParticleSet<2>& ps, double) { ps.x[5][1] = 1.7; }},     // > 0.8 + 0.8
        {"left the domain", [](ParticleSet<2>& ps, double) { ps.x[5][0] = 0.85; }},    // periodic axis
    };
    for (const auto& c : cases)
    {
        auto ps = lattice();
        c.edit(ps, nan);
        const auto msg = guard().check(ps, noWall);
        BOOST_REQUIRE_MESSAGE(msg, c.expected);
        BOOST_TEST(msg->find(c.expected) != std::string::npos, *msg);
        BOOST_TEST(msg->find("particle id 5 (fluid)") != std::string::npos, *msg);
        BOOST_TEST(msg->find("nearest neighbours:") != std::string::npos);
    }
    // Above the box by less than its size (a splash over an open tank) is not a failure.
    auto ps = lattice();
    ps.x[5][1] = 1.5;
    BOOST_TEST(!guard().check(ps, noWall));
}

BOOST_AUTO_TEST_CASE(wallCrossingAndFirstFailure)
{
    auto ps = lattice();
    ps.x[3][1] = -0.01;
    ps.rho[9] = 2000;
    const auto msg = guard().check(ps, [](const Vec<2>& x) { return x[1] < 0; });
    BOOST_REQUIRE(msg);
    BOOST_TEST(msg->find("particle id 3 (fluid) failed: the particle crossed a wall") != std::string::npos, *msg);
    // Wall particles behind a wall are where they belong.
    ps.type[3] = static_cast<int>(ParticleType::Wall);
    ps.rho[9] = 1000;
    BOOST_TEST(!guard().check(ps, [](const Vec<2>& x) { return x[1] < 0; }));
}

// Boundary-particle walls with a tolerated depth (damBreakSPH: dx/2): a fluid particle resting on
// the floor's surface a round-off behind it, or up to the depth, is behind the surface (the
// monitor counts it) but has not crossed the wall; past the depth it has, and the guard stops.
BOOST_AUTO_TEST_CASE(wallCrossingDepth)
{
    const Real dx = 0.2;
    boundary::BoundaryParticles<2> floor({{1, 0.0, +1, Vec<2>::Zero()}});
    floor.tolerateDepth(0.5 * dx);
    const auto crossed = [&](const Vec<2>& x) { return floor.crossed(x); };
    auto ps = lattice();
    for (const Real y : {-3.6e-8, -0.49 * dx})
    {
        ps.x[3][1] = y;
        BOOST_TEST(floor.behindSurface(ps.x[3]));
        BOOST_TEST(!guard().check(ps, crossed), "y = " << y);
    }
    ps.x[3][1] = -0.51 * dx;
    const auto msg = guard().check(ps, crossed);
    BOOST_REQUIRE(msg);
    BOOST_TEST(msg->find("particle id 3 (fluid) failed: the particle crossed a wall") != std::string::npos, *msg);
    // Without a tolerated depth (every other boundary-particle wall) any depth is a crossing.
    boundary::BoundaryParticles<2> strict({{1, 0.0, +1, Vec<2>::Zero()}});
    BOOST_TEST(strict.crossed(Vec<2>(0.1, -3.6e-8)));
    BOOST_TEST(!strict.crossed(Vec<2>(0.1, 0.0)));
}
