// The library in 3D, pieces without a scene: the cubic spline's 3D normalisation (it integrates
// to 1 on a lattice, its gradient has the first-moment identity) and the solid's 3D stress terms
// on hand-computed cases (Jaumann rate, principal-axis artificial stress, S:S without an implied
// out-of-plane component). The cell list and pair loop in 3D: tests/unit/neighbour/testCellList.
#define BOOST_TEST_MODULE testDim3Terms
#include <boost/test/unit_test.hpp>

#include "sph/boundary/FixedParticles.hpp"
#include "sph/kernels/CubicSpline.hpp"
#include "sph/scene/SolidScene.hpp"
#include "sph/terms/HookeJaumannRate.hpp"
#include "sph/terms/SolidArtificialStress.hpp"

#include <Eigen/Geometry>

#include <cmath>
#include <random>

using namespace sph;

namespace
{
// The lattice sums over points x0 + d (i, j, k) of V W(|x|) and of -V x (x) grad W(x), V = d^3:
// quadratures of int W dV = 1 and int -x (x) grad W dV = I. 'offset' shifts the lattice off the
// kernel's centre, so the symmetric cancellations of a centred lattice do not hide an error.
struct Moments
{
    double integral = 0;
    Tensor<3> firstMoment = Tensor<3>::Zero();
    Vec<3> gradientSum = Vec<3>::Zero();
};

template <class Kernel>
Moments latticeMoments(const Kernel& W, double d, const Vec<3>& offset)
{
    Moments m;
    const int n = static_cast<int>(std::ceil(W.support() / d)) + 1;
    const double V = d * d * d;
    for (int i = -n; i <= n; ++i)
        for (int j = -n; j <= n; ++j)
            for (int k = -n; k <= n; ++k)
            {
                const Vec<3> x = offset + d * Vec<3>(i, j, k);
                const double r = x.norm();
                m.integral += V * W.value(r);
                if (r == 0.0) continue;
                const Vec<3> g = W.gradient(x, r);
                m.firstMoment -= V * x * g.transpose();
                m.gradientSum += V * g;
            }
    return m;
}

// A kernel of the cubic spline's shape with another constant (the 2D one), to show the test
// sees a wrong normalisation.
struct WrongNormalisation : kernels::CubicSpline<3>
{
    explicit WrongNormalisation(double h) : CubicSpline<3>(h) {}
    static constexpr double factor = (10.0 / (7.0 * M_PI)) / (1.0 / M_PI);
    double value(double r) const { return factor * CubicSpline<3>::value(r); }
    Vec<3> gradient(const Vec<3>& x, double r) const
    {
        return factor * CubicSpline<3>::gradient(x, r);
    }
};
} // namespace

// The lattice sums are quadratures of a C2 function whose third derivative jumps on the spheres
// q = 1, 2: their error falls with the spacing d (measured: int W - 1 = 6e-9 and -1e-10, the
// first moment 5e-7 and 2e-8 off I at h/10 and h/20, order 4.5). The tolerance is (d/h)^4
// (1e-4 and 6e-6) and the error must fall at least 8-fold (second order) from h/10 to h/20; the
// 2D constant in 3D is 43% off.
BOOST_AUTO_TEST_CASE(cubicSplineIntegratesToOneIn3D)
{
    const double h = 1.0;
    const kernels::CubicSpline<3> W(h);
    BOOST_TEST(W.sigma() == 1.0 / M_PI);
    const Vec<3> offset(0.31, -0.17, 0.08);
    std::vector<double> momentError;
    for (double d : {h / 10, h / 20})
    {
        const Moments m = latticeMoments(W, d, offset * d);
        const double tol = std::pow(d / h, 4);
        const double moment = (m.firstMoment - Tensor<3>::Identity()).cwiseAbs().maxCoeff();
        BOOST_TEST_MESSAGE("d = h/" << h / d << ": int W - 1 = " << m.integral - 1.0
                                    << ", first moment - I: " << moment);
        BOOST_TEST(std::abs(m.integral - 1.0) < tol);
        BOOST_TEST(moment < tol);
        BOOST_TEST(m.gradientSum.norm() < tol / h);
        momentError.push_back(moment);
        const Moments wrong = latticeMoments(WrongNormalisation(h), d, offset * d);
        BOOST_TEST(std::abs(wrong.integral - 1.0) > 0.4);
        BOOST_TEST((wrong.firstMoment - Tensor<3>::Identity()).cwiseAbs().maxCoeff() > 0.4);
    }
    BOOST_TEST(momentError[1] < momentError[0] / 8);
}

