// The one scene in 3D, end to end: Poiseuille start-up in a channel periodic along x and z
// (ghost walls, Morris viscosity, body force) against the analytic series and against the same
// channel in 2D; every fluid term with boundary particles conserving momentum; an elastic cube
// translating rigidly (exactly) and, perturbed, keeping its momentum; a 3D ParticleSet through
// the .vtp writer (read back with VTK's XML reader) and through a checkpoint (bit for bit).
// The solid's .vtp arrays in 3D; the fluid run tail (setups::runFluidScene) instantiated for 3D.
#define BOOST_TEST_MODULE testDim3Scene
#include <boost/test/unit_test.hpp>

#include "sph/analytic/ChannelFlow.hpp"
#include "sph/boundary/BoundaryParticles.hpp"
#include "sph/boundary/FixedParticles.hpp"
#include "sph/boundary/GhostWalls.hpp"
#include "sph/integrators/Leapfrog.hpp"
#include "sph/integrators/PredictorCorrector.hpp"
#include "sph/io/VtpWriter.hpp"
#include "sph/scene/FluidScene.hpp"
#include "sph/scene/ParticleCheckpoint.hpp"
#include "sph/scene/SolidScene.hpp"
#include "sph/setups/FluidRunSettings.hpp"
#include "sph/setups/SolidRunSettings.hpp"
#include "sph/terms/ArtificialStress.hpp"
#include "sph/terms/ArtificialViscosity.hpp"
#include "sph/terms/BodyForce.hpp"
#include "sph/terms/ContinuityEquation.hpp"
#include "sph/terms/DensityDiffusion.hpp"
#include "sph/terms/MorrisViscosity.hpp"
#include "sph/terms/PressureGradient.hpp"
#include "sph/terms/TermList.hpp"
#include "sph/terms/TransportVelocity.hpp"
#include "sph/terms/XsphCorrection.hpp"

#include "../scene/MomentumBalance.hpp"

#include <vtkDataArray.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>
#include <vtkSmartPointer.h>
#include <vtkXMLPolyDataReader.h>

#include <cmath>
#include <filesystem>
#include <random>
#include <unistd.h>

using namespace sph;

namespace
{
// ---- Poiseuille start-up between ghost walls at y = 0 and y = width ----------------------------
template <int Dim>
struct ChannelModel
    : FluidModel<Dim,
                 terms::TermList<terms::ContinuityEquation, terms::PressureGradient,
                                 terms::MorrisViscosity, terms::BodyForce<Dim>>,
                 boundary::GhostWalls<Dim>>
{
};

constexpr double dx = 1e-4, h = 1.3 * dx, rho0 = 1000, nu = 1e-6, c0 = 0.016;
constexpr int across = 20;                       // particles across the channel
constexpr double width = across * dx, force = 6.25e-4;  // the poiseuille tutorial's F

// Returns the largest difference of the row-averaged u_x from the analytic u(y, t), relative to
// the analytic centre-line speed at t.
template <int Dim>
double startUpError(double t, int steps)
{
    const int nx = 8, nz = Dim == 3 ? 8 : 1;  // periodic lengths 8 dx > 2 x support
    ParticleSet<Dim> ps;
    const double volume = std::pow(dx, Dim);
    for (int k = 0; k < nz; ++k)
        for (int j = 0; j < across; ++j)
            for (int i = 0; i < nx; ++i)
            {
                Vec<Dim> x;
                x[0] = (i + 0.5) * dx;
                x[1] = (j + 0.5) * dx;
                if constexpr (Dim == 3) x[2] = (k + 0.5) * dx;
                ps.addReal(x, Vec<Dim>::Zero(), rho0, rho0 * volume, ParticleType::Fluid);
            }
    Domain<Dim> d;
    d.upper[0] = nx * dx;
    d.upper[1] = width;
    if constexpr (Dim == 3) d.upper[2] = nz * dx;
    d.periodic.fill(true);
    d.periodic[1] = false;
    std::vector<boundary::PlaneWall<Dim>> walls{{1, 0.0, +1, Vec<Dim>::Zero()},
                                                {1, width, -1, Vec<Dim>::Zero()}};
    Vec<Dim> f = Vec<Dim>::Zero();
    f[0] = force;
    using Model = ChannelModel<Dim>;
    FluidScene<Model> scene(std::move(ps), d, kernels::CubicSpline<Dim>(h),
                            eos::Tait(rho0, c0, 7.0, 0.0),
                            typename Model::Terms(terms::ContinuityEquation{},
                                                  terms::PressureGradient{},
                                                  terms::MorrisViscosity(rho0 * nu, h),
                                                  terms::BodyForce<Dim>(f)),
                            boundary::GhostWalls<Dim>(std::move(walls)));
    integrators::PredictorCorrector<Dim> pc;
    const double dt = t / steps;
    for (int s = 0; s < steps; ++s) pc.step(scene, s * dt, dt);
    std::vector<double> sum(across, 0.0);
    std::vector<int> count(across, 0);
    const auto& p = scene.particles();
    for (std::size_t i = 0; i < p.realCount(); ++i)
    {
        const int row = std::clamp(static_cast<int>(p.x[i][1] / dx), 0, across - 1);
        sum[row] += p.v[i][0];
        ++count[row];
    }
    const double centre = analytic::poiseuilleVelocity(0.5 * width, t, width, force, nu);
    double worst = 0;
    for (int j = 0; j < across; ++j)
    {
        BOOST_REQUIRE(count[j] > 0);
        const double exact = analytic::poiseuilleVelocity((j + 0.5) * dx, t, width, force, nu);
        worst = std::max(worst, std::abs(sum[j] / count[j] - exact) / centre);
    }
    return worst;
}
} // namespace

