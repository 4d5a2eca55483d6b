// The artificial viscosity's power in solidEnergy (functionObjects/SolidEnergyMonitor.hpp): on a
// random cloud whose only term is the artificial viscosity, -sum m v . dv/dt of the scene's own
// pair loop equals the monitor's figure and is positive (it only dissipates); a Model without the
// term, or the term off, gives 0; ViscousWork integrates the power by the trapezoidal rule.
#define BOOST_TEST_MODULE testViscousWork
#include <boost/test/unit_test.hpp>

#include "sph/boundary/GhostWalls.hpp"
#include "sph/eos/Tait.hpp"
#include "sph/functionObjects/SolidEnergyMonitor.hpp"
#include "sph/integrators/PredictorCorrector.hpp"
#include "sph/kernels/CubicSpline.hpp"
#include "sph/scene/FluidScene.hpp"
#include "sph/terms/ArtificialViscosity.hpp"
#include "sph/terms/ContinuityEquation.hpp"
#include "sph/terms/TermList.hpp"

#include <random>

using namespace sph;

namespace
{
template <class TermList>
struct CloudModel
{
    static constexpr int dim = 2;
    using Kernel = kernels::CubicSpline<2>;
    using Eos = eos::Tait;
    using Terms = TermList;
    using Boundary = boundary::GhostWalls<2>;
    using Integrator = integrators::PredictorCorrector<2>;
};
using ViscousModel = CloudModel<terms::TermList<terms::ArtificialViscosity>>;
using PlainModel = CloudModel<terms::TermList<terms::ContinuityEquation>>;

constexpr double dx = 1e-3, h = 1.3e-3, rho0 = 1000.0, c0 = 10.0;

ParticleSet<2> cloud()
{
    std::mt19937 gen(3);
    std::uniform_real_distribution<double> jitter(-0.2 * dx, 0.2 * dx), u(-1.0, 1.0);
    ParticleSet<2> ps;
    for (int j = 0; j < 16; ++j)
        for (int i = 0; i < 16; ++i)
            ps.addReal(Vec<2>((i + 0.5) * dx + jitter(gen), (j + 0.5) * dx + jitter(gen)),
                       Vec<2>(u(gen), u(gen)), rho0, rho0 * dx * dx, ParticleType::Fluid);
    return ps;
}
Domain<2> box() { return Domain<2>::box(Vec<2>::Zero(), Vec<2>(16 * dx, 16 * dx), {true, true}); }

FluidScene<ViscousModel> viscousCloud(double zeta1, double zeta2)
{
    const terms::ArtificialViscosity viscosity(zeta1, zeta2, c0, h);
    return FluidScene<ViscousModel>(cloud(), box(), kernels::CubicSpline<2>(h),
                                    eos::Tait(rho0, c0, 7.0, 0.0), ViscousModel::Terms(viscosity),
                                    boundary::GhostWalls<2>(std::vector<boundary::PlaneWall<2>>{}));
}
} // namespace

BOOST_AUTO_TEST_CASE(the_power_is_what_the_viscous_acceleration_takes_from_the_motion)
{
    auto scene = viscousCloud(1.0, 1.0);
    scene.computeRates(0.0);
    const auto& ps = scene.particles();
    double fromRates = 0, scale = 0;
    for (std::size_t i = 0; i < ps.realCount(); ++i)
    {
        fromRates -= ps.m[i] * ps.v[i].dot(scene.rates()[i].dvdt);
        scale += ps.m[i] * ps.v[i].norm() * scene.rates()[i].dvdt.norm();
    }
    const double power = functionObjects::artificialViscosityPower(scene);
    BOOST_TEST(power > 0.01 * scale);
    BOOST_TEST(std::abs(power - fromRates) <= 1e-12 * scale);
}

BOOST_AUTO_TEST_CASE(no_term_or_the_term_off_takes_nothing)
{
    BOOST_TEST(functionObjects::artificialViscosityPower(viscousCloud(0.0, 0.0)) == 0.0);
    FluidScene<PlainModel> plain(cloud(), box(), kernels::CubicSpline<2>(h),
                                 eos::Tait(rho0, c0, 7.0, 0.0),
                                 PlainModel::Terms(terms::ContinuityEquation{}),
                                 boundary::GhostWalls<2>(std::vector<boundary::PlaneWall<2>>{}));
    BOOST_TEST(functionObjects::artificialViscosityPower(plain) == 0.0);
}

BOOST_AUTO_TEST_CASE(the_work_is_the_trapezoidal_integral_of_the_power_and_restarts_exactly)
{
    auto scene = viscousCloud(1.0, 0.0);
    functionObjects::ViscousWork work;
    work.start(scene);
    const double p0 = functionObjects::artificialViscosityPower(scene);
    // the same state after a 'step' of 1e-4 s: the power is unchanged, the work is p dt
    work.afterStep(scene, 1e-4);
    functionObjects::SolidEnergy e;
    work.fill(e);
    BOOST_TEST(e.viscousPower == p0);
    BOOST_TEST(std::abs(e.viscousWork - p0 * 1e-4) <= 1e-15 * p0);
    BOOST_TEST(e.balance() == e.total() + e.viscousWork);
    functionObjects::ViscousWork restored;
    restored.restore(work.state());
    restored.afterStep(scene, 1e-4);
    work.afterStep(scene, 1e-4);
    BOOST_TEST(restored.state() == work.state());
}

// Sampled every 3 steps: nothing is added between samples, and at a sample the trapezoid spans
// the three steps' time; a restart between samples continues at the same steps.
BOOST_AUTO_TEST_CASE(a_sampled_power_integrates_over_the_steps_since_the_last_sample)
{
    auto scene = viscousCloud(1.0, 0.0);
    const double p0 = functionObjects::artificialViscosityPower(scene);
    BOOST_TEST(p0 != 0.0);
    functionObjects::ViscousWork work(3);
    work.start(scene);
    functionObjects::SolidEnergy e;
    work.afterStep(scene, 1e-4);
    work.afterStep(scene, 2e-4);
    work.fill(e);
    BOOST_TEST(e.viscousWork == 0.0);
    functionObjects::ViscousWork restored(3);
    restored.restore(work.state());
    work.afterStep(scene, 3e-4);
    restored.afterStep(scene, 3e-4);
    work.fill(e);
    BOOST_TEST(std::abs(e.viscousWork - p0 * 6e-4) <= 1e-14 * std::abs(p0));
    BOOST_TEST(restored.state() == work.state());
}
