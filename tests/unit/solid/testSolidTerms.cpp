// The elastic-solid terms: the principal-axis artificial stress (eq. 20) against its definition,
// the Jaumann rate of Hooke's law (eq. 11) on rigid rotation and pure straining, the SPH velocity
// gradient on a lattice (standard and corrected), the solid momentum equation (eq. 9) on two
// particles and its momentum conservation on a random cloud, the material constants.
#define BOOST_TEST_MODULE testSolidTerms
#include <boost/test/unit_test.hpp>

#include "sph/eos/LinearSolid.hpp"
#include "sph/io/Dictionary.hpp"
#include "sph/kernels/CubicSpline.hpp"
#include "sph/particles/ParticleSet.hpp"
#include "sph/solid/ElasticMaterial.hpp"
#include "sph/terms/ArtificialViscosity.hpp"
#include "sph/terms/HookeJaumannRate.hpp"
#include "sph/terms/XsphCorrection.hpp"
#include "sph/terms/PressureGradient.hpp"
#include "sph/terms/SolidArtificialStress.hpp"
#include "sph/terms/SolidMomentum.hpp"
#include "sph/terms/TermList.hpp"
#include "sph/terms/VelocityGradient.hpp"

#include <cmath>
#include <random>

using namespace sph;
using namespace sph::terms;

namespace
{
Tensor<2> rotation(Real theta)
{
    Tensor<2> Q;
    Q << std::cos(theta), -std::sin(theta), std::sin(theta), std::cos(theta);
    return Q;
}

Real maxAbs(const Tensor<2>& a) { return a.cwiseAbs().maxCoeff(); }

// Particles with per-particle stress tensors, as SolidScene lays them out.
struct SolidParticles
{
    ParticleSet<2> ps;
    std::vector<Tensor<2>> S, stressRho2, R;
    kernels::CubicSpline<2> W{1.3};

