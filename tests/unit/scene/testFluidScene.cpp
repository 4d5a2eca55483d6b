// FluidScene as a whole: momentum conservation of the symmetric terms on a random cloud,
// bit-identical rates on 1 and 2 OpenMP threads, a lattice at rest between ghost walls stays
// at rest, and ghost walls mirror position and velocity as the seed's §4.1 says.
#define BOOST_TEST_MODULE testFluidScene
#include <boost/test/unit_test.hpp>

#include "MomentumBalance.hpp"
#include "sph/terms/XsphCorrection.hpp"
#include "sph/boundary/GhostWalls.hpp"
#include "sph/eos/Tait.hpp"
#include "sph/integrators/PredictorCorrector.hpp"
#include "sph/kernels/CubicSpline.hpp"
#include "sph/scene/FluidScene.hpp"
#include "sph/terms/BodyForce.hpp"
#include "sph/terms/ContinuityEquation.hpp"
#include "sph/terms/MorrisViscosity.hpp"
#include "sph/terms/PressureGradient.hpp"
#include "sph/terms/TermList.hpp"

#include <omp.h>
#include <random>

using namespace sph;

namespace
{
struct TestModel
{
    static constexpr int dim = 2;
    using Kernel = kernels::CubicSpline<2>;
    using Eos = eos::Tait;
    using Terms = terms::TermList<terms::ContinuityEquation, terms::PressureGradient,
                                  terms::MorrisViscosity>;
    using Boundary = boundary::GhostWalls<2>;
    using Integrator = integrators::PredictorCorrector<2>;
};

constexpr double dx = 1e-4, h = 1.3e-4, rho0 = 1000.0;

// A perturbed lattice in a doubly periodic box with random velocities and densities.
FluidScene<TestModel> randomCloud(unsigned seed, std::vector<boundary::PlaneWall<2>> walls = {})
{
    std::mt19937 gen(seed);
    std::uniform_real_distribution<double> jitter(-0.3 * dx, 0.3 * dx), u(-1e-3, 1e-3),
        drho(-5.0, 5.0);
    ParticleSet<2> ps;
    const int nx = 30, ny = 24;
    for (int j = 0; j < ny; ++j)
        for (int i = 0; i < nx; ++i)
            ps.addReal(Vec<2>((i + 0.5) * dx + jitter(gen), (j + 0.5) * dx + jitter(gen)),
                       Vec<2>(u(gen), u(gen)), rho0 + drho(gen), rho0 * dx * dx,
                       ParticleType::Fluid);
    Domain<2> d;
    d.upper = Vec<2>(nx * dx, ny * dx);
    d.periodic = {true, walls.empty()};
    for (auto& x : ps.x) d.wrap(x);
    return FluidScene<TestModel>(std::move(ps), d, kernels::CubicSpline<2>(h),
                                 eos::Tait(rho0, 0.1, 7.0, 0.0),
                                 TestModel::Terms(terms::ContinuityEquation{},
                                                  terms::PressureGradient{},
                                                  terms::MorrisViscosity(1e-3, h)),
                                 boundary::GhostWalls<2>(std::move(walls)));
}
} // namespace

BOOST_AUTO_TEST_CASE(symmetricTermsConserveLinearMomentum)
{
    auto scene = randomCloud(7);
    scene.computeRates(0.0);
    BOOST_TEST(test::forceImbalance(scene) < 1e-12);
}

BOOST_AUTO_TEST_CASE(ratesAreBitIdenticalOnOneAndTwoThreads)
{
    const int saved = omp_get_max_threads();
    omp_set_num_threads(1);
    auto a = randomCloud(11);
    a.computeRates(0.0);
    omp_set_num_threads(2);
    auto b = randomCloud(11);
    b.computeRates(0.0);
    omp_set_num_threads(saved);
    for (std::size_t i = 0; i < a.particles().realCount(); ++i)
    {
        BOOST_TEST((a.rates()[i].dvdt.array() == b.rates()[i].dvdt.array()).all());
        BOOST_TEST(a.rates()[i].drhodt == b.rates()[i].drhodt);
    }
}

