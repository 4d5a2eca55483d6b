// The fluid artificial stress against seed eqs. (14), (18), (19), (21) written out by hand
// (with Monaghan's |p|, PHYSICS-NOTES): with the pressure term it makes the pair force
// -m_j (p_i/rho_i^2 + p_j/rho_j^2 + R_ij phi_ij^n) grad_i W_ij, R_ij = R_i + R_j, where only a
// particle at negative pressure has R_i = xi |p_i| / rho_i^2 > 0 (repulsive), phi = W(r)/W(dx0).
#define BOOST_TEST_MODULE testArtificialStress
#include <boost/test/unit_test.hpp>

#include "sph/kernels/CubicSpline.hpp"
#include "sph/particles/ParticleSet.hpp"
#include "sph/terms/ArtificialStress.hpp"
#include "sph/terms/PressureGradient.hpp"

#include <cmath>

using namespace sph;
using namespace sph::terms;

namespace
{
constexpr double dx0 = 1.0;

struct Pair
{
    ParticleSet<2> ps;
    kernels::CubicSpline<2> W{1.3 * dx0};

    Pair(double r, double pi, double pj, ParticleType typeJ = ParticleType::Fluid)
    {
        ps.addReal(Vec<2>(0, 0), Vec<2>::Zero(), 990.0, 1.0, ParticleType::Fluid);
        ps.addReal(Vec<2>(r * 0.6, r * 0.8), Vec<2>::Zero(), 1010.0, 1.2, typeJ);
        ps.p[0] = pi;
        ps.p[1] = pj;
    }

    PairGeometry<2> geometry(std::size_t i, std::size_t j) const
    {
        PairGeometry<2> g;
        g.rij = ps.x[i] - ps.x[j];
        g.r2 = g.rij.squaredNorm();
        g.r = std::sqrt(g.r2);
        g.gradW = W.gradient(g.rij, g.r);
        g.W = W.value(g.r);
        return g;
    }

    template <class Term>
    Vec<2> accel(const Term& t, std::size_t i, std::size_t j) const
    {
        FieldView<2> f(ps);
        Rates<2> r;
        t.pair(f, i, j, geometry(i, j), r);
        return r.dvdt;
    }
};

double R(double xi, double p, double rho) { return p < 0 ? xi * -p / (rho * rho) : 0.0; }
} // namespace

BOOST_AUTO_TEST_CASE(eq14WithPressureTermWrittenOut)
{
    for (double r : {0.5, 0.8, 1.0, 1.2})
    {
        Pair c(r, -300.0, -120.0);
        const ArtificialStress as(0.3, 4, c.W.value(dx0));
        const auto g = c.geometry(0, 1);
        const double phi = c.W.value(r) / c.W.value(dx0);
        const double Rij = R(0.3, -300.0, 990.0) + R(0.3, -120.0, 1010.0);
        const Vec<2> expected =
            -c.ps.m[1] * (-300.0 / (990.0 * 990.0) - 120.0 / (1010.0 * 1010.0) + Rij * std::pow(phi, 4)) * g.gradW;
        const Vec<2> got = c.accel(PressureGradient{}, 0, 1) + c.accel(as, 0, 1);
        BOOST_TEST((got - expected).norm() <= 1e-12 * expected.norm());
        // The artificial part alone is repulsive for both particles, and momentum-conserving.
        const Vec<2> ai = c.accel(as, 0, 1), aj = c.accel(as, 1, 0);
        BOOST_TEST(ai.dot(g.rij) > 0.0);
        BOOST_TEST(aj.dot(-g.rij) > 0.0);
        BOOST_TEST((c.ps.m[0] * ai + c.ps.m[1] * aj).norm() <= 1e-15 * c.ps.m[0] * ai.norm());
    }
}