// dW/dr against the centred difference of W: O(delta^2) away from the joints q = 1, 2.
BOOST_AUTO_TEST_CASE(cubicSplineGradientIsTheDerivativeIn3D)
{
    const double h = 0.7, delta = 1e-6 * h;
    const kernels::CubicSpline<3> W(h);
    for (double q : {0.1, 0.5, 0.9, 1.2, 1.7, 1.95})
    {
        const double r = q * h;
        const double fd = (W.value(r + delta) - W.value(r - delta)) / (2 * delta);
        BOOST_TEST(std::abs(W.derivative(r) - fd) < 1e-6 * std::abs(W.derivative(0.5 * h)));
        const Vec<3> x = r * Vec<3>(1, 2, 2) / 3.0;
        BOOST_TEST((W.gradient(x, r) - W.derivative(r) * x / r).norm() < 1e-15 / std::pow(h, 4));
    }
    BOOST_TEST(W.value(2.0 * h) == 0.0);
    BOOST_TEST(std::abs(W.value(0.0) * M_PI * h * h * h - 1.0) < 1e-15);
}

namespace
{
const terms::HookeJaumannRate hooke(2.0);  // shear modulus G = 2

Tensor<3> tensor(std::initializer_list<double> rowMajor)
{
    Tensor<3> t;
    auto it = rowMajor.begin();
    for (int a = 0; a < 3; ++a)
        for (int b = 0; b < 3; ++b) t(a, b) = *it++;
    return t;
}
} // namespace

// A pure strain rate on a stress-free solid: dS/dt = 2 G (eps - tr(eps)/3 I), by hand:
// uniaxial stretching L = diag(3, 0, 0) gives 2 G diag(2, -1, -1); the shear L_xy = L_yx = 1,
// L_yz = L_zy = 0.5 gives 2 G eps (traceless); traceless whatever L.
BOOST_AUTO_TEST_CASE(jaumannRateOfAPureStrainRateIn3D)
{
    const Tensor<3> zero = Tensor<3>::Zero();
    const Tensor<3> uniaxial = hooke.rate<3>(tensor({3, 0, 0, 0, 0, 0, 0, 0, 0}), zero);
    BOOST_TEST((uniaxial - tensor({8, 0, 0, 0, -4, 0, 0, 0, -4})).norm() < 1e-14);
    const Tensor<3> shear = tensor({0, 1, 0, 1, 0, 0.5, 0, 0.5, 0});
    BOOST_TEST((hooke.rate<3>(shear, zero) - 4.0 * shear).norm() < 1e-14);
    std::mt19937 gen(3);
    std::uniform_real_distribution<double> u(-1, 1);
    Tensor<3> L, S;
    for (int a = 0; a < 3; ++a)
        for (int b = 0; b < 3; ++b) L(a, b) = u(gen), S(a, b) = u(gen);
    S = (0.5 * (S + S.transpose())).eval();  // eval: no aliasing
    S -= S.trace() / 3.0 * Tensor<3>::Identity();
    const Tensor<3> dS = hooke.rate<3>(L, S);
    BOOST_TEST(std::abs(dS.trace()) < 1e-14);
    BOOST_TEST((dS - dS.transpose()).norm() < 1e-14);
}

// A rigid rotation carries S as Q S Q^T. About z at rate w an xz shear stress turns into a yz
// one: S0 = e_x (x) e_z + e_z (x) e_x becomes e_y (x) e_z + e_z (x) e_y after a quarter turn
// (RK4, 2000 steps: error ~ (w dt)^4). About a skew axis, the invariants tr S^2, tr S^3 and
// det S stay (to the integration's accuracy) what they were.
BOOST_AUTO_TEST_CASE(jaumannRateRotatesTheStressRigidlyIn3D)
{
    auto rotate = [](const Vec<3>& axis, double w, Tensor<3> S, double t, int steps) {
        Tensor<3> L;  // v = w axis x r: L = w [axis]_x
        const Vec<3> a = axis.normalized();
        L << 0, -a[2], a[1], a[2], 0, -a[0], -a[1], a[0], 0;
        L *= w;
        const double dt = t / steps;
        for (int s = 0; s < steps; ++s)
        {
            const Tensor<3> k1 = hooke.rate<3>(L, S);
            const Tensor<3> k2 = hooke.rate<3>(L, S + 0.5 * dt * k1);
            const Tensor<3> k3 = hooke.rate<3>(L, S + 0.5 * dt * k2);
            const Tensor<3> k4 = hooke.rate<3>(L, S + dt * k3);
            S += dt / 6.0 * (k1 + 2 * k2 + 2 * k3 + k4);
        }
        return S;
    };
    const double w = 3.0;
    const Tensor<3> xz = tensor({0, 0, 1, 0, 0, 0, 1, 0, 0});
    const Tensor<3> yz = tensor({0, 0, 0, 0, 0, 1, 0, 1, 0});
    BOOST_TEST((rotate(Vec<3>(0, 0, 1), w, xz, 0.5 * M_PI / w, 2000) - yz).norm() < 1e-10);

    const Tensor<3> S0 = tensor({1.0, 0.4, -0.3, 0.4, -0.2, 0.7, -0.3, 0.7, -0.8});
    const Vec<3> axis(1.0, -2.0, 0.5);
    const double t = 1.3;
    const Tensor<3> S = rotate(axis, w, S0, t, 4000);
    const Tensor<3> Q = Eigen::AngleAxisd(w * t, axis.normalized()).toRotationMatrix();
    BOOST_TEST((S - Q * S0 * Q.transpose()).norm() < 1e-9);
    BOOST_TEST(std::abs((S * S).trace() - (S0 * S0).trace()) < 1e-9);
    BOOST_TEST(std::abs((S * S * S).trace() - (S0 * S0 * S0).trace()) < 1e-9);
    BOOST_TEST(std::abs(S.determinant() - S0.determinant()) < 1e-9);
    BOOST_TEST((S - S0).norm() > 0.5);  // it did rotate
}

