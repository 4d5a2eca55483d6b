// Leapfrog (kick-drift-kick, one force evaluation per step) on a harmonic oscillator
// x'' = -omega^2 x with rho' = -rho: second order in position and density; the energy error
// stays bounded over many periods (symplectic) where the predictor-corrector's grows; stable up
// to omega dt = 2 and unstable beyond; one evaluation per step.
#define BOOST_TEST_MODULE testLeapfrog
#include <boost/test/unit_test.hpp>

#include "sph/integrators/Leapfrog.hpp"
#include "sph/integrators/PredictorCorrector.hpp"
#include "Oscillator.hpp"

#include <algorithm>
#include <cmath>

using namespace sph;
using sph::testing::Oscillator;

namespace
{

template <class Integrator>
double maxEnergyError(double omegaDt, int steps)
{
    Oscillator osc;
    Integrator scheme;
    const double dt = omegaDt / std::sqrt(osc.omega2), e0 = osc.energy();
    double worst = 0;
    for (int n = 0; n < steps; ++n)
    {
        scheme.step(osc, n * dt, dt);
        worst = std::max(worst, std::abs(osc.energy() / e0 - 1.0));
    }
    return worst;
}
} // namespace

BOOST_AUTO_TEST_CASE(secondOrderInTime)
{
    const double T = 3.0;
    double ex[3], er[3];
    for (int k = 0; k < 3; ++k)
    {
        Oscillator osc;
        integrators::Leapfrog<1> lf;
        const int steps = 200 << k;
        const double dt = T / steps;
        for (int n = 0; n < steps; ++n) lf.step(osc, n * dt, dt);
        ex[k] = std::abs(osc.ps.x[0][0] - std::cos(2.0 * T));
        er[k] = std::abs(osc.ps.rho[0] - std::exp(-T));
        if (k == 0) BOOST_TEST(osc.evaluations == steps + 1);  // one a step, and the first F^0
    }
    for (int k = 0; k < 2; ++k)
    {
        BOOST_TEST_MESSAGE("orders x " << std::log2(ex[k] / ex[k + 1]) << " rho "
                                       << std::log2(er[k] / er[k + 1]));
        BOOST_TEST(std::log2(ex[k] / ex[k + 1]) > 1.9);
        BOOST_TEST(std::log2(ex[k] / ex[k + 1]) < 2.1);
        BOOST_TEST(std::log2(er[k] / er[k + 1]) > 1.9);
    }
}

BOOST_AUTO_TEST_CASE(energyBoundedWhereThePredictorCorrectorDrifts)
{
    // 200 periods at omega dt = 0.2: the leapfrog's energy error oscillates at O((omega dt)^2)
    // and does not grow; the midpoint predictor-corrector gains energy steadily.
    const int steps = static_cast<int>(200 * 2 * M_PI / 0.2);
    const double lf = maxEnergyError<integrators::Leapfrog<1>>(0.2, steps);
    const double lfShort = maxEnergyError<integrators::Leapfrog<1>>(0.2, steps / 100);
    const double pc = maxEnergyError<integrators::PredictorCorrector<1>>(0.2, steps);
    BOOST_TEST_MESSAGE("max |E/E0 - 1|: leapfrog " << lf << " (2 periods " << lfShort
                                                   << "), predictor-corrector " << pc);
    BOOST_TEST(lf < 0.02);                 // (omega dt)^2 / 2 = 0.02
    BOOST_TEST(lf < 1.05 * lfShort);       // no growth from 2 to 200 periods
    BOOST_TEST(pc > 10.0 * lf);
}

BOOST_AUTO_TEST_CASE(stableBelowOmegaDtTwo)
{
    BOOST_TEST(maxEnergyError<integrators::Leapfrog<1>>(1.9, 5000) < 100.0);
    BOOST_TEST(maxEnergyError<integrators::Leapfrog<1>>(2.1, 2000) > 1e6);
}