// At t = 0.05 width^2 / nu (the profile half developed near the walls, a plug in the middle):
// the 3D channel (an extruded copy of the 2D lattice, periodic along z) follows the series as
// closely as the 2D channel does: 0.97% and 0.92% of the centre speed at 20 particles across
// (gate 2%, and within twice the 2D error); dt 1 ms, half the viscous limit 0.125 h^2 / nu.
// With the 2D kernel constant in 3D the error is 7.9%.
BOOST_AUTO_TEST_CASE(poiseuilleStartUpIn3D)
{
    const double t = 0.05 * width * width / nu;
    const int steps = 200;
    const double e3 = startUpError<3>(t, steps), e2 = startUpError<2>(t, steps);
    BOOST_TEST_MESSAGE("Poiseuille start-up at t = " << t << " s, 20 across: max error "
                                                     << 100 * e3 << "% (3D), " << 100 * e2
                                                     << "% (2D) of the centre speed");
    BOOST_TEST(e3 < 0.02);
    BOOST_TEST(e3 < 2.0 * e2 + 1e-3);
}

namespace
{
// ---- Every fluid term, boundary particles -------------------------------------------------------
struct AllFluidTermsModel
    : FluidModel<3,
                 terms::TermList<terms::ContinuityEquation, terms::DensityDiffusion,
                                 terms::PressureGradient, terms::MorrisViscosity,
                                 terms::ArtificialViscosity, terms::ArtificialStress,
                                 terms::XsphCorrection, terms::TransportVelocity>,
                 boundary::BoundaryParticles<3>>
{
};

FluidScene<AllFluidTermsModel> randomFluid(unsigned seed)
{
    std::mt19937 gen(seed);
    std::uniform_real_distribution<double> jitter(-0.3 * dx, 0.3 * dx), u(-1e-3, 1e-3),
        drho(-5.0, 5.0);
    ParticleSet<3> ps;
    const int n = 10;
    for (int k = 0; k < n; ++k)
        for (int j = 0; j < n; ++j)
            for (int i = 0; i < n; ++i)
                ps.addReal(Vec<3>((i + 0.5) * dx + jitter(gen), (j + 0.5) * dx + jitter(gen),
                                  (k + 0.5) * dx + jitter(gen)),
                           Vec<3>(u(gen), u(gen), u(gen)), rho0 + drho(gen), rho0 * dx * dx * dx,
                           ParticleType::Fluid);
    Domain<3> d;
    d.upper = Vec<3>::Constant(n * dx);
    d.periodic = {true, true, true};
    for (auto& x : ps.x) d.wrap(x);
    const kernels::CubicSpline<3> W(h);
    return FluidScene<AllFluidTermsModel>(
        std::move(ps), d, W, eos::Tait(rho0, 1.0, 7.0, 0.0),
        AllFluidTermsModel::Terms(terms::ContinuityEquation{}, terms::DensityDiffusion(0.1, h, 1.0),
                                  terms::PressureGradient{}, terms::MorrisViscosity(1e-3, h),
                                  terms::ArtificialViscosity(0.5, 0.1, 1.0, h),
                                  terms::ArtificialStress(0.3, 4, W.value(dx)),
                                  terms::XsphCorrection(0.5), terms::TransportVelocity(100.0)),
        boundary::BoundaryParticles<3>());
}
} // namespace

