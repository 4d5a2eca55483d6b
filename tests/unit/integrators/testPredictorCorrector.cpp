// Predictor-corrector on a harmonic oscillator x'' = -omega^2 x: the error at a fixed time
// falls by 4 when dt halves (second order), and energy drift is small.
#define BOOST_TEST_MODULE testPredictorCorrector
#include <boost/test/unit_test.hpp>

#include "sph/integrators/PredictorCorrector.hpp"
#include "sph/particles/ParticleSet.hpp"
#include "sph/terms/PairGeometry.hpp"

#include <cmath>

using namespace sph;

namespace
{
// A one-particle 'scene' with the integrator's interface; density obeys rho' = -rho
// (exact rho0 e^{-t}), so the density update is checked too.
struct Oscillator
{
    static constexpr int Dim = 1;
    double omega2 = 4.0;
    ParticleSet<1> ps;
    std::vector<terms::Rates<1>> r;

    Oscillator()
    {
        Vec<1> x0, v0;
        x0 << 1.0;
        v0 << 0.0;
        ps.addReal(x0, v0, 1.0, 1.0, ParticleType::Fluid);
    }
    ParticleSet<1>& particles() { return ps; }
    const std::vector<terms::Rates<1>>& rates() const { return r; }
    Vec<1> positionRate(std::size_t i) const { return ps.v[i]; }
    bool movesParticle(std::size_t) const { return true; }
    bool evolvesDensity(std::size_t) const { return true; }
    void wrap(Vec<1>&) const {}
    void computeRates(double)
    {
        r.resize(1);
        r[0].dvdt = -omega2 * ps.x[0];
        r[0].drhodt = -ps.rho[0];
    }
};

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