BOOST_AUTO_TEST_CASE(sortingByCellKeepsTheStateAndTheRates)
{
    auto a = randomCloud(5);
    auto b = randomCloud(5);
    b.sortByCell();
    a.computeRates(0.0);
    b.computeRates(0.0);
    // Same particles (by id), same rates up to summation order.
    const auto& pa = a.particles();
    const auto& pb = b.particles();
    std::vector<std::size_t> where(pa.realCount());
    for (std::size_t k = 0; k < pb.realCount(); ++k) where[pb.id[k]] = k;
    bool reordered = false;
    for (std::size_t i = 0; i < pa.realCount(); ++i)
    {
        const std::size_t k = where[i];
        reordered |= k != i;
        BOOST_TEST((pa.x[i] - pb.x[k]).norm() == 0.0);
        BOOST_TEST((a.rates()[i].dvdt - b.rates()[k].dvdt).norm() <=
                   1e-12 * (1.0 + a.rates()[i].dvdt.norm()));
    }
    BOOST_TEST(reordered);
}

BOOST_AUTO_TEST_CASE(latticeAtRestBetweenGhostWallsStaysAtRest)
{
    ParticleSet<2> ps;
    const int nx = 20, ny = 16;
    for (int j = 0; j < ny; ++j)
        for (int i = 0; i < nx; ++i)
            ps.addReal(Vec<2>((i + 0.5) * dx, (j + 0.5) * dx), Vec<2>::Zero(), rho0,
                       rho0 * dx * dx, ParticleType::Fluid);
    Domain<2> d;
    d.upper = Vec<2>(nx * dx, ny * dx);
    d.periodic = {true, false};
    boundary::GhostWalls<2> walls({{1, 0.0, +1, Vec<2>::Zero()}, {1, ny * dx, -1, Vec<2>::Zero()}});
    FluidScene<TestModel> scene(std::move(ps), d, kernels::CubicSpline<2>(h),
                                eos::Tait(rho0, 0.1, 7.0, 100.0),
                                TestModel::Terms(terms::ContinuityEquation{},
                                                 terms::PressureGradient{},
                                                 terms::MorrisViscosity(1e-3, h)),
                                walls);
    scene.computeRates(0.0);
    // Ghosts: every fluid particle within 2h of a wall has exactly one mirror.
    const auto& p = scene.particles();
    std::size_t near = 0;
    for (std::size_t i = 0; i < p.realCount(); ++i)
        near += (p.x[i][1] < 2 * h) + (ny * dx - p.x[i][1] < 2 * h);
    BOOST_TEST(p.ghostCount() == near);
    // With a background pressure p0 = 100 Pa, the pressure force on a wall-adjacent particle
    // cancels only if the ghosts complete its kernel support exactly.
    const double aScale = 100.0 / (rho0 * h);
    for (std::size_t i = 0; i < p.realCount(); ++i)
        BOOST_TEST(scene.rates()[i].dvdt.norm() < 1e-10 * aScale);
}