BOOST_AUTO_TEST_CASE(phiIsOneAtTheInitialSpacingAndScalesAsPhiToTheN)
{
    Pair c(dx0, -200.0, -200.0);
    const ArtificialStress as4(0.3, 4, c.W.value(dx0)), as8(0.3, 8, c.W.value(dx0));
    const auto g = c.geometry(0, 1);
    const double Rij = R(0.3, -200.0, 990.0) + R(0.3, -200.0, 1010.0);
    // phi = 1 at r = dx0 whatever n is.
    BOOST_TEST((c.accel(as4, 0, 1) + c.ps.m[1] * Rij * g.gradW).norm() <= 1e-12 * (c.ps.m[1] * Rij * g.gradW).norm());
    BOOST_TEST((c.accel(as8, 0, 1) - c.accel(as4, 0, 1)).norm() <= 1e-12 * c.accel(as4, 0, 1).norm());
    // Closer: the n = 8 term is phi^4 times the n = 4 term, phi = W(0.7)/W(1) > 1.
    Pair close(0.7, -200.0, -200.0);
    const double phi = close.W.value(0.7) / close.W.value(dx0);
    BOOST_TEST(phi > 1.0);
    const Vec<2> a4 = close.accel(as4, 0, 1), a8 = close.accel(as8, 0, 1);
    BOOST_TEST((a8 - std::pow(phi, 4) * a4).norm() <= 1e-12 * a8.norm());
}

BOOST_AUTO_TEST_CASE(onlyParticlesAtNegativePressureContribute)
{
    // p_i < 0, p_j > 0: R_ij = R_i only (the compressed partner adds nothing), so the
    // acceleration is the same as with p_j = 0, and xi |p_j| must not enter.
    Pair mixed(0.8, -300.0, +500.0), zero(0.8, -300.0, 0.0);
    const ArtificialStress as(0.3, 4, mixed.W.value(dx0));
    const Vec<2> a = mixed.accel(as, 0, 1);
    BOOST_TEST(a.dot(mixed.geometry(0, 1).rij) > 0.0);
    BOOST_TEST((a - zero.accel(as, 0, 1)).norm() == 0.0);
    const auto g = mixed.geometry(0, 1);
    const double phi = mixed.W.value(0.8) / mixed.W.value(dx0);
    BOOST_TEST((a + mixed.ps.m[1] * R(0.3, -300.0, 990.0) * std::pow(phi, 4) * g.gradW).norm() <= 1e-12 * a.norm());
    // Both at positive (or zero) pressure: nothing.
    Pair compressed(0.8, 300.0, 0.0);
    BOOST_TEST(compressed.accel(as, 0, 1).norm() == 0.0);
    BOOST_TEST(compressed.accel(as, 1, 0).norm() == 0.0);
    // xi = 0 ('off'): nothing, even in tension.
    const ArtificialStress off(0.0, 4, mixed.W.value(dx0));
    BOOST_TEST(!off.active());
    BOOST_TEST(mixed.accel(off, 0, 1).norm() == 0.0);
}

BOOST_AUTO_TEST_CASE(noArtificialStressAgainstBoundaryParticles)
{
    // A fluid particle in tension next to a boundary particle (seed §4.2) gets none: eq. (18)'s
    // phi is normalised by the fluid lattice's spacing, which a wall particle is not on (the
    // first fluid row is dx0/2 from the wall surface). Against a ghost (the mirrored fluid) and
    // another fluid particle it acts.
    const ArtificialStress as(0.3, 4, Pair(1, 0, 0).W.value(dx0));
    for (ParticleType t : {ParticleType::Wall, ParticleType::WallInterface})
    {
        Pair c(std::sqrt(0.5), -300.0, -100.0, t);
        BOOST_TEST(c.accel(as, 0, 1).norm() == 0.0);
        BOOST_TEST(c.accel(as, 1, 0).norm() == 0.0);
    }
    for (ParticleType t : {ParticleType::Fluid, ParticleType::Ghost})
    {
        Pair c(std::sqrt(0.5), -300.0, -100.0, t);
        BOOST_TEST(c.accel(as, 0, 1).dot(c.geometry(0, 1).rij) > 0.0);
    }
}
