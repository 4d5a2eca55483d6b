// The pieces of periodicHillSPH, each against what it must reproduce: the ERCOFTAC hill profile
// (values, continuity, symmetry, the domain area the OpenFOAM reference meshes), evenly spaced
// boundary layers on parallel curves, the body-force controller on a model channel, the
// steady-state criterion, the Shepard-normalised SPH interpolant, the separation finder and the
// CSV reader's errors.
#define BOOST_TEST_MODULE testPeriodicHill
#include <boost/test/unit_test.hpp>

#include "modules/periodicHill/BulkVelocityController.hpp"
#include "modules/periodicHill/HillProfile.hpp"
#include "modules/periodicHill/PeriodicCurve.hpp"
#include "modules/periodicHill/PeriodicHillParameters.hpp"
#include "modules/periodicHill/PeriodicHillSampler.hpp"
#include "modules/periodicHill/SteadyState.hpp"
#include "sph/functionObjects/SphInterpolation.hpp"
#include "sph/io/CsvTable.hpp"
#include "sph/kernels/CubicSpline.hpp"

#include <cmath>
#include <fstream>

using namespace sph;

BOOST_AUTO_TEST_CASE(hill_profile_matches_the_ercoftac_polynomial)
{
    const modules::HillProfile hill(0.028);  // the original's h = 28 mm, in metres
    BOOST_TEST(hill.height(0.0) == 0.028, boost::test_tools::tolerance(1e-12));
    BOOST_TEST(hill.height(0.054 + 1e-9) == 0.0);
    BOOST_TEST(hill.height(0.1) == 0.0);
    // A value inside the 4th piece, from geom.dat's polynomial by hand: x = 25 mm.
    const double x = 25.0;
    const double y = 40.46435022819 - 1.379581654948 * x + 1.945884504128e-2 * x * x -
                     2.070318932190e-4 * x * x * x;
    BOOST_TEST(hill.height(0.025) == y / 1000.0, boost::test_tools::tolerance(1e-12));
    // Mirror symmetry about 4.5h and periodicity.
    for (double s : {0.01, 0.3, 1.0, 1.7})
    {
        BOOST_TEST(hill.height(s * 0.028) == hill.height((9 - s) * 0.028), boost::test_tools::tolerance(1e-12));
        BOOST_TEST(hill.height(s * 0.028) == hill.height((s + 9) * 0.028), boost::test_tools::tolerance(1e-12));
        BOOST_TEST(hill.slope(s * 0.028) == -hill.slope((9 - s) * 0.028), boost::test_tools::tolerance(1e-10));
    }
}

BOOST_AUTO_TEST_CASE(hill_is_continuous_and_its_slope_is_its_derivative)
{
    const modules::HillProfile hill(1.0);
    // Joints of the pieces (mm / 28): the published fit is continuous there to about 1e-3 mm.
    for (double mm : {9.0, 14.0, 20.0, 30.0, 40.0, 54.0})
    {
        const double x = mm / 28.0, e = 1e-9;
        BOOST_TEST(std::abs(hill.height(x - e) - hill.height(x + e)) < 1e-4);
    }
    for (double x = 0.02; x < 9.0; x += 0.137)
    {
        const double e = 1e-6;
        const double fd = (hill.height(x + e) - hill.height(x - e)) / (2 * e);
        BOOST_TEST(std::abs(fd - hill.slope(x)) < 1e-5);
    }
    // Area under the top wall: 9 * 3.035 h^2 minus the hills; the OpenFOAM reference quotes
    // 25.404119 h^2 from the exact polynomial (validation/periodicHill/reference/openfoam).
    const int n = 90000;
    double hills = 0;
    for (int k = 0; k < n; ++k) hills += hill.height(9.0 * (k + 0.5) / n) * 9.0 / n;
    BOOST_TEST(9 * 3.035 - hills == 25.404119, boost::test_tools::tolerance(2e-7));
}

