// Predictor-corrector on a harmonic oscillator x'' = -omega^2 x: the error at a fixed time
// falls by 4 when dt halves (second order), and energy drift is small.
#define BOOST_TEST_MODULE testPredictorCorrector
#include <boost/test/unit_test.hpp>

#include "sph/integrators/PredictorCorrector.hpp"
#include "Oscillator.hpp"

#include <cmath>

using namespace sph;
using sph::testing::Oscillator;

namespace
{

std::pair<double, double> errorAt(double T, int steps)
{
    Oscillator osc;
    integrators::PredictorCorrector<1> pc;
    const double dt = T / steps;
    for (int n = 0; n < steps; ++n) pc.step(osc, n * dt, dt);
    return {std::abs(osc.ps.x[0][0] - std::cos(2.0 * T)), std::abs(osc.ps.rho[0] - std::exp(-T))};
}
} // namespace

BOOST_AUTO_TEST_CASE(secondOrderInTime)
{
    const double T = 3.0;
    auto [e1, d1] = errorAt(T, 200);
    auto [e2, d2] = errorAt(T, 400);
    auto [e3, d3] = errorAt(T, 800);
    const double order12 = std::log2(e1 / e2), order23 = std::log2(e2 / e3);
    BOOST_TEST_MESSAGE("position error " << e1 << " " << e2 << " " << e3 << " orders " << order12
                                         << " " << order23);
    BOOST_TEST(order12 > 1.9);
    BOOST_TEST(order12 < 2.1);
    BOOST_TEST(order23 > 1.9);
    BOOST_TEST(order23 < 2.1);
    BOOST_TEST(std::log2(d1 / d2) > 1.9);
    BOOST_TEST(std::log2(d2 / d3) > 1.9);
}
