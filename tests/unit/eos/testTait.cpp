// Tait equation of state, seed eqs. (7)-(8): the whole-Gamma power by squaring equals std::pow
// to round-off; a fractional Gamma takes std::pow; density() inverts pressure().
#define BOOST_TEST_MODULE testTait
#include <boost/test/unit_test.hpp>

#include "sph/eos/Tait.hpp"

#include <cmath>

using namespace sph;

BOOST_AUTO_TEST_CASE(pressureMatchesTheFormula)
{
    for (double gamma : {1.0, 7.0, 7.5, 2.0})
    {
        const eos::Tait tait(1000.0, 20.0, gamma, 50.0);
        const double K = 1000.0 * 20.0 * 20.0 / gamma;
        for (double rho : {950.0, 999.0, 1000.0, 1003.7, 1100.0})
        {
            const double expected = 50.0 + K * (std::pow(rho / 1000.0, gamma) - 1.0);
            BOOST_TEST(tait.pressure(rho) == expected, boost::test_tools::tolerance(1e-12));
            BOOST_TEST(tait.density(tait.pressure(rho)) == rho, boost::test_tools::tolerance(1e-12));
        }
        BOOST_TEST(tait.pressure(1000.0) == 50.0);
    }
}