    void add(const Vec<2>& x, const Vec<2>& v, Real rho, Real m, const Tensor<2>& sigma)
    {
        ps.addReal(x, v, rho, m, ParticleType::Solid);
        S.push_back(sigma);  // p = 0: sigma = S
        stressRho2.push_back(sigma / (rho * rho));
        R.push_back(SolidArtificialStress::particleStress(sigma, rho, 0.3));
    }
    SolidFieldView<2> view() const
    {
        return SolidFieldView<2>(ps, S.data(), stressRho2.data(), R.data());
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
    using SolidRates2 = ComposeRates<2, VelocityGradient, XsphCorrection, HookeJaumannRate>;
    template <class Term>
    SolidRates2 sum(const Term& t, std::size_t i) const
    {
        SolidRates2 r;
        const auto f = view();
        for (std::size_t j = 0; j < ps.size(); ++j)
        {
            if (j == i) continue;
            const auto g = geometry(i, j);
            if (g.r >= W.support()) continue;
            t.pair(f, i, j, g, r);
        }
        return r;
    }
};
} // namespace

// ---- artificial stress in principal axes (eq. 20) -------------------------------------------

BOOST_AUTO_TEST_CASE(artificialStressActsOnTheTensilePrincipalDirectionOnly)
{
    const Real xi = 0.3, rho = 2.0;
    for (Real theta : {0.0, 0.3, M_PI / 4, 1.0, M_PI / 2, 2.5, -0.7})
    {
        const Tensor<2> Q = rotation(theta);
        const Tensor<2> sigma = Q * Vec<2>(5.0, -3.0).asDiagonal() * Q.transpose();
        const Tensor<2> expected = Q * Vec<2>(-xi * 5.0 / (rho * rho), 0.0).asDiagonal() * Q.transpose();
        const Tensor<2> R = SolidArtificialStress::particleStress(sigma, rho, xi);
        BOOST_TEST(maxAbs(R - expected) < 1e-13, "theta " << theta << ": R = " << R);
        // R is symmetric and has exactly one non-zero principal value, along the tension.
        BOOST_TEST(std::abs(R(0, 1) - R(1, 0)) < 1e-15);
        BOOST_TEST(std::abs(R.determinant()) < 1e-13);
    }
}

BOOST_AUTO_TEST_CASE(artificialStressAllTensileAllCompressive)
{
    const Real xi = 0.3, rho = 1.5;
    Tensor<2> tension;
    tension << 4.0, 1.0, 1.0, 3.0;  // both principal values > 0
    BOOST_TEST(maxAbs(SolidArtificialStress::particleStress(tension, rho, xi) +
                      xi * tension / (rho * rho)) < 1e-13);
    Tensor<2> compression;
    compression << -4.0, 1.0, 1.0, -3.0;  // both < 0
    BOOST_TEST(maxAbs(SolidArtificialStress::particleStress(compression, rho, xi)) == 0.0);
    // Equal normal stresses, no shear: atan2(0, 0) = 0 must not produce NaN.
    const Tensor<2> iso = 2.0 * Tensor<2>::Identity();
    BOOST_TEST(maxAbs(SolidArtificialStress::particleStress(iso, rho, xi) + xi * iso / (rho * rho)) < 1e-14);
}

BOOST_AUTO_TEST_CASE(artificialStressOfPureShearIsNotCartesian)
{
    // sigma_xy = tau only: principal values +-tau at 45 degrees. The principal-axis R has equal
    // diagonal and off-diagonal parts, -xi tau / (2 rho^2); a per-component rule would give
    // R_xx = R_yy = 0 (normal stresses are zero) and R_xy = -xi tau / rho^2.
    const Real xi = 0.3, rho = 1.0, tau = 2.0;
    Tensor<2> shear;
    shear << 0.0, tau, tau, 0.0;
    const Tensor<2> R = SolidArtificialStress::particleStress(shear, rho, xi);
    const Real a = -xi * tau / 2;
    BOOST_TEST(std::abs(R(0, 0) - a) < 1e-14);
    BOOST_TEST(std::abs(R(1, 1) - a) < 1e-14);
    BOOST_TEST(std::abs(R(0, 1) - a) < 1e-14);
}

BOOST_AUTO_TEST_CASE(artificialStress3dMatches2d)
{
    const Real xi = 0.3, rho = 1.2;
    Tensor<2> s2;
    s2 << 1.0, 2.0, 2.0, -1.5;
    Tensor<3> s3 = Tensor<3>::Zero();
    s3.topLeftCorner<2, 2>() = s2;
    s3(2, 2) = -7.0;  // compressive out of plane: no contribution
    const Tensor<3> R3 = SolidArtificialStress::particleStress(s3, rho, xi);
    const Tensor<2> R2 = SolidArtificialStress::particleStress(s2, rho, xi);
    BOOST_TEST((R3.topLeftCorner<2, 2>() - R2).cwiseAbs().maxCoeff() < 1e-12);
    BOOST_TEST(std::abs(R3(2, 2)) < 1e-12);
}

BOOST_AUTO_TEST_CASE(artificialStressRepelsParticlesInTensionMoreWhenCloser)
{
    // Two particles in tension along x: the stress term attracts them, the artificial stress
    // pushes them apart, and more strongly at smaller separation (phi^n).
    Tensor<2> tension = Tensor<2>::Zero();
    tension(0, 0) = 1e3;
    const kernels::CubicSpline<2> W(1.3);
    const SolidArtificialStress as(0.3, 4, W.value(1.0));
    const SolidMomentum momentum;
    Real previous = 0;
    for (Real d : {1.4, 1.2, 1.0, 0.8})
    {
        SolidParticles sp;
        sp.add(Vec<2>(0, 0), Vec<2>::Zero(), 1.0, 1.0, tension);
        sp.add(Vec<2>(-d, 0), Vec<2>::Zero(), 1.0, 1.0, tension);
        const Real fAs = sp.sum(as, 0).dvdt[0];
        const Real fStress = sp.sum(momentum, 0).dvdt[0];
        BOOST_TEST(fStress < 0.0);  // tension pulls i (on the right) towards j
        BOOST_TEST(fAs > 0.0);      // artificial stress pushes it away
        BOOST_TEST(fAs > previous); // stronger when closer
        previous = fAs;
        // Newton's third law.
        BOOST_TEST(std::abs(sp.sum(as, 0).dvdt[0] + sp.sum(as, 1).dvdt[0]) < 1e-12 * fAs);
    }
}

// ---- Jaumann rate (eq. 11) ------------------------------------------------------------------

BOOST_AUTO_TEST_CASE(jaumannRateRotatesStressWithARigidRotation)
{
    // v = omega (-y, x): L = omega [[0, -1], [1, 0]], no strain. S(t) must be Q(t) S0 Q(t)^T.
    const HookeJaumannRate hooke(1e6);
    const Real omega = 3.0;
    Tensor<2> L;
    L << 0.0, -omega, omega, 0.0;
    Tensor<2> S0;
    S0 << 5.0, 2.0, 2.0, -1.0;
    Tensor<2> S = S0;
    const Real T = (M_PI / 4) / omega;  // an eighth of a turn
    const int steps = 2000;
    const Real dt = T / steps;
    for (int k = 0; k < steps; ++k)  // classical RK4
    {
        const Tensor<2> k1 = hooke.rate<2>(L, S);
        const Tensor<2> k2 = hooke.rate<2>(L, S + 0.5 * dt * k1);
        const Tensor<2> k3 = hooke.rate<2>(L, S + 0.5 * dt * k2);
        const Tensor<2> k4 = hooke.rate<2>(L, S + dt * k3);
        S += dt / 6 * (k1 + 2 * k2 + 2 * k3 + k4);
    }
    const Tensor<2> expected = rotation(M_PI / 4) * S0 * rotation(M_PI / 4).transpose();
    BOOST_TEST(maxAbs(S - expected) < 1e-10, "S = " << S << "\nexpected " << expected);
    // With the wrong sign of the rotation terms S would turn the other way:
    const Tensor<2> wrong = rotation(-M_PI / 4) * S0 * rotation(-M_PI / 4).transpose();
    BOOST_TEST(maxAbs(S - wrong) > 1.0);
}

BOOST_AUTO_TEST_CASE(jaumannRateOfStraining)
{
    const Real mu = 2.0e6, a = 0.1;
    const HookeJaumannRate hooke(mu);
    // Simple shear v_x = a y: e_xy = a/2, Omega_xy = a/2; from S = 0 only 2 mu e' survives.
    Tensor<2> L = Tensor<2>::Zero();
    L(0, 1) = a;
    Tensor<2> r = hooke.rate<2>(L, Tensor<2>::Zero());
    BOOST_TEST(std::abs(r(0, 1) - mu * a) < 1e-9);
    BOOST_TEST(std::abs(r(1, 0) - mu * a) < 1e-9);
    BOOST_TEST(std::abs(r(0, 0)) < 1e-9);
    BOOST_TEST(std::abs(r(1, 1)) < 1e-9);
    // Uniaxial plane-strain compression v_x = -a x: tr e = -a, deviator with the 3D 1/3.
    L = Tensor<2>::Zero();
    L(0, 0) = -a;
    r = hooke.rate<2>(L, Tensor<2>::Zero());
    BOOST_TEST(std::abs(r(0, 0) - 2 * mu * (-a + a / 3)) < 1e-6);
    BOOST_TEST(std::abs(r(1, 1) - 2 * mu * (a / 3)) < 1e-6);
    // Implied S_zz rate = -(r_xx + r_yy) = 2 mu a / 3 = 2 mu (0 - tr e / 3): plane strain.
    BOOST_TEST(std::abs(-(r(0, 0) + r(1, 1)) - 2 * mu * a / 3) < 1e-6);
}

// ---- velocity gradient ----------------------------------------------------------------------

namespace
{
// A square lattice (spacing 1, h = 1.3) of 15 x 15 particles, velocity G x.
SolidParticles lattice(const Tensor<2>& G, const Vec<2>& offset = Vec<2>::Zero())
{
    SolidParticles sp;
    for (int j = 0; j < 15; ++j)
        for (int i = 0; i < 15; ++i)
        {
            const Vec<2> x(i, j);
            sp.add(x, offset + G * x, 1.0, 1.0, Tensor<2>::Zero());
        }
    return sp;
}
} // namespace

BOOST_AUTO_TEST_CASE(velocityGradientOfLinearFields)
{
    Tensor<2> G;
    G << 0.3, -0.7, 0.2, 0.5;
    const auto sp = lattice(G, Vec<2>(4.0, -2.0));
    const VelocityGradient standard(false), corrected(true);
    const std::size_t centre = 7 * 15 + 7, surface = 7, corner = 0;
    const auto f = sp.view();
    auto eval = [&](const VelocityGradient& t, std::size_t i) {
        auto r = sp.sum(t, i);
        t.finish(f, i, r);
        return r.gradV;
    };
    // Inside: L = G B with the lattice normalisation B = sum_j V_j (r_j - r_i) (x) grad W, which
    // for the cubic spline on a square lattice at h = 1.3 dx is 1.0105 I (the kernel's
    // quadrature error; computed by hand from the kernel): L = 1.0105 G, to round-off.
    BOOST_TEST(maxAbs(eval(standard, centre) - 1.010543 * G) < 1e-6);
    BOOST_TEST(maxAbs(eval(corrected, centre) - G) < 1e-12);
    // On the free surface y = 0 the standard form misses the outer half of the kernel: d/dy is
    // off by tens of percent; the corrected form is exact there and in the corner.
    BOOST_TEST(std::abs(eval(standard, surface)(0, 1) - G(0, 1)) > 0.2 * std::abs(G(0, 1)));
    BOOST_TEST(maxAbs(eval(corrected, surface) - G) < 1e-12);
    BOOST_TEST(maxAbs(eval(corrected, corner) - G) < 1e-12);
    // A uniform velocity (rigid translation) has no gradient, even at the surface.
    const auto uniform = lattice(Tensor<2>::Zero(), Vec<2>(3.0, 1.0));
    BOOST_TEST(maxAbs(uniform.sum(standard, surface).gradV) < 1e-14);
}

// ---- momentum equation (eq. 9) --------------------------------------------------------------

BOOST_AUTO_TEST_CASE(solidMomentumWithIsotropicStressIsThePressureTerm)
{
    // sigma = -p I: eq. (9) is the fluid's eq. (5).
    SolidParticles sp;
    sp.add(Vec<2>(0, 0), Vec<2>::Zero(), 1.0, 1.0, -300.0 * Tensor<2>::Identity());
    sp.add(Vec<2>(0.9, 0.4), Vec<2>::Zero(), 1.1, 1.5, -200.0 * Tensor<2>::Identity());
    sp.ps.p[0] = 300.0;
    sp.ps.p[1] = 200.0;
    const auto solid = sp.sum(SolidMomentum(), 0).dvdt;
    Rates<2> fluid;
    PressureGradient().pair(FieldView<2>(sp.ps), 0, 1, sp.geometry(0, 1), fluid);
    BOOST_TEST((solid - fluid.dvdt).norm() < 1e-12 * fluid.dvdt.norm());
    BOOST_TEST(solid.dot(sp.ps.x[0] - sp.ps.x[1]) > 0.0);  // compression repels
}

BOOST_AUTO_TEST_CASE(solidTermsConserveLinearMomentumOnARandomCloud)
{
    std::mt19937 rng(5);
    std::uniform_real_distribution<Real> u(-1.0, 1.0);
    SolidParticles sp;
    for (int k = 0; k < 60; ++k)
    {
        Tensor<2> sigma;
        sigma << 1e3 * u(rng), 1e3 * u(rng), 0, 1e3 * u(rng);
        sigma(1, 0) = sigma(0, 1);
        sp.add(Vec<2>(3 * u(rng), 3 * u(rng)), Vec<2>(u(rng), u(rng)), 1.0 + 0.1 * u(rng),
               1.0 + 0.2 * u(rng), sigma);
    }
    const kernels::CubicSpline<2> W(1.3);
    const auto terms = TermList<SolidMomentum, ArtificialViscosity, SolidArtificialStress>(
        SolidMomentum(), ArtificialViscosity(1.0, 1.0, 40.0, 1.3),
        SolidArtificialStress(0.3, 4, W.value(0.5)));
    Vec<2> total = Vec<2>::Zero();
    Real scale = 0;
    for (std::size_t i = 0; i < sp.ps.size(); ++i)
    {
        const auto r = sp.sum(terms, i);
        total += sp.ps.m[i] * r.dvdt;
        scale += sp.ps.m[i] * r.dvdt.norm();
    }
    BOOST_TEST(scale > 0.0);
    BOOST_TEST(total.norm() < 1e-13 * scale, "sum m a = " << total.transpose() << " of " << scale);
}

// ---- material and equation of state ---------------------------------------------------------

BOOST_AUTO_TEST_CASE(materialConstantsAndEquationOfState)
{
    const auto d = io::Dictionary::fromString("rho0 1; E 1e7; nu 0.4;", "solidProperties");
    const auto m = solid::ElasticMaterial::read(d);
    BOOST_TEST(std::abs(m.bulkModulus() - 1e7 / (3 * 0.2)) < 1e-6);
    BOOST_TEST(std::abs(m.shearModulus() - 1e7 / 2.8) < 1e-6);
    BOOST_TEST(std::abs(m.c0() - std::sqrt(1e7 / 0.6)) < 1e-9);
    BOOST_TEST(m.longitudinalSpeed() > m.c0());
    const auto eos = m.eos();
    BOOST_TEST(std::abs(eos.pressure(1.01) - m.c0() * m.c0() * 0.01) < 1e-6);
    BOOST_TEST(std::abs(eos.bulkModulus() - m.bulkModulus()) < 1e-6);
    // d e / d rho = p / rho^2 (finite difference), and e >= 0 on both sides of rho0.
    for (Real rho : {0.95, 1.03})
    {
        const Real dr = 1e-6;
        const Real dedrho = (eos.energyPerMass(rho + dr) - eos.energyPerMass(rho - dr)) / (2 * dr);
        BOOST_TEST(std::abs(dedrho - eos.pressure(rho) / (rho * rho)) < 1e-5 * std::abs(dedrho));
        BOOST_TEST(eos.energyPerMass(rho) > 0.0);
    }
    for (const char* bad : {"rho0 1; E 1e7; nu 0.5;", "rho0 1; E 1e7; nu 0.6;", "rho0 1; E 1e7; nu -0.1;"})
        BOOST_CHECK_THROW(solid::ElasticMaterial::read(io::Dictionary::fromString(bad, "s")),
                          FatalError);
}

// ---- kernel-corrected pair (issue 5, oscillating plate) -------------------------------------

// The work the momentum equation does, sum_i m_i v_i . dv_i/dt, must be minus the stress power
// sum_i V_i sigma_i : L_i of the velocity gradient the stress rate is built from (the discrete
// form of int sigma : grad v = -int v . div sigma on a traction-free body): otherwise the scheme
// creates or destroys elastic energy, and its stiffness is not that of its own strain measure.
// On an irregular cloud of uniform density: the standard pair (eq. 9 with the seed's gradient)
// and the kernelCorrected pair (B^{-1} in both) balance to round-off; the gradient corrected
// alone ('corrected', the only corrected option before) does not.
BOOST_AUTO_TEST_CASE(correctedMomentumIsTheAdjointOfTheCorrectedGradient)
{
    std::mt19937 gen(7);
    std::uniform_real_distribution<Real> jitter(-0.25, 0.25), u(-1.0, 1.0);
    SolidParticles sp;
    for (int j = 0; j < 6; ++j)
        for (int i = 0; i < 12; ++i)
        {
            Tensor<2> sigma;
            sigma << u(gen), u(gen), 0, u(gen);
            sigma(1, 0) = sigma(0, 1);
            sp.add(Vec<2>(i + jitter(gen), j + jitter(gen)), Vec<2>(u(gen), u(gen)), 1.0, 1.0, sigma);
        }
    const std::size_t n = sp.ps.size();
    const VelocityGradient standard(false), gradientOnly(true), both(true, true);
    BOOST_TEST(!gradientOnly.correctsMomentum());
    BOOST_TEST(both.correctsMomentum());
    std::vector<Tensor<2>> Binv(n);
    for (std::size_t i = 0; i < n; ++i)
        Binv[i] =
            VelocityGradient::normalisationInverse<2>(sp.sum(gradientOnly, i).gradVNormalisation);
    const SolidMomentum momentum;
    // work + stress power, relative to the stress power
    auto imbalance = [&](const VelocityGradient& grad, bool correctMomentum) {
        auto f = sp.view();
        if (correctMomentum) f.normInv = Binv.data();
        Real work = 0, power = 0;
        for (std::size_t i = 0; i < n; ++i)
        {
            ComposeRates<2, VelocityGradient, XsphCorrection, HookeJaumannRate> r;
            for (std::size_t j = 0; j < n; ++j)
            {
                if (j == i) continue;
                const auto g = sp.geometry(i, j);
                if (g.r >= sp.W.support()) continue;
                grad.pair(f, i, j, g, r);
                momentum.pair(f, i, j, g, r);
            }
            grad.finish(f, i, r);
            work += sp.ps.m[i] * sp.ps.v[i].dot(r.dvdt);
            power += sp.ps.m[i] / sp.ps.rho[i] * (sp.S[i].cwiseProduct(r.gradV)).sum();
        }
        return std::abs(work + power) / std::abs(power);
    };
    BOOST_TEST(imbalance(standard, false) < 1e-12);
    BOOST_TEST(imbalance(both, true) < 1e-12);
    BOOST_TEST(imbalance(gradientOnly, false) > 1e-2);
}