// Every fluid term on a perturbed, triply periodic cloud: the pair terms are antisymmetric in
// 3D as in 2D, sum m dv/dt = 0 to round-off; five steps of each integrator keep the momentum.
BOOST_AUTO_TEST_CASE(everyFluidTermConservesMomentumIn3D)
{
    auto scene = randomFluid(3);
    scene.computeRates(0.0);
    BOOST_TEST(test::forceImbalance(scene) < 1e-12);
    for (const char* scheme : {"predictorCorrector", "leapfrog"})
    {
        auto s = randomFluid(4);
        AllFluidTermsModel::Integrator integrator;
        integrator.select(scheme);
        const auto before = test::momentumOf(s.particles());
        for (int k = 0; k < 5; ++k) integrator.step(s, k * 1e-6, 1e-6);
        const auto after = test::momentumOf(s.particles());
        BOOST_TEST((after.total - before.total).norm() / before.magnitudes < 1e-12);
        BOOST_TEST(after.magnitudes != before.magnitudes);  // the velocities did change
    }
}

namespace
{
// ---- An elastic cube ----------------------------------------------------------------------------
using CubeModel = SolidModel<3, boundary::FixedParticles<3>>;
constexpr double solidRho0 = 1200, solidC0 = 50, shearModulus = 1e6, sdx = 1e-3, sh = 1.3 * sdx;

SolidScene<CubeModel> cube(const Vec<3>& velocity, double perturbation, unsigned seed)
{
    std::mt19937 gen(seed);
    std::uniform_real_distribution<double> u(-perturbation, perturbation);
    ParticleSet<3> ps;
    const int n = 6;
    for (int k = 0; k < n; ++k)
        for (int j = 0; j < n; ++j)
            for (int i = 0; i < n; ++i)
                ps.addReal(sdx * Vec<3>(i, j, k), velocity + Vec<3>(u(gen), u(gen), u(gen)),
                           solidRho0, solidRho0 * sdx * sdx * sdx, ParticleType::Solid);
    Domain<3> d;
    d.lower = Vec<3>::Constant(-1.0);
    d.upper = Vec<3>::Constant(1.0);
    const kernels::CubicSpline<3> W(sh);
    std::vector<int> body(ps.realCount(), 0);
    return SolidScene<CubeModel>(
        std::move(ps), std::move(body), d, W, eos::LinearSolid(solidRho0, solidC0),
        CubeModel::Terms(terms::ContinuityEquation{}, terms::SolidMomentum{},
                         terms::VelocityGradient(true, true),
                         terms::ArtificialViscosity(1.0, 1.0, solidC0, sh),
                         terms::SolidArtificialStress(0.3, 4, W.value(sdx)),
                         terms::XsphCorrection(0.5), terms::HookeJaumannRate(shearModulus)),
        boundary::FixedParticles<3>());
}
} // namespace

// A rigid translation has v_ij = 0 for every pair: every rate is exactly 0 (no strain rate, no
// stress, no viscosity, no XSPH), so after 200 steps v, rho and S are their initial values bit
// for bit and x = x0 + v t to round-off; the momentum is exact.
BOOST_AUTO_TEST_CASE(elasticCubeTranslatesRigidlyIn3D)
{
    const Vec<3> v0(1.0, -0.5, 0.25);
    auto scene = cube(v0, 0.0, 1);
    const auto x0 = scene.particles().x;
    integrators::PredictorCorrector<3> pc;
    const double dt = 2e-6;  // 0.25 h / (c0 + |v|) = 6e-6
    const int steps = 200;
    for (int s = 0; s < steps; ++s) pc.step(scene, s * dt, dt);
    const auto& ps = scene.particles();
    double drift = 0;
    for (std::size_t i = 0; i < ps.realCount(); ++i)
    {
        BOOST_TEST((ps.v[i].array() == v0.array()).all());
        BOOST_TEST(ps.rho[i] == solidRho0);
        BOOST_TEST(scene.deviatoricStress()[i].norm() == 0.0);
        drift = std::max(drift, (ps.x[i] - x0[ps.id[i]] - v0 * steps * dt).norm());
    }
    BOOST_TEST(drift < 1e-15);
}

