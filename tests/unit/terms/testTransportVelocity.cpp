// The transport-velocity correction (Adami, Hu & Adams 2013): no push on an even lattice, a push
// back towards even spacing on a displaced particle, particles moved without any change of the
// momentum, the continuity equation with the transport velocity, and the dictionary entry's
// errors.
#define BOOST_TEST_MODULE testTransportVelocity
#include <boost/test/unit_test.hpp>

#include "sph/boundary/GhostWalls.hpp"
#include "sph/core/FatalError.hpp"
#include "sph/eos/Tait.hpp"
#include "sph/integrators/Leapfrog.hpp"
#include "sph/kernels/CubicSpline.hpp"
#include "sph/scene/FluidScene.hpp"
#include "sph/terms/ContinuityEquation.hpp"
#include "sph/terms/TermList.hpp"
#include "sph/terms/TransportVelocity.hpp"
#include "sph/terms/XsphCorrection.hpp"

#include <cmath>
#include <random>

using namespace sph;

namespace
{
// Only the density and the particle motion: no force acts on v at all.
struct TransportModel
{
    static constexpr int dim = 2;
    using Kernel = kernels::CubicSpline<2>;
    using Eos = eos::Tait;
    using Terms = terms::TermList<terms::ContinuityEquation, terms::XsphCorrection,
                                  terms::TransportVelocity>;
    using Boundary = boundary::GhostWalls<2>;
    using Integrator = integrators::Leapfrog<2>;
};

constexpr double dx = 1e-3, h = 1.3e-3, rho0 = 1000.0, c0 = 10.0, pb = rho0 * c0 * c0;
constexpr int nx = 20, ny = 16;

// An even lattice in a periodic box (between ghost walls across y if 'walls' are given);
// 'jitter' displaces every particle at random.
FluidScene<TransportModel> lattice(double jitter, unsigned seed = 1,
                                   std::vector<boundary::PlaneWall<2>> walls = {})
{
    std::mt19937 gen(seed);
    std::uniform_real_distribution<double> u(-jitter * dx, jitter * dx);
    ParticleSet<2> ps;
    for (int j = 0; j < ny; ++j)
        for (int i = 0; i < nx; ++i)
            ps.addReal(Vec<2>((i + 0.5) * dx + u(gen), (j + 0.5) * dx + u(gen)), Vec<2>::Zero(),
                       rho0, rho0 * dx * dx, ParticleType::Fluid);
    Domain<2> d;
    d.upper = Vec<2>(nx * dx, ny * dx);
    d.periodic = {true, walls.empty()};
    for (auto& x : ps.x) d.wrap(x);
    return FluidScene<TransportModel>(
        std::move(ps), d, kernels::CubicSpline<2>(h), eos::Tait(rho0, c0, 7.0, 0.0),
        TransportModel::Terms(terms::ContinuityEquation{}, terms::XsphCorrection(0.0),
                              terms::TransportVelocity(pb)),
        boundary::GhostWalls<2>(std::move(walls)));
}

// |a_b| of a particle whose neighbour sum is off by one neighbour's share: the scale of the term.
double accelerationScale() { return pb / (rho0 * h); }

double rmsTransportAcceleration(const FluidScene<TransportModel>& scene)
{
    double sum = 0;
    for (const auto& r : scene.rates()) sum += r.transport.squaredNorm();
    return std::sqrt(sum / scene.rates().size());
}
} // namespace

BOOST_AUTO_TEST_CASE(evenLatticeFeelsNoBackgroundPressure)
{
    auto scene = lattice(0.0);
    scene.computeRates(0.0);
    for (const auto& r : scene.rates())
        BOOST_TEST(r.transport.norm() < 1e-12 * accelerationScale());
}

BOOST_AUTO_TEST_CASE(displacedParticleIsPushedBackTowardsItsSite)
{
    auto scene = lattice(0.0);
    const std::size_t k = 7 * nx + 9;
    const Vec<2> displacement(0.2 * dx, 0.1 * dx);
    scene.particles().x[k] += displacement;
    scene.computeRates(0.0);
    const Vec<2> a = scene.rates()[k].transport;
    BOOST_TEST(a.norm() > 1e-3 * accelerationScale());
    // Against the displacement, within 30 degrees (the lattice is not isotropic).
    BOOST_TEST(a.dot(displacement) < -std::cos(M_PI / 6) * a.norm() * displacement.norm());
}