// R = Q diag(r) Q^T with r_k = -xi s_k / rho^2 for the principal stresses s_k > 0, else 0.
BOOST_AUTO_TEST_CASE(artificialStressInThreePrincipalDirections)
{
    const double xi = 0.3, rho = 2.0, k = -xi / (rho * rho);
    // Principal axes along x, y, z: R is diagonal, tension only.
    const Tensor<3> R0 = terms::SolidArtificialStress::particleStress(
        tensor({1, 0, 0, 0, -1, 0, 0, 0, 2}), rho, xi);
    BOOST_TEST((R0 - tensor({k, 0, 0, 0, 0, 0, 0, 0, 2 * k})).norm() < 1e-15);
    // Pure shear sigma_xy = tau: principal stresses tau, -tau, 0 along (1, 1, 0)/sqrt 2,
    // (1, -1, 0)/sqrt 2, z; so R = k tau / 2 [[1, 1, 0], [1, 1, 0], [0, 0, 0]].
    const double tau = 5.0;
    const Tensor<3> Rs = terms::SolidArtificialStress::particleStress(
        tensor({0, tau, 0, tau, 0, 0, 0, 0, 0}), rho, xi);
    BOOST_TEST((Rs - 0.5 * k * tau * tensor({1, 1, 0, 1, 1, 0, 0, 0, 0})).norm() < 1e-14);
    // Principal axes turned by 40 degrees about (1, 1, 1): R is turned with them.
    const Tensor<3> Q = Eigen::AngleAxisd(0.7, Vec<3>(1, 1, 1).normalized()).toRotationMatrix();
    const Vec<3> s(2.0, -1.0, 0.5);
    const Tensor<3> sigma = Q * s.asDiagonal() * Q.transpose();
    const Vec<3> r(k * 2.0, 0.0, k * 0.5);
    const Tensor<3> expected = Q * r.asDiagonal() * Q.transpose();
    BOOST_TEST((terms::SolidArtificialStress::particleStress(sigma, rho, xi) - expected).norm() <
               1e-14);
    // In the x-y plane with sigma_zz in compression, the 3D R's x-y block is the 2D R.
    Tensor<2> sigma2;
    sigma2 << 1.5, 0.8, 0.8, -0.4;
    Tensor<3> sigma3 = Tensor<3>::Zero();
    sigma3.topLeftCorner<2, 2>() = sigma2;
    sigma3(2, 2) = -1.0;
    const Tensor<3> R3 = terms::SolidArtificialStress::particleStress(sigma3, rho, xi);
    const Tensor<2> R2 = terms::SolidArtificialStress::particleStress(sigma2, rho, xi);
    BOOST_TEST((R3.topLeftCorner<2, 2>() - R2).norm() < 1e-14);
    BOOST_TEST(R3.row(2).norm() < 1e-15);
}

namespace
{
template <int Dim>
using TestSolidModel = SolidModel<Dim, boundary::FixedParticles<Dim>>;
}

// S:S in 3D is the sum of the nine squares; in 2D it adds the implied S_zz = -(S_xx + S_yy):
// S = diag(1, 2) in 2D is diag(1, 2, -3) in 3D, 14 either way.
BOOST_AUTO_TEST_CASE(deviatoricSquaredHasNoImpliedComponentIn3D)
{
    materials::ElasticSolid<TestSolidModel<3>> solid3(eos::LinearSolid(1000, 10), 1, {0});
    solid3.deviatoricStress()[0] = tensor({1, 0.5, 0, 0.5, 2, 0, 0, 0, 3});
    BOOST_TEST(solid3.deviatoricSquared(0) == 1 + 4 + 9 + 2 * 0.25);
    materials::ElasticSolid<TestSolidModel<2>> solid2(eos::LinearSolid(1000, 10), 1, {0});
    solid2.deviatoricStress()[0] << 1, 0, 0, 2;
    BOOST_TEST(solid2.deviatoricSquared(0) == 14.0);
}