BOOST_AUTO_TEST_CASE(ghostsMirrorPositionAndVelocityAboutAMovingWall)
{
    ParticleSet<2> ps;
    ps.addReal(Vec<2>(0.5, 0.9), Vec<2>(0.2, 0.05), 1000.0, 1.0, ParticleType::Fluid);
    ps.addReal(Vec<2>(0.1, 0.1), Vec<2>(0.0, 0.0), 1000.0, 1.0, ParticleType::Fluid);
    boundary::GhostWalls<2> walls({{1, 1.0, -1, Vec<2>(1.0, 0.0)}});
    walls.update(ps, 0.3);
    BOOST_TEST(ps.ghostCount() == 1u);  // only the particle 0.1 from the wall
    const std::size_t g = ps.realCount();
    BOOST_TEST(ps.x[g][0] == 0.5);
    BOOST_TEST(ps.x[g][1] == 1.1, boost::test_tools::tolerance(1e-15));
    // Kinematic velocity: the mirror image moves along with its source, normal reversed.
    BOOST_TEST(ps.v[g][0] == 0.2, boost::test_tools::tolerance(1e-15));
    BOOST_TEST(ps.v[g][1] == -0.05, boost::test_tools::tolerance(1e-15));
    // Viscous (no-slip) velocity 2 v_wall - v: tangential mirrored about the plate speed.
    BOOST_TEST(ps.ghostViscousVelocity[0][0] == 1.8, boost::test_tools::tolerance(1e-15));
    BOOST_TEST(ps.ghostViscousVelocity[0][1] == -0.05, boost::test_tools::tolerance(1e-15));
    // The seed's literal choice gives the no-slip velocity to every term.
    ParticleSet<2> ps2;
    ps2.addReal(Vec<2>(0.5, 0.9), Vec<2>(0.2, 0.05), 1000.0, 1.0, ParticleType::Fluid);
    boundary::GhostWalls<2>({{1, 1.0, -1, Vec<2>(1.0, 0.0)}},
                            boundary::GhostWalls<2>::GhostVelocity::NoSlip)
        .update(ps2, 0.3);
    BOOST_TEST(ps2.v[1][0] == 1.8, boost::test_tools::tolerance(1e-15));
    BOOST_TEST(walls.crossed(Vec<2>(0.3, 1.01)));
    BOOST_TEST(!walls.crossed(Vec<2>(0.3, 0.99)));
}

BOOST_AUTO_TEST_CASE(cornerGetsTheDoubleReflection)
{
    ParticleSet<2> ps;
    ps.addReal(Vec<2>(0.1, 0.1), Vec<2>(0.3, 0.4), 1000.0, 1.0, ParticleType::Fluid);
    boundary::GhostWalls<2> walls({{0, 0.0, +1, Vec<2>::Zero()}, {1, 0.0, +1, Vec<2>::Zero()}});
    walls.update(ps, 0.3);
    BOOST_TEST(ps.ghostCount() == 3u);
    bool corner = false;
    for (std::size_t g = ps.realCount(); g < ps.size(); ++g)
        corner |= (ps.x[g] - Vec<2>(-0.1, -0.1)).norm() < 1e-15 &&
                  (ps.v[g] - Vec<2>(-0.3, -0.4)).norm() < 1e-15 &&
                  (ps.ghostViscousVelocity[g - ps.realCount()] - Vec<2>(0.3, 0.4)).norm() < 1e-15;
    BOOST_TEST(corner);
}