BOOST_AUTO_TEST_CASE(particlesRelaxTowardsEvenSpacingWithoutMomentum)
{
    auto scene = lattice(0.2);
    integrators::Leapfrog<2> leapfrog;
    scene.computeRates(0.0);
    const double before = rmsTransportAcceleration(scene);
    const Vec<2> x0 = scene.particles().x[0];
    const double dt = 0.25 * h / c0;
    for (int n = 0; n < 200; ++n) leapfrog.step(scene, n * dt, dt);
    const double after = rmsTransportAcceleration(scene);
    BOOST_TEST_MESSAGE("rms a_b before " << before << ", after 200 steps " << after);
    BOOST_TEST(after < 0.5 * before);
    // The particles moved, but the momentum velocity never changed: the term acts on positions.
    BOOST_TEST((scene.particles().x[0] - x0).norm() > 1e-3 * dx);
    for (const auto& v : scene.particles().v) BOOST_TEST(v.norm() == 0.0);
}

namespace
{
// Two fluid particles within each other's support, with velocities, densities, masses and
// transport offsets all different, for the pair sums written out by hand.
struct TwoParticles
{
    ParticleSet<2> ps;
    std::vector<Vec<2>> offset{Vec<2>(0.01, 0.02), Vec<2>(-0.03, 0.04)};
    terms::PairGeometry<2> g;

    TwoParticles()
    {
        ps.addReal(Vec<2>(0, 0), Vec<2>(0.1, -0.2), 1000.0, 1.0, ParticleType::Fluid);
        ps.addReal(Vec<2>(0.6 * dx, 0.8 * dx), Vec<2>(-0.3, 0.05), 1010.0, 1.2, ParticleType::Fluid);
        const kernels::CubicSpline<2> W(h);
        g.rij = ps.x[0] - ps.x[1];
        g.r2 = g.rij.squaredNorm();
        g.r = std::sqrt(g.r2);
        g.gradW = W.gradient(g.rij, g.r);
    }
};
} // namespace

BOOST_AUTO_TEST_CASE(continuityTakesTheTransportVelocity)
{
    TwoParticles two;
    const auto& [ps, offset, g] = two;
    terms::FieldView<2> f(ps);
    terms::Rates<2> plain, transported;
    terms::ContinuityEquation{}.pair(f, 0, 1, g, plain);
    f.transportOffset = offset.data();
    terms::ContinuityEquation{}.pair(f, 0, 1, g, transported);
    const double expectPlain = 1.2 * (ps.v[0] - ps.v[1]).dot(g.gradW);
    const double expect = 1.2 * (ps.v[0] + offset[0] - ps.v[1] - offset[1]).dot(g.gradW);
    BOOST_TEST(plain.drhodt == expectPlain, boost::test_tools::tolerance(1e-14));
    BOOST_TEST(transported.drhodt == expect, boost::test_tools::tolerance(1e-14));
}

namespace
{
std::string errorOf(const std::string& entry)
{
    const auto schemes = io::Dictionary::fromString(entry, "case/system/sphSchemes");
    terms::TermContext<2> c;
    c.schemes = &schemes;
    try
    {
        terms::TransportVelocity::fromCase(c);
    }
    catch (const FatalError& e)
    {
        return e.what();
    }
    return "";
}
} // namespace

