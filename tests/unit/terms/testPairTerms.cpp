// Each fluid term on a two-particle case: sign (direction of the force), Newton's third law
// (m_i a_i = -m_j a_j) and the value against the formula written out by hand.
#define BOOST_TEST_MODULE testPairTerms
#include <boost/test/unit_test.hpp>

#include "sph/kernels/CubicSpline.hpp"
#include "sph/particles/ParticleSet.hpp"
#include "sph/terms/ArtificialStress.hpp"
#include "sph/terms/ArtificialViscosity.hpp"
#include "sph/terms/BodyForce.hpp"
#include "sph/terms/DensityDiffusion.hpp"
#include "sph/terms/ContinuityEquation.hpp"
#include "sph/terms/MorrisViscosity.hpp"
#include "sph/terms/PressureGradient.hpp"
#include "sph/terms/TermList.hpp"
#include "sph/terms/XsphCorrection.hpp"

using namespace sph;
using namespace sph::terms;

namespace
{
struct TwoParticles
{
    ParticleSet<2> ps;
    kernels::CubicSpline<2> W{1.3};

    TwoParticles(Vec<2> xj, Vec<2> vi, Vec<2> vj, double pi, double pj)
    {
        ps.addReal(Vec<2>(0, 0), vi, 1000.0, 1.0, ParticleType::Fluid);
        ps.addReal(xj, vj, 1002.0, 1.5, ParticleType::Fluid);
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
    std::pair<Rates<2>, Rates<2>> apply(const Term& t) const
    {
        FieldView<2> f(ps);
        Rates<2> ri, rj;
        t.pair(f, 0, 1, geometry(0, 1), ri);
        t.pair(f, 1, 0, geometry(1, 0), rj);
        return {ri, rj};
    }
};
} // namespace

BOOST_AUTO_TEST_CASE(pressureRepelsAndConservesMomentum)
{
    TwoParticles c(Vec<2>(1.0, 0.4), Vec<2>::Zero(), Vec<2>::Zero(), 50.0, 80.0);
    auto [ri, rj] = c.apply(PressureGradient{});
    const Vec<2> rij = c.ps.x[0] - c.ps.x[1];
    BOOST_TEST(ri.dvdt.dot(rij) > 0.0);  // i pushed away from j
    BOOST_TEST((c.ps.m[0] * ri.dvdt + c.ps.m[1] * rj.dvdt).norm() < 1e-15);
    const auto g = c.geometry(0, 1);
    const Vec<2> expected =
        -c.ps.m[1] * (50.0 / (1000.0 * 1000.0) + 80.0 / (1002.0 * 1002.0)) * g.gradW;
    BOOST_TEST((ri.dvdt - expected).norm() < 1e-15);
}

BOOST_AUTO_TEST_CASE(morrisViscosityIsDiffusiveAndConservesMomentum)
{
    const double mu = 1e-3;
    TwoParticles c(Vec<2>(0.9, -0.5), Vec<2>(1.0, 0.2), Vec<2>(-0.5, 0.3), 0, 0);
    MorrisViscosity visc(mu, c.W.h());
    auto [ri, rj] = c.apply(visc);
    const Vec<2> vij = c.ps.v[0] - c.ps.v[1];
    BOOST_TEST(ri.dvdt.dot(vij) < 0.0);  // v_i pulled towards v_j: relative motion decays
    BOOST_TEST((c.ps.m[0] * ri.dvdt + c.ps.m[1] * rj.dvdt).norm() < 1e-18);
    const auto g = c.geometry(0, 1);
    const double eta2 = 0.01 * c.W.h() * c.W.h();
    const Vec<2> expected = 2 * mu * c.ps.m[1] / (1000.0 * 1002.0) * g.rij.dot(g.gradW) /
                            (g.r2 + eta2) * vij;
    BOOST_TEST((ri.dvdt - expected).norm() < 1e-18);
}

BOOST_AUTO_TEST_CASE(continuityCompressesApproachingParticles)
{
    // i moves towards j: density must rise at both.
    TwoParticles c(Vec<2>(1.1, 0.0), Vec<2>(0.3, 0.0), Vec<2>(-0.1, 0.0), 0, 0);
    auto [ri, rj] = c.apply(ContinuityEquation{});
    BOOST_TEST(ri.drhodt > 0.0);
    BOOST_TEST(rj.drhodt > 0.0);
    const auto g = c.geometry(0, 1);
    BOOST_TEST(ri.drhodt == c.ps.m[1] * (c.ps.v[0] - c.ps.v[1]).dot(g.gradW),
               boost::test_tools::tolerance(1e-14));
}

BOOST_AUTO_TEST_CASE(bodyForceAddsOncePerParticle)
{
    TermList<ContinuityEquation, BodyForce<2>> list(ContinuityEquation{},
                                                     BodyForce<2>(Vec<2>(2.0, -9.81)));
    Rates<2> r;
    list.particle(0, r);
    BOOST_TEST((r.dvdt - Vec<2>(2.0, -9.81)).norm() == 0.0);
    BOOST_TEST(r.drhodt == 0.0);
}

BOOST_AUTO_TEST_CASE(termListFusesTermsAndSkipsKernelValueWhenUnused)
{
    using List = TermList<ContinuityEquation, PressureGradient, MorrisViscosity>;
    static_assert(!List::needsW, "no listed term needs W");
    static_assert(List::has<MorrisViscosity>() && !List::has<BodyForce<2>>());
    TwoParticles c(Vec<2>(1.0, 0.4), Vec<2>(0.1, 0), Vec<2>(0, 0.2), 50.0, 80.0);
    List list(ContinuityEquation{}, PressureGradient{}, MorrisViscosity(1e-3, c.W.h()));
    auto [fused, unused] = c.apply(list);
    auto [a, a2] = c.apply(ContinuityEquation{});
    auto [b, b2] = c.apply(PressureGradient{});
    auto [v, v2] = c.apply(MorrisViscosity(1e-3, c.W.h()));
    BOOST_TEST(fused.drhodt == a.drhodt);
    BOOST_TEST((fused.dvdt - (b.dvdt + v.dvdt)).norm() < 1e-16);
    BOOST_TEST(List::names() == "continuity pressure Morris");
}

namespace
{
// A term with a switch that counts its pair calls: withActive must not call it when it is off.
struct CountingTerm
{
    static constexpr const char* name = "counting";
    static constexpr unsigned hooks = hook::pair | hook::needsW;
    static std::vector<std::string> keywords() { return {}; }
    bool on;
    mutable int calls = 0;
    bool active() const { return on; }
    template <int Dim>
    void pair(const FieldView<Dim>&, std::size_t, std::size_t, const PairGeometry<Dim>& g,
              Rates<Dim>& r) const
    {
        ++calls;
        if (!on) return;  // as every switchable term: off, it adds nothing
        r.drhodt += g.W;
    }
};

// The pair sums of 'list' for (0, 1) through withActive: its rates and whether it read W(r).
template <class List>
std::pair<Rates<2>, bool> activeSum(const List& list, const TwoParticles& c)
{
    Rates<2> r;
    bool readsW = false;
    list.withActive([&](const auto& active) {
        readsW = std::decay_t<decltype(active)>::needsW;
        active.pair(FieldView<2>(c.ps), 0, 1, c.geometry(0, 1), r);
    });
    return {r, readsW};
}
} // namespace

BOOST_AUTO_TEST_CASE(withActiveSkipsTheTermsACaseSwitchesOff)
{
    // Approaching particles, so the artificial viscosity adds to dv/dt when it is on.
    TwoParticles c(Vec<2>(1.0, 0.4), Vec<2>(0.3, 0), Vec<2>(-0.2, 0.1), 50.0, 80.0);
    using List = TermList<ContinuityEquation, ArtificialViscosity, CountingTerm>;
    for (bool viscous : {false, true})
        for (bool counting : {false, true})
        {
            const ArtificialViscosity av(viscous ? 0.5 : 0.0, 0.0, 10.0, c.W.h());
            const List list(ContinuityEquation{}, av, CountingTerm{counting});
            const auto [r, readsW] = activeSum(list, c);
            BOOST_TEST(list.get<CountingTerm>().calls == (counting ? 1 : 0));
            BOOST_TEST(readsW == counting);  // the only term here that reads W(r)
            // The same sums as every listed term's, bit for bit (an off term adds nothing).
            Rates<2> all;
            list.pair(FieldView<2>(c.ps), 0, 1, c.geometry(0, 1), all);
            BOOST_TEST(r.drhodt == all.drhodt);
            BOOST_TEST(r.dvdt == all.dvdt);
            BOOST_TEST((r.dvdt.norm() > 0) == viscous);
        }
}

BOOST_AUTO_TEST_CASE(artificialViscosityRemovesKineticEnergyOfApproachingPairOnly)
{
    // Seed eqs. (16)-(17): Pi_ij > 0 only for approaching particles; the pair's kinetic energy
    // must decrease (PHYSICS-NOTES' test of the sign), momentum is conserved.
    ArtificialViscosity av(1.0, 1.0, 10.0, 1.3);
    TwoParticles approaching(Vec<2>(1.0, 0.4), Vec<2>(0.5, 0.1), Vec<2>(-0.2, 0.0), 0, 0);
    auto [ri, rj] = approaching.apply(av);
    const auto& ps = approaching.ps;
    const double dKdt = ps.m[0] * ps.v[0].dot(ri.dvdt) + ps.m[1] * ps.v[1].dot(rj.dvdt);
    BOOST_TEST(dKdt < 0.0);
    BOOST_TEST((ps.m[0] * ri.dvdt + ps.m[1] * rj.dvdt).norm() < 1e-14);
    // Receding pair: no artificial viscosity at all.
    TwoParticles receding(Vec<2>(1.0, 0.4), Vec<2>(-0.5, 0.1), Vec<2>(0.2, 0.0), 0, 0);
    auto [qi, qj] = receding.apply(av);
    BOOST_TEST(qi.dvdt.norm() == 0.0);
    BOOST_TEST(qj.dvdt.norm() == 0.0);
}

BOOST_AUTO_TEST_CASE(densityDiffusionMovesDensityFromDenseToLightAndConservesMass)
{
    TwoParticles c(Vec<2>(1.0, 0.4), Vec<2>::Zero(), Vec<2>::Zero(), 0, 0);  // rho 1000, 1002
    DensityDiffusion dd(0.1, c.W.h(), 10.0);
    auto [ri, rj] = c.apply(dd);
    BOOST_TEST(ri.drhodt > 0.0);  // i is the lighter one
    BOOST_TEST(rj.drhodt < 0.0);
    // Volume-weighted rates cancel: total mass sum_i V_i rho_i is unchanged to first order.
    const auto& ps = c.ps;
    const double vi = ps.m[0] / ps.rho[0], vj = ps.m[1] / ps.rho[1];
    BOOST_TEST(std::abs(vi * ri.drhodt + vj * rj.drhodt) < 1e-14 * std::abs(vi * ri.drhodt));
}

BOOST_AUTO_TEST_CASE(hydrostaticDensityDiffusionLeavesWaterAtRestAlone)
{
    // Fourtakas et al. (2019): two fluid particles at the Tait hydrostatic densities of their
    // depths. rho^H_ji is the density step below a free surface, so with i at the surface the
    // correction cancels the diffusion to round-off; deeper, the Tait law stiffens and the step
    // is smaller by the factor (1 + x_i)^(1/gamma - 1), x_i = rho0 g d_i / K: the residual is
    // about (1 - 1/gamma) x_i of the plain term's rate (3.6% here). The plain term (Molteni &
    // Colagrossi) moves density up the column. A wall neighbour takes no part in the corrected sum.
    const double rho0 = 1000, H = 0.5, g = 9.81, gamma = 7;
    const double c0 = 10 * std::sqrt(g * H), K = rho0 * c0 * c0 / gamma;  // the usual c0
    const Vec<2> gravity(0, -g);
    auto hydrostaticRho = [&](double d) { return rho0 * std::pow(1 + rho0 * g * d / K, 1 / gamma); };
    kernels::CubicSpline<2> W(0.2);
    const DensityDiffusion::Hydrostatic water{rho0, gamma, gravity.data(), 2};
    const DensityDiffusion corrected(0.1, W.h(), c0, &water), plain(0.1, W.h(), c0);
    // d(rho_i)/dt from the pair (i at depth dI, j 0.2 below and 0.1 to the side).
    auto rate = [&](const DensityDiffusion& term, double dI, double extraRhoJ, ParticleType typeJ) {
        ParticleSet<2> ps;
        ps.addReal(Vec<2>(0, 0), Vec<2>::Zero(), hydrostaticRho(dI), 1.0, ParticleType::Fluid);
        ps.addReal(Vec<2>(0.1, -0.2), Vec<2>::Zero(), hydrostaticRho(dI + 0.2) + extraRhoJ, 1.0,
                   typeJ);
        PairGeometry<2> geo;
        geo.rij = ps.x[0] - ps.x[1];
        geo.r2 = geo.rij.squaredNorm();
        geo.r = std::sqrt(geo.r2);
        geo.gradW = W.gradient(geo.rij, geo.r);
        BOOST_REQUIRE(geo.gradW.norm() > 0);
        Rates<2> r;
        term.pair(FieldView<2>(ps), 0, 1, geo, r);
        return r.drhodt;
    };
    const ParticleType fluid = ParticleType::Fluid;
    const double plainAtSurface = rate(plain, 0, 0, fluid);
    BOOST_TEST(plainAtSurface > 0.0);  // the upper, lighter particle gains density
    BOOST_TEST(std::abs(rate(corrected, 0, 0, fluid)) < 1e-9 * plainAtSurface);
    const double dI = 0.3, xI = rho0 * g * dI / K, plainDeep = rate(plain, dI, 0, fluid);
    const double residual = std::abs(rate(corrected, dI, 0, fluid)) / plainDeep;
    BOOST_TEST(residual < 1.1 * (1 - 1 / gamma) * xI);
    BOOST_TEST(residual > 0.9 * (1 - 1 / gamma) * xI);
    // Off hydrostatic balance at j by as much as the whole step: the corrected term moves that.
    // (The same density difference as the plain term's, divided by rho_j + step instead of rho_j.)
    const double rhoJ = hydrostaticRho(0.2), step = rhoJ - rho0;
    BOOST_TEST(rate(corrected, 0, step, fluid) == plainAtSurface * rhoJ / (rhoJ + step),
               boost::test_tools::tolerance(1e-9));
    BOOST_TEST(rate(corrected, 0, 0.5, ParticleType::Wall) == 0.0);
}

BOOST_AUTO_TEST_CASE(artificialStressRepelsParticlesInTensionOnly)
{
    // Seed eqs. (18), (19), (21) with Monaghan's |p|: two particles at negative pressure closer
    // than dx0 are pushed apart (the sign the seed's print gets wrong); at positive pressure the
    // term is zero.
    const double dx0 = 1.0;
    TwoParticles tension(Vec<2>(0.8, 0.0), Vec<2>::Zero(), Vec<2>::Zero(), -50.0, -20.0);
    ArtificialStress as(0.3, 4, tension.W.value(dx0));
    auto [ri, rj] = tension.apply(as);
    const Vec<2> rij = tension.ps.x[0] - tension.ps.x[1];
    BOOST_TEST(ri.dvdt.dot(rij) > 0.0);
    BOOST_TEST((tension.ps.m[0] * ri.dvdt + tension.ps.m[1] * rj.dvdt).norm() < 1e-15);
    // Value: R_ij = xi (|p_i|/rho_i^2 + |p_j|/rho_j^2), phi = W(r)/W(dx0).
    const auto g = tension.geometry(0, 1);
    const double R = 0.3 * (50.0 / (1000.0 * 1000.0) + 20.0 / (1002.0 * 1002.0));
    const double phi = g.W / tension.W.value(dx0);
    BOOST_TEST((ri.dvdt + tension.ps.m[1] * R * std::pow(phi, 4) * g.gradW).norm() < 1e-18);
    TwoParticles compressed(Vec<2>(0.8, 0.0), Vec<2>::Zero(), Vec<2>::Zero(), 50.0, 20.0);
    auto [ci, cj] = compressed.apply(as);
    BOOST_TEST(ci.dvdt.norm() == 0.0);
}

BOOST_AUTO_TEST_CASE(xsphMovesPositionTowardsNeighbourVelocity)
{
    // Seed eq. (22): the correction is epsilon sum_j 2 m_j (v_j - v_i)/(rho_i + rho_j) W_ij and
    // leaves the acceleration alone.
    TwoParticles c(Vec<2>(1.0, 0.4), Vec<2>(1.0, 0.0), Vec<2>(0.0, 1.0), 0, 0);
    XsphCorrection xsph(0.5);
    FieldView<2> f(c.ps);
    ComposeRates<2, XsphCorrection> r;
    xsph.pair(f, 0, 1, c.geometry(0, 1), r);
    const Vec<2> expected =
        0.5 * 2 * c.ps.m[1] / (1000.0 + 1002.0) * c.W.value(c.geometry(0, 1).r) * (c.ps.v[1] - c.ps.v[0]);
    BOOST_TEST((r.xsph - expected).norm() < 1e-18);
    BOOST_TEST(r.xsph.dot(c.ps.v[1] - c.ps.v[0]) > 0.0);
    BOOST_TEST(r.dvdt.norm() == 0.0);
}