// Perturbed (random velocities of 1% of the translation, so the cube strains, shears and
// rotates): the momentum stays to round-off, the stress becomes 3D (all six components).
BOOST_AUTO_TEST_CASE(elasticCubeKeepsItsMomentumIn3D)
{
    const Vec<3> v0(1.0, -0.5, 0.25);
    auto scene = cube(v0, 0.01, 2);
    const Vec<3> P0 = test::momentumOf(scene.particles()).total;
    integrators::PredictorCorrector<3> pc;
    for (int s = 0; s < 200; ++s) pc.step(scene, s * 2e-6, 2e-6);
    const double mass = solidRho0 * std::pow(6 * sdx, 3);
    const Vec<3> P = test::momentumOf(scene.particles()).total;
    BOOST_TEST((P - P0).norm() / (mass * v0.norm()) < 1e-13);
    Tensor<3> largest = Tensor<3>::Zero();
    for (const auto& S : scene.deviatoricStress()) largest = largest.cwiseMax(S.cwiseAbs());
    BOOST_TEST(largest.minCoeff() > 0.0);
}

// The solid's .vtp arrays in 3D: the 2D ones first (sigmaZZ now the stress's own), then
// sigmaXZ and sigmaYZ; von Mises sqrt(3/2 S:S) with the nine components.
BOOST_AUTO_TEST_CASE(solidArraysIn3D)
{
    auto scene = cube(Vec<3>(0.3, 0.2, -0.1), 0.05, 6);
    integrators::PredictorCorrector<3> pc;
    for (int s = 0; s < 20; ++s) pc.step(scene, s * 2e-6, 2e-6);
    const auto arrays = setups::solidArrays(scene, "body");
    const char* names[] = {"sigmaXX", "sigmaYY", "sigmaXY", "sigmaZZ",
                           "vonMises", "body", "sigmaXZ", "sigmaYZ"};
    BOOST_REQUIRE(arrays.size() == 8u);
    for (int k = 0; k < 8; ++k) BOOST_TEST(arrays[k].name == names[k]);
    for (std::size_t i = 0; i < scene.particles().realCount(); ++i)
    {
        const Tensor<3> sigma = scene.stress(i);
        const Tensor<3>& S = scene.deviatoricStress()[i];
        BOOST_TEST(arrays[3].values[i] == sigma(2, 2));
        BOOST_TEST(arrays[6].values[i] == sigma(0, 2));
        BOOST_TEST(arrays[7].values[i] == sigma(1, 2));
        BOOST_TEST(std::abs(arrays[4].values[i] - std::sqrt(1.5 * S.squaredNorm())) <=
                   1e-12 * arrays[4].values[i]);
    }
    BOOST_TEST(arrays[6].values[0] != 0.0);
}

namespace
{
ParticleSet<3> smallSet()
{
    std::mt19937 gen(8);
    std::uniform_real_distribution<double> u(-1, 1);
    ParticleSet<3> ps;
    for (int i = 0; i < 50; ++i)
        ps.addReal(Vec<3>(u(gen), u(gen), u(gen)), Vec<3>(u(gen), u(gen), u(gen)),
                   1000 + u(gen), 1e-3 * (2 + u(gen)),
                   i % 3 ? ParticleType::Fluid : ParticleType::Wall);
    for (std::size_t i = 0; i < ps.realCount(); ++i) ps.p[i] = 10 * u(gen);
    return ps;
}

std::filesystem::path scratch(const std::string& name)
{
    const auto dir = std::filesystem::temp_directory_path() /
                     ("sphDim3_" + name + "_" + std::to_string(::getpid()));
    std::filesystem::remove_all(dir);
    std::filesystem::create_directories(dir);
    return dir;
}
} // namespace

