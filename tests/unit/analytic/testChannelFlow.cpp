// The analytic start-up series of the channel flows (analytic/ChannelFlow.hpp) at a short time,
// nu t / L^2 = 1e-9, where ~6e4 terms are summed (n^2 and (2n+1)^3 beyond an int): the flow
// has then only felt the walls within a few sqrt(nu t), so mid-channel the Poiseuille flow is the
// uniform acceleration u = F t, the Couette flow is at rest, and next to the moving plate it is
// Stokes' first problem, u = U0 erfc(d / (2 sqrt(nu t))) at the distance d from the plate.
// Also: at a moderate time the series agree with their steady limit and their first mode.
#define BOOST_TEST_MODULE testChannelFlow
#include <boost/test/unit_test.hpp>

#include "sph/analytic/ChannelFlow.hpp"

#include <cmath>

using namespace sph::analytic;

namespace
{
constexpr double L = 1e-3, nu = 1e-6, U0 = 1e-3, F = 1e-4;
constexpr double tShort = 1e-9 * L * L / nu;  // 1e-9 s
}

BOOST_AUTO_TEST_CASE(poiseuille_mid_channel_accelerates_uniformly_at_a_short_time)
{
    const double u = poiseuilleVelocity(0.5 * L, tShort, L, F, nu);
    BOOST_TEST(std::isfinite(u));
    BOOST_TEST(std::abs(u / (F * tShort) - 1.0) < 1e-3);
}

BOOST_AUTO_TEST_CASE(couette_is_stokes_first_problem_at_a_short_time)
{
    const double delta = 2.0 * std::sqrt(nu * tShort);
    for (double d : {0.5 * delta, delta, 2.0 * delta})
    {
        const double u = couetteVelocity(L - d, tShort, L, U0, nu);
        BOOST_TEST(std::isfinite(u));
        BOOST_TEST(std::abs(u - U0 * std::erfc(d / delta)) < 1e-6 * U0, "d = " << d);
    }
    BOOST_TEST(std::abs(couetteVelocity(0.5 * L, tShort, L, U0, nu)) < 1e-6 * U0);
}

BOOST_AUTO_TEST_CASE(series_reach_their_steady_limit_through_the_first_mode)
{
    // nu t / L^2 = 1: only the first mode is left (the next is e^{-3 pi^2} ~ 1e-13 of it)
    const double t = L * L / nu, y = 0.3 * L;
    const double decay = M_PI * M_PI * nu * t / (L * L);
    const double couette = U0 * y / L - 2.0 * U0 / M_PI * std::sin(M_PI * y / L) * std::exp(-decay);
    BOOST_TEST(std::abs(couetteVelocity(y, t, L, U0, nu) - couette) < 1e-9 * U0);
    const double steady = F / (2 * nu) * y * (L - y);
    const double firstMode = 4 * F * L * L / (nu * M_PI * M_PI * M_PI) * std::sin(M_PI * y / L);
    const double poiseuille = steady - firstMode * std::exp(-decay);
    BOOST_TEST(std::abs(poiseuilleVelocity(y, t, L, F, nu) - poiseuille) < 1e-6 * steady);
    BOOST_TEST(poiseuilleCentreSpeed(L, F, nu) == F * L * L / (8 * nu));
}