BOOST_AUTO_TEST_CASE(boundary_layers_are_evenly_spaced_parallel_curves)
{
    const modules::HillProfile hill(1.0);
    const auto f = [&](double x) { return hill.height(x); };
    const auto df = [&](double x) { return hill.slope(x); };
    const double dx = 0.05;
    for (int layer = 0; layer <= 3; ++layer)
    {
        const auto pts = modules::evenlySpacedAlong(f, df, 9.0, layer * dx, dx);
        double minGap = 1e9, maxGap = 0;
        for (std::size_t k = 0; k < pts.size(); ++k)
        {
            Vec<2> d = pts[(k + 1) % pts.size()].x - pts[k].x;
            if (d[0] < -4.5) d[0] += 9.0;  // across the periodic seam
            minGap = std::min(minGap, d.norm());
            maxGap = std::max(maxGap, d.norm());
            // Each point lies 'layer dx' below the wall along the normal: walking back up the
            // normal lands on the curve.
            const Vec<2> onWall = pts[k].x + layer * dx * pts[k].normal;
            BOOST_TEST(std::abs(onWall[1] - hill.height(onWall[0])) < 2e-4);
        }
        // The interface layer: chords of equal arcs, within 0.5% of each other on this
        // curvature. The layers behind it pass the slope kink of the published profile at the
        // crest (x = 3.19 mm, where min(28, ...) clips: 0.0216 rad), where a parallel curve
        // at depth d overlaps itself by about 2 d 0.0216 = 0.13 dx at d = 3 dx: one gap there
        // is shorter by that much, the rest are even.
        const double allowed = (layer == 0 ? 5e-3 : 2 * layer * 0.0216 + 5e-3) * dx;
        BOOST_TEST(maxGap - minGap < allowed);
        BOOST_TEST(std::abs(maxGap - dx) < 0.03 * dx);
    }
}

BOOST_AUTO_TEST_CASE(setup_mass_fills_the_domain_and_no_particle_starts_behind_a_wall)
{
    io::Dictionary d = io::Dictionary::fromString(
        "hillHeight 1; bulkVelocity 1; Re 100; resolution 10;", "periodicHillProperties");
    const auto p = modules::PeriodicHillParameters::read(d, 1.3);
    const auto ps = p.particles(1.0);
    const auto walls = p.walls();
    double fluidMass = 0;
    double flux = 0;
    for (std::size_t i = 0; i < ps.realCount(); ++i)
        if (ps.type[i] == static_cast<int>(ParticleType::Fluid))
        {
            fluidMass += ps.m[i];
            flux += ps.m[i] * ps.v[i][0];
            BOOST_TEST(!walls.crossed(ps.x[i]));
        }
    BOOST_TEST(fluidMass == 25.404119, boost::test_tools::tolerance(1e-4));
    // The local Poiseuille start carries Q = 2.035 U_b h through every column: sum m u = Q L.
    BOOST_TEST(flux == 2.035 * 9.0, boost::test_tools::tolerance(1e-12));
}

BOOST_AUTO_TEST_CASE(controller_holds_the_bulk_velocity_without_offset)
{
    // Model channel: dU/dt = f - lambda U (laminar drag). The steady force is lambda U_b;
    // the controller starts from a guess 3 times too small and must find it. With the drag the
    // error obeys e'' + (2/tau + lambda) e' + e/tau^2 = 0, slowest root -0.235/s here: after
    // 100 s the error is below 1e-9.
    const double lambda = 0.3, target = 1.0, tau = 2.0, dt = 1e-3;
    modules::BulkVelocityController c(target, tau, lambda * target / 3);
    double U = 0.8;
    for (int k = 0; k < 100000; ++k)
    {
        U += dt * (c.force() - lambda * U);
        c.update(U, dt);
    }
    BOOST_TEST(U == target, boost::test_tools::tolerance(1e-6));
    BOOST_TEST(c.force() == lambda * target, boost::test_tools::tolerance(1e-5));
}

BOOST_AUTO_TEST_CASE(steady_state_fires_on_flat_trends_not_on_noise)
{
    modules::SteadyStateCriterion crit;
    crit.window = 1.0;
    modules::SteadyState flat(crit, 1.0), noisy(crit, 1.0), drifting(crit, 1.0), offTarget(crit, 1.0);
    std::string a, n, b, o;
    for (int k = 0; k <= 300; ++k)
    {
        const double t = 0.01 * k;
        a = flat.sample(t, 1.0 + 1e-4 * std::sin(t), 0.05, 8.0);
        // Step-to-step noise of +-5% in the force (as its proportional part gives) is not a trend.
        n = noisy.sample(t, 1.0, 0.05 * (1 + 0.05 * std::sin(977.0 * t)), 8.0);
        // A force still rising 4%/s: the window's halves differ by 2% > 1%.
        b = drifting.sample(t, 1.0, 0.05 * (1 + 0.04 * t), 8.0);
        o = offTarget.sample(t, 0.98, 0.05, 8.0);  // steady, but 2% below the target
        if (t < 0.99) BOOST_TEST(a.empty());       // window not yet full
    }
    BOOST_TEST(!a.empty());
    BOOST_TEST(!n.empty());
    BOOST_TEST(b.empty());
    BOOST_TEST(o.empty());
}

