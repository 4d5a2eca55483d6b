// The rectangular-duct series (analytic/RectangularDuct.hpp) against known values: the square
// duct's mean/centre ratio 0.4770 (u_max/u_mean = 2.096, Shah & London 1978, Laminar Flow
// Forced Convection in Ducts; Spiga & Morini 1994) and its centre speed 0.07367 F a^2/nu (White,
// Viscous Fluid Flow: 0.2947 F h^2/nu with the half-width h = a/2);
// White's closed-form mean against the series integrated over the section; the two series
// (across y, across z) agreeing where both are summed; a wide duct's centre tending to the plane
// channel F a^2/(8 nu); the start-up reaching the steady flow and starting as u = F t.
#define BOOST_TEST_MODULE testRectangularDuct
#include <boost/test/unit_test.hpp>

#include "sph/analytic/RectangularDuct.hpp"

#include <cmath>

using namespace sph::analytic;

namespace
{
constexpr double a = 1e-3, nu = 1e-6, F = 1e-4;
const double scale = F * a * a / nu;

// Midpoint rule over an n x n grid of the section a x b.
double integratedMean(double b, int n)
{
    double sum = 0;
    for (int i = 0; i < n; ++i)
        for (int j = 0; j < n; ++j)
            sum += ductVelocity((i + 0.5) * a / n, (j + 0.5) * b / n, a, b, F, nu);
    return sum / (double(n) * n);
}
} // namespace

BOOST_AUTO_TEST_CASE(square_duct_mean_over_centre_is_0_4770)
{
    const double centre = ductVelocity(0.5 * a, 0.5 * a, a, a, F, nu);
    const double mean = ductMeanVelocity(a, a, F, nu);
    BOOST_TEST(std::abs(centre / scale - 0.07367) < 1e-5);
    // 0.4770 to the 4 figures quoted (the series give 0.477041)
    BOOST_TEST(std::abs(mean / centre - 0.4770) < 5e-5, "ratio " << mean / centre);
}

BOOST_AUTO_TEST_CASE(closed_form_mean_is_the_integrated_series)
{
    // The midpoint rule is second order: its error at n = 400 is ~1e-5 of the mean.
    for (double b : {a, 2.5 * a, 0.4 * a})
    {
        const double mean = ductMeanVelocity(a, b, F, nu);
        BOOST_TEST(std::abs(integratedMean(b, 400) / mean - 1.0) < 3e-5, "b/a = " << b / a);
    }
}

BOOST_AUTO_TEST_CASE(series_across_y_and_across_z_agree)
{
    // At a point both directions converge, each series summed as written (swapping the axes
    // sums the other one); also the square's symmetry u(y, z) = u(z, y).
    const double b = 1.7 * a;
    for (double y : {0.3 * a, 0.5 * a, 0.9 * a})
        for (double z : {0.2 * b, 0.5 * b, 0.95 * b})
        {
            const double u1 = ductDetail::steadySeries(y, z, a, b, F, nu);
            const double u2 = ductDetail::steadySeries(z, y, b, a, F, nu);
            BOOST_TEST(std::abs(u1 - u2) < 1e-12 * scale, "y " << y << " z " << z);
        }
    BOOST_TEST(std::abs(ductVelocity(0.2 * a, 0.7 * a, a, a, F, nu) -
                        ductVelocity(0.7 * a, 0.2 * a, a, a, F, nu)) < 1e-14 * scale);
    // Next to a wall (dx/2 at 40 across, a corner too) the series still sum to finite values
    // that vanish towards the wall.
    const double corner = ductVelocity(a / 80, a / 80, a, a, F, nu);
    BOOST_TEST(corner > 0);
    BOOST_TEST(corner < ductVelocity(a / 80, 0.5 * a, a, a, F, nu));
    BOOST_TEST(ductVelocity(0, 0.5 * a, a, a, F, nu) == 0.0);
}

BOOST_AUTO_TEST_CASE(wide_duct_centre_is_the_plane_channel)
{
    const double u = ductVelocity(0.5 * a, 10 * a, a, 20 * a, F, nu);
    BOOST_TEST(std::abs(u / (F * a * a / (8 * nu)) - 1.0) < 1e-10);
}

BOOST_AUTO_TEST_CASE(start_up_begins_as_free_acceleration_and_ends_steady)
{
    // nu t / a^2 = 1e-4: the walls are felt within a few sqrt(nu t) = 0.01 a, the centre
    // accelerates freely; at nu t / a^2 = 3 the slowest mode is exp(-6 pi^2) ~ 1e-26 of it.
    const double tShort = 1e-4 * a * a / nu;
    const double centre = ductVelocity(0.5 * a, 0.5 * a, tShort, a, a, F, nu);
    BOOST_TEST(std::abs(centre / (F * tShort) - 1.0) < 1e-6, "centre " << centre / (F * tShort));
    const double tLong = 3 * a * a / nu;
    for (double y : {0.1 * a, 0.5 * a})
        BOOST_TEST(std::abs(ductVelocity(y, 0.3 * a, tLong, a, a, F, nu) -
                            ductVelocity(y, 0.3 * a, a, a, F, nu)) < 1e-13 * scale);
    // the first mode alone at nu t / a^2 = 0.2 (the next, m = 1, n = 3, is e^{-8 pi^2 0.2} ~
    // 1.4e-7 of it, times its smaller amplitude)
    const double t = 0.2 * a * a / nu, y = 0.4 * a, z = 0.6 * a;
    const double lambda = 2 * M_PI * M_PI / (a * a);
    const double first = 16 * F / (nu * M_PI * M_PI * lambda) * std::sin(M_PI * y / a) *
                         std::sin(M_PI * z / a) * std::exp(-nu * lambda * t);
    const double u = ductVelocity(y, z, t, a, a, F, nu);
    BOOST_TEST(std::abs((ductVelocity(y, z, a, a, F, nu) - u) / first - 1.0) < 1e-5);
}
