// Cubic B-spline kernel: normalisation in 1, 2, 3 D, derivative against finite differences,
// continuity at the knots, compact support, and the SPH gradient of a linear field on a lattice.
#define BOOST_TEST_MODULE testCubicSpline
#include <boost/test/unit_test.hpp>

#include "sph/kernels/CubicSpline.hpp"

using namespace sph;

namespace
{
// Integral of W over R^Dim by the midpoint rule on a lattice of spacing s (exact for a
// smooth compactly supported function up to O(s^2)).
template <int Dim>
double integral(const kernels::CubicSpline<Dim>& W, double s)
{
    const int n = static_cast<int>(std::ceil(W.support() / s)) + 1;
    double sum = 0;
    if constexpr (Dim == 1)
        for (int i = -n; i < n; ++i) sum += W.value(std::abs((i + 0.5) * s)) * s;
    else if constexpr (Dim == 2)
        for (int i = -n; i < n; ++i)
            for (int j = -n; j < n; ++j)
                sum += W.value(std::hypot((i + 0.5) * s, (j + 0.5) * s)) * s * s;
    else
        for (int i = -n; i < n; ++i)
            for (int j = -n; j < n; ++j)
                for (int k = -n; k < n; ++k)
                {
                    const double r = std::sqrt(std::pow((i + 0.5) * s, 2) +
                                               std::pow((j + 0.5) * s, 2) +
                                               std::pow((k + 0.5) * s, 2));
                    sum += W.value(r) * s * s * s;
                }
    return sum;
}
} // namespace

BOOST_AUTO_TEST_CASE(normalisedInEveryDimension)
{
    // Midpoint-rule error is O(s^2) with s = h/50: the integral is 1 to better than 1e-4.
    BOOST_TEST(integral(kernels::CubicSpline<1>(0.7), 0.7 / 50) == 1.0,
               boost::test_tools::tolerance(1e-4));
    BOOST_TEST(integral(kernels::CubicSpline<2>(0.7), 0.7 / 50) == 1.0,
               boost::test_tools::tolerance(1e-4));
    BOOST_TEST(integral(kernels::CubicSpline<3>(0.7), 0.7 / 25) == 1.0,
               boost::test_tools::tolerance(1e-3));
}

BOOST_AUTO_TEST_CASE(derivativeMatchesFiniteDifference)
{
    const kernels::CubicSpline<2> W(1.3e-4);
    const double h = W.h();
    for (double q = 0.05; q < 1.99; q += 0.0731)
    {
        const double r = q * h, e = 1e-6 * h;
        const double fd = (W.value(r + e) - W.value(r - e)) / (2 * e);
        BOOST_TEST(W.derivative(r) == fd, boost::test_tools::tolerance(1e-6));
        BOOST_TEST(W.derivative(r) < 0.0);
    }
}

BOOST_AUTO_TEST_CASE(continuousAtKnotsAndCompact)
{
    const kernels::CubicSpline<2> W(2.0);
    const double e = 1e-9;
    // W and dW/dr are continuous at q = 1: the jump over 2e-9 is O(e) (here ~3e-9).
    BOOST_TEST(W.value(2.0 - e) == W.value(2.0 + e), boost::test_tools::tolerance(1e-7));
    BOOST_TEST(W.value(4.0) == 0.0);
    BOOST_TEST(W.value(4.0 + e) == 0.0);
    BOOST_TEST(W.derivative(4.0 + e) == 0.0);
    BOOST_TEST(W.derivative(2.0 - e) == W.derivative(2.0 + e), boost::test_tools::tolerance(1e-8));
    // Central value sigma/h^2.
    BOOST_TEST(W.value(0.0) == 10.0 / (7.0 * M_PI) / 4.0, boost::test_tools::tolerance(1e-14));
}

namespace
{
// Relative error of the lattice SPH gradient sum_j V_j (f_j - f_i) grad_i W_ij of a linear
// field f = a . x at an interior particle, for h = ratio dx; also returns |sum_j V_j grad W|.
std::pair<double, double> latticeGradientError(double ratio)
{
    const double dx = 1.0;
    const kernels::CubicSpline<2> W(ratio * dx);
    const Vec<2> a(0.3, -1.7);
    Vec<2> sum = Vec<2>::Zero(), grad = Vec<2>::Zero();
    const int n = static_cast<int>(std::ceil(2 * ratio)) + 1;
    for (int i = -n; i <= n; ++i)
        for (int j = -n; j <= n; ++j)
        {
            if (i == 0 && j == 0) continue;
            const Vec<2> xj(i * dx, j * dx);
            const Vec<2> g = W.gradient(-xj, xj.norm());
            sum += dx * dx * g;
            grad += dx * dx * a.dot(xj) * g;
        }
    return {(grad - a).norm() / a.norm(), sum.norm()};
}
} // namespace

BOOST_AUTO_TEST_CASE(gradientOnLatticeSumsToZeroAndConvergesForLinearField)
{
    // By symmetry sum_j V_j grad W_ij vanishes exactly at an interior lattice particle; the
    // gradient of a linear field carries the lattice quadrature error of the kernel, about 1%
    // at h = 1.3 dx, and that error must fall as the kernel covers more particles.
    const auto [e13, s13] = latticeGradientError(1.3);
    const auto [e20, s20] = latticeGradientError(2.0);
    const auto [e30, s30] = latticeGradientError(3.0);
    BOOST_TEST_MESSAGE("lattice gradient error h/dx 1.3: " << e13 << ", 2: " << e20 << ", 3: " << e30);
    BOOST_TEST(s13 < 1e-14);
    BOOST_TEST(s20 < 1e-14);
    BOOST_TEST(e13 < 0.015);
    BOOST_TEST(e20 < e13 / 5);
    BOOST_TEST(e30 < e20);
}