BOOST_AUTO_TEST_CASE(interpolation_is_exact_for_constants_and_close_for_linear_fields)
{
    // A lattice carrying u = (a + b y, c). Shepard normalisation makes the interpolant exact for
    // constants anywhere, and for a linear field its error is b times the lattice's first kernel
    // moment, which for h = 1.3 dx stays below 1% of h (it vanishes at lattice-symmetric points).
    ParticleSet<2> ps;
    const double dx = 0.1;
    for (int i = 0; i < 40; ++i)
        for (int j = 0; j < 40; ++j)
        {
            const Vec<2> x((i + 0.5) * dx, (j + 0.5) * dx);
            ps.addReal(x, Vec<2>(0.3 + 2.0 * x[1], -0.5), 1.0, dx * dx, ParticleType::Fluid);
        }
    const auto dom = Domain<2>::box(Vec<2>(0, 0), Vec<2>(4, 4), {true, false});
    const kernels::CubicSpline<2> W(1.3 * dx);
    const functionObjects::SphInterpolation<2, kernels::CubicSpline<2>> probe(ps, dom, W);
    for (const Vec<2>& x : {Vec<2>(1.23, 2.07), Vec<2>(0.01, 1.5), Vec<2>(3.99, 2.5)})
    {
        const auto u = probe.velocity(x);
        BOOST_REQUIRE(u.has_value());
        BOOST_TEST(std::abs((*u)[0] - (0.3 + 2.0 * x[1])) < 0.01 * 2.0 * W.h());
        BOOST_TEST((*u)[1] == -0.5, boost::test_tools::tolerance(1e-12));
    }
    BOOST_TEST(!probe.velocity(Vec<2>(1.0, 10.0)).has_value());  // no particle within 2h
}

BOOST_AUTO_TEST_CASE(separation_and_reattachment_are_the_sign_changes)
{
    std::vector<double> x, u;
    for (int k = 0; k < 90; ++k)
    {
        x.push_back(0.05 + 0.1 * k);
        u.push_back(x.back() < 0.5 ? 1.0 : (x.back() < 7.0 ? -(x.back() - 0.5) * (7.0 - x.back()) : 1.0));
    }
    const auto s = modules::findSeparation(x, u);
    BOOST_REQUIRE(s.separation && s.reattachment);
    BOOST_TEST(*s.separation > 0.45);
    BOOST_TEST(*s.separation <= 0.55);
    BOOST_TEST(*s.reattachment == 7.0, boost::test_tools::tolerance(0.01));
    const auto none = modules::findSeparation(x, std::vector<double>(90, 1.0));
    BOOST_TEST(!none.separation);
    // Noise inside the bubble (a brief positive blip at x = 4) does not end it there.
    auto noisy = u;
    noisy[39] = 0.01;
    const auto n = modules::findSeparation(x, noisy);
    BOOST_REQUIRE(n.reattachment);
    BOOST_TEST(*n.reattachment == 7.0, boost::test_tools::tolerance(0.01));
}

BOOST_AUTO_TEST_CASE(csv_table_names_file_and_line_of_a_bad_field)
{
    const auto file = std::filesystem::temp_directory_path() / "sphSuite_testCsvTable.csv";
    {
        std::ofstream out(file);
        out << "xh,u,mesh\n0.5,1.25,50x25\n1.0,oops,100x50\n2.0,3\n";
    }
    BOOST_CHECK_THROW(io::CsvTable{file}, FatalError);  // the short last row
    {
        std::ofstream out(file);
        out << "xh,u,mesh\n0.5,1.25,50x25\n1.0,oops,100x50\n";
    }
    const io::CsvTable t(file);
    BOOST_TEST(t.column("xh")[1] == 1.0);
    BOOST_TEST(t.textColumn("mesh")[0] == "50x25");
    try
    {
        t.column("u");
        BOOST_FAIL("a non-numeric field was accepted");
    }
    catch (const FatalError& e)
    {
        BOOST_TEST(std::string(e.what()).find("line 3") != std::string::npos);
    }
    BOOST_CHECK_THROW(t.column("v"), FatalError);
    std::filesystem::remove(file);
}