// The writer's 3D file: 3 components per point for the positions and U, the z components being
// the particles' own, read back with VTK's XML reader.
BOOST_AUTO_TEST_CASE(vtpHoldsThreeComponentsIn3D)
{
    const auto ps = smallSet();
    const auto dir = scratch("vtp");
    io::VtpWriter writer(dir, "cube");
    writer.write(ps, 0.5, {{"sigmaXZ", 1, std::vector<double>(ps.realCount(), 7.0)}});
    BOOST_REQUIRE(writer.written().size() == 1u);
    auto reader = vtkSmartPointer<vtkXMLPolyDataReader>::New();
    reader->SetFileName((dir / writer.written()[0].second).c_str());
    reader->Update();
    vtkPolyData* poly = reader->GetOutput();
    BOOST_REQUIRE(poly != nullptr);
    BOOST_REQUIRE(poly->GetNumberOfPoints() == static_cast<vtkIdType>(ps.realCount()));
    vtkDataArray* U = poly->GetPointData()->GetArray("U");
    BOOST_REQUIRE(U != nullptr);
    BOOST_TEST(U->GetNumberOfComponents() == 3);
    BOOST_TEST(poly->GetPoints()->GetData()->GetNumberOfComponents() == 3);
    double zSpread = 0;
    for (vtkIdType i = 0; i < poly->GetNumberOfPoints(); ++i)
    {
        double x[3];
        poly->GetPoint(i, x);
        for (int a = 0; a < 3; ++a)
        {
            BOOST_TEST(std::abs(x[a] - ps.x[i][a]) <= 1e-6 * std::abs(ps.x[i][a]) + 1e-12);
            BOOST_TEST(std::abs(U->GetComponent(i, a) - ps.v[i][a]) <=
                       1e-6 * std::abs(ps.v[i][a]) + 1e-12);
        }
        zSpread = std::max(zSpread, std::abs(x[2]));
    }
    BOOST_TEST(zSpread > 0.5);
    BOOST_TEST(poly->GetPointData()->GetArray("sigmaXZ")->GetComponent(3, 0) == 7.0);
    std::filesystem::remove_all(dir);
}

// A 3D checkpoint, the particles and a solid's 3 x 3 stress, written to HDF5 and read back:
// equal bit for bit; a 2D application refuses it.
BOOST_AUTO_TEST_CASE(checkpointRoundTripsIn3D)
{
    auto scene = cube(Vec<3>(0.3, 0.2, -0.1), 0.05, 5);
    integrators::PredictorCorrector<3> pc;
    for (int s = 0; s < 20; ++s) pc.step(scene, s * 2e-6, 2e-6);  // a stress in all components
    const auto& ps = scene.particles();
    io::CheckpointData out;
    out.application = "testDim3Scene";
    out.time = 4e-5;
    out.step = 20;
    saveParticles(ps, out);
    out.state = scene.saveState();
    const auto dir = scratch("checkpoint");
    out.write(dir / "checkpoint_20.h5");
    const auto in = io::CheckpointData::read(dir / "checkpoint_20.h5");
    BOOST_TEST(in.dim == 3);
    const ParticleSet<3> back = restoreParticles(in, ps);
    BOOST_REQUIRE(back.realCount() == ps.realCount());
    auto restored = cube(Vec<3>::Zero(), 0.0, 5);
    restored.restoreState(io::CheckpointState{in.state, in.source});
    const auto& S = scene.deviatoricStress();
    const auto& S2 = restored.deviatoricStress();
    for (std::size_t i = 0; i < ps.realCount(); ++i)
    {
        BOOST_TEST((back.x[i].array() == ps.x[i].array()).all());
        BOOST_TEST((back.v[i].array() == ps.v[i].array()).all());
        BOOST_TEST(back.rho[i] == ps.rho[i]);
        BOOST_TEST(back.p[i] == ps.p[i]);
        BOOST_TEST(back.m[i] == ps.m[i]);
        BOOST_TEST(back.type[i] == ps.type[i]);
        BOOST_TEST(back.id[i] == ps.id[i]);
        BOOST_TEST((S2[i].array() == S[i].array()).all());
    }
    BOOST_TEST(S[0](0, 2) != 0.0);
    ParticleSet<2> flat;
    flat.addReal(Vec<2>::Zero(), Vec<2>::Zero(), 1.0, 1.0, ParticleType::Fluid);
    BOOST_CHECK_THROW(restoreParticles(in, flat), FatalError);
    std::filesystem::remove_all(dir);
}

// The fluid run tail compiles for 3D (monitors, function objects, blow-up guard, writer,
// checkpoints, both integrators); the test cases above run its pieces.
BOOST_AUTO_TEST_CASE(fluidRunTailIsInstantiatedIn3D)
{
    auto run = &setups::runFluidScene<AllFluidTermsModel, FluidScene<AllFluidTermsModel>>;
    BOOST_TEST(run != nullptr);
}