BOOST_AUTO_TEST_CASE(dictionaryEntryIsCheckedAndOffByDefault)
{
    const auto none = io::Dictionary::fromString("xsph off;\n", "case/system/sphSchemes");
    terms::TermContext<2> c;
    c.schemes = &none;
    BOOST_TEST(!terms::TransportVelocity::fromCase(c).active());

    const auto on = io::Dictionary::fromString("transportVelocity { backgroundPressure 225; }\n",
                                               "case/system/sphSchemes");
    c.schemes = &on;
    BOOST_TEST(terms::TransportVelocity::fromCase(c).backgroundPressure() == 225.0);

    const std::string misspelt = errorOf("transportVelocity { backgroundPresure 225; }\n");
    BOOST_TEST(misspelt.find("backgroundPresure") != std::string::npos, misspelt);
    BOOST_TEST(misspelt.find("sphSchemes") != std::string::npos, misspelt);
    BOOST_TEST(!errorOf("transportVelocity { backgroundPressure -1; }\n").empty());
    BOOST_TEST(!errorOf("transportVelocity { backgroundPressure 0; }\n").empty());
    BOOST_TEST(!errorOf("transportVelocity { }\n").empty());
    BOOST_TEST(!errorOf("transportVelocity on;\n").empty());
    BOOST_TEST(errorOf("transportVelocity off;\n").empty());
    const auto corrected = io::Dictionary::fromString(
        "transportVelocity { backgroundPressure 1; momentumCorrection on; }\n", "s");
    c.schemes = &corrected;
    BOOST_TEST(terms::TransportVelocity::fromCase(c).momentumCorrection());
    BOOST_TEST(!errorOf("transportVelocity { backgroundPressure 1; momentumCorrection yes; }\n")
                    .empty());
}

// Between ghost walls the mirror images move with their sources: a ghost's transport offset is
// its source's with the component across the wall reversed. (With the ghosts' offset left at 0
// the continuity equation saw the near-wall particles move towards images that stood still:
// in a Poiseuille channel at Re 5 the density fell by 5% and left the density band.)
BOOST_AUTO_TEST_CASE(ghostsMirrorTheTransportOffset)
{
    auto scene = lattice(0.2, 3, {{1, 0.0, +1, Vec<2>::Zero()}, {1, ny * dx, -1, Vec<2>::Zero()}});
    const double dt = 0.25 * h / c0;
    scene.beginStep(dt);
    scene.computeRates(0.0);  // a_b
    const auto firstRates = scene.rates();
    scene.computeRates(0.0);  // the offsets dt/2 a_b, ghosts' included
    const auto& p = scene.particles();
    const auto& offset = scene.transportOffset();
    BOOST_TEST(p.ghostCount() > 0u);
    std::size_t nonZero = 0;
    for (std::size_t g = p.realCount(); g < p.size(); ++g)
    {
        const auto source = static_cast<std::size_t>(-1 - p.id[g]);
        const Vec<2> expected(offset[source][0], -offset[source][1]);
        BOOST_TEST(offset[g][0] == expected[0]);
        BOOST_TEST(offset[g][1] == expected[1]);
        BOOST_TEST((expected[0] == 0.5 * dt * firstRates[source].transport[0]));
        nonZero += offset[g][1] != 0.0;
    }
    BOOST_TEST(nonZero > 0u);
}

// The pair sums of the term written out by hand: a_b, and with 'momentumCorrection on' the
// acceleration (1/m_i) (V_i^2 + V_j^2) 1/2 (A_i + A_j) . grad_i W_ij, A = rho v (v~ - v).
BOOST_AUTO_TEST_CASE(pairSumsWrittenOut)
{
    TwoParticles two;
    const auto& [ps, offset, g] = two;
    terms::FieldView<2> f(ps);
    f.transportOffset = offset.data();
    const double Vi = 1.0 / 1000.0, Vj = 1.2 / 1010.0, weight = (Vi * Vi + Vj * Vj) / 1.0;

    terms::ComposeRates<2, terms::TransportVelocity> plain, corrected;
    terms::TransportVelocity(pb).pair(f, 0, 1, g, plain);
    terms::TransportVelocity(pb, true).pair(f, 0, 1, g, corrected);
    const Vec<2> ab = -pb * weight * g.gradW;
    const Vec<2> Ai = 1000.0 * offset[0].dot(g.gradW) * ps.v[0];
    const Vec<2> Aj = 1010.0 * offset[1].dot(g.gradW) * ps.v[1];
    const Vec<2> aA = 0.5 * weight * (Ai + Aj);
    for (int k = 0; k < 2; ++k)
    {
        BOOST_TEST(plain.transport[k] == ab[k], boost::test_tools::tolerance(1e-13));
        BOOST_TEST(plain.dvdt[k] == 0.0);
        BOOST_TEST(corrected.transport[k] == ab[k], boost::test_tools::tolerance(1e-13));
        BOOST_TEST(corrected.dvdt[k] == aA[k], boost::test_tools::tolerance(1e-13));
    }
    BOOST_TEST(aA.norm() > 0.0);
}