// The log's "Memory" line (MemoryUse): every field the scene allocates is counted, at its
// capacity, and a Model without XSPH stores no XSPH rate (32 bytes of rates a particle in 2D,
// not 48: "each scene pays only for the physics it uses", issue 6).
BOOST_AUTO_TEST_CASE(memoryUseCountsEveryFieldTheSceneAllocates)
{
    auto scene = randomCloud(5);
    scene.computeRates(0.0);
    const std::size_t n = scene.particles().realCount();
    const MemoryUse use = scene.memoryUse();
    auto group = [&](const std::string& name) {
        for (const auto& g : use)
            if (g.name == name) return g;
        BOOST_FAIL("no memory group " + name);
        return MemoryGroup{};
    };
    auto field = [&](const MemoryGroup& g, const std::string& name) -> std::size_t {
        for (const auto& f : g.fields)
            if (f.name == name) return f.bytes;
        return 0;
    };
    const auto particles = group("particles");
    BOOST_TEST(field(particles, "x") >= n * sizeof(Vec<2>));
    BOOST_TEST(field(particles, "rho") >= n * sizeof(Real));
    BOOST_TEST(field(particles, "id") >= n * sizeof(std::int64_t));
    BOOST_TEST(field(particles, "wallDistance") == 0u);  // these walls provide none
    const auto rates = group("rates");
    BOOST_TEST(rates.fields.size() == 1u);
    BOOST_TEST(rates.bytes() >= n * sizeof(terms::Rates<2>));
    BOOST_TEST(sizeof(terms::Rates<2>) < sizeof(terms::ComposeRates<2, terms::XsphCorrection>));
    BOOST_TEST(rates.fields[0].name == "dvdt,drhodt");
    BOOST_TEST(group("cells").bytes() >= n * sizeof(std::size_t));

    // The integrator's copy of the state at the start of the step (x0 v0 rho0); dx/dt is read
    // where it is used, not stored.
    integrators::PredictorCorrector<2> pc;
    pc.step(scene, 0.0, 1e-7);
    BOOST_TEST(pc.memoryUse().bytes() >= n * (2 * sizeof(Vec<2>) + sizeof(Real)));
    for (const auto& f : pc.memoryUse().fields) BOOST_TEST(f.name != "positionRate");

    const std::string line = describeMemory(use, n);
    BOOST_TEST(line.find(" bytes per particle: particles ") != std::string::npos, line);
    BOOST_TEST(line.find("rates ") != std::string::npos, line);
}

// A Model that lists XSPH stores the correction only while the case switches it on (its own
// vector, xsphRates(); the rate record keeps d v/dt and d rho/dt), and dx/dt adds it.
BOOST_AUTO_TEST_CASE(xsphCorrectionIsStoredOnlyWhileOn)
{
    struct XsphModel : TestModel
    {
        using Terms = terms::TermList<terms::ContinuityEquation, terms::PressureGradient,
                                      terms::XsphCorrection>;
    };
    using Walls = boundary::GhostWalls<2>;
    auto scene = [](Real epsilon) {
        auto cloud = randomCloud(7);
        return FluidScene<XsphModel>(cloud.particles(), cloud.domain(), cloud.kernel(),
                                     cloud.eos(),
                                     XsphModel::Terms(terms::ContinuityEquation{},
                                                      terms::PressureGradient{},
                                                      terms::XsphCorrection(epsilon)),
                                     Walls(std::vector<boundary::PlaneWall<2>>{}));
    };
    auto off = scene(0.0), on = scene(0.5);
    off.computeRates(0.0);
    on.computeRates(0.0);
    const std::size_t n = on.particles().realCount();
    static_assert(sizeof(FluidScene<XsphModel>::StoredRates) == sizeof(terms::Rates<2>));
    BOOST_TEST(off.xsphRates().empty());
    BOOST_TEST(on.xsphRates().size() == n);
    auto ratesGroup = [](const MemoryUse& use) {
        for (const auto& g : use)
            if (g.name == "rates") return g;
        return MemoryGroup{};
    };
    BOOST_TEST(ratesGroup(off.memoryUse()).fields.size() == 1u);
    BOOST_TEST(ratesGroup(on.memoryUse()).bytes() >=
               n * (sizeof(terms::Rates<2>) + sizeof(Vec<2>)));
    Real largest = 0;
    for (std::size_t i = 0; i < n; ++i)
    {
        largest = std::max(largest, on.xsphRates()[i].norm());
        const Vec<2> moved = on.particles().v[i] + on.xsphRates()[i];
        BOOST_TEST((on.positionRate(i).array() == moved.array()).all());
        BOOST_TEST((off.positionRate(i).array() == off.particles().v[i].array()).all());
        // the same sums either way: the correction changes neither d v/dt nor d rho/dt
        BOOST_TEST((on.rates()[i].dvdt - off.rates()[i].dvdt).norm() == 0.0);
    }
    BOOST_TEST(largest > 0.0);
}
