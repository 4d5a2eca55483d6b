// The README's examples of a new term, material and function object (tests/examples/) compile
// and do what their header says; the example application is run end to end by
// tests/examples/dragChannel.sh.
#define BOOST_TEST_MODULE testExamples
#include <boost/test/unit_test.hpp>

#include "../../examples/FixedDensityWalls.hpp"
#include "../../examples/LinearDrag.hpp"
#include "../../examples/ParticleCount.hpp"

#include "sph/boundary/FixedParticles.hpp"
#include "sph/eos/Tait.hpp"
#include "sph/functionObjects/FunctionObjectTable.hpp"
#include "sph/integrators/PredictorCorrector.hpp"
#include "sph/kernels/CubicSpline.hpp"
#include "sph/scene/FluidScene.hpp"
#include "sph/terms/ContinuityEquation.hpp"
#include "sph/terms/PressureGradient.hpp"

#include <filesystem>
#include <fstream>
#include <unistd.h>

using namespace sph;

namespace
{
struct DragModel
{
    static constexpr int dim = 2;
    using Kernel = kernels::CubicSpline<dim>;
    using Eos = eos::Tait;
    using Terms = terms::TermList<terms::ContinuityEquation, terms::PressureGradient, LinearDrag>;
    using Boundary = boundary::NoWalls<dim>;
    using Integrator = integrators::PredictorCorrector<dim>;
};

// A 6 x 6 lattice of fluid moving at U = (1, 0.5) above two rows of wall particles at rest,
// slightly compressed so the walls' continuity sums are not zero.
ParticleSet<2> fluidOverWall(double dx)
{
    ParticleSet<2> ps;
    for (int j = -2; j < 6; ++j)
        for (int i = 0; i < 6; ++i)
        {
            const bool wall = j < 0;
            const Vec<2> x((i + 0.5) * dx, (j + 0.5) * dx * (wall ? 1.0 : 0.98));
            ps.addReal(x, wall ? Vec<2>(0, 0) : Vec<2>(1.0, 0.5), 1000.0, 1000 * dx * dx,
                       wall ? ParticleType::Wall : ParticleType::Fluid);
        }
    return ps;
}
} // namespace

BOOST_AUTO_TEST_CASE(linearDragAndFixedDensityWalls)
{
    const double dx = 0.01, k = 0.5;
    const eos::Tait tait(1000.0, 10.0, 7.0, 0.0);
    const auto schemes = io::Dictionary::fromString("linearDrag 0.5;", "sphSchemes");
    terms::TermContext<2> ctx;
    ctx.schemes = &schemes;
    const DragModel::Kernel W(1.3 * dx);
    using Standard = FluidScene<DragModel>;
    using Example = Scene<DragModel, FixedDensityWalls<DragModel>>;
    Standard standard(fluidOverWall(dx), Domain<2>(), W, tait, DragModel::Terms::fromCase(ctx), {});
    Example example(fluidOverWall(dx), Domain<2>(), W, tait, DragModel::Terms::fromCase(ctx), {});
    standard.computeRates(0);
    example.computeRates(0);
    const auto& ps = standard.particles();
    int walls = 0;
    for (std::size_t i = 0; i < ps.realCount(); ++i)
    {
        if (ps.type[i] == static_cast<int>(ParticleType::Wall))
        {
            ++walls;
            BOOST_TEST(!example.evolvesDensity(i));
            BOOST_TEST(example.rates()[i].drhodt == 0.0);  // sums no pairs
            continue;
        }
        // The drag is -k v on top of the pressure force; the fluid is the same in both scenes.
        BOOST_TEST((example.rates()[i].dvdt - standard.rates()[i].dvdt).norm() == 0.0);
    }
    BOOST_TEST(walls == 12);
    // The standard material's wall layers evolve their density (the fluid above compresses them).
    double wallRate = 0;
    for (std::size_t i = 0; i < ps.realCount(); ++i)
        if (ps.type[i] == static_cast<int>(ParticleType::Wall)) wallRate += std::abs(standard.rates()[i].drhodt);
    BOOST_TEST(wallRate > 0.0);

    // Without the drag (linearDrag absent: k = 0) the accelerations differ by exactly k v.
    const auto none = io::Dictionary::fromString("", "sphSchemes");
    ctx.schemes = &none;
    Standard noDrag(fluidOverWall(dx), Domain<2>(), W, tait, DragModel::Terms::fromCase(ctx), {});
    noDrag.computeRates(0);
    for (std::size_t i = 0; i < ps.realCount(); ++i)
        if (ps.type[i] == static_cast<int>(ParticleType::Fluid))
        {
            const Vec<2> drag = standard.rates()[i].dvdt - noDrag.rates()[i].dvdt;
            BOOST_TEST((drag + k * ps.v[i]).norm() < 1e-12);
        }
}

BOOST_AUTO_TEST_CASE(particleCountFunctionObject)
{
    namespace fo = functionObjects;
    using View = fo::SceneView<2, kernels::CubicSpline<2>>;
    const auto ps = fluidOverWall(0.01);
    const kernels::CubicSpline<2> W(0.013);
    const Domain<2> domain;
    const View view{ps, domain, W};
    fo::FunctionObjectTable<View> table;
    table.add<ParticleCount<View>>("particleCount");
    const auto dir = std::filesystem::temp_directory_path() / ("sphExamples" + std::to_string(::getpid()));
    std::filesystem::remove_all(dir);
    const auto d = io::Dictionary::fromString("functions { count { type particleCount; } }", "controlDict");
    auto list = table.create(&d.subDict("functions"), view, dir, -1.0);
    BOOST_REQUIRE(list.size() == 1u);
    list.start({0.0, 0, 0.0});
    list.execute({0.1, 1, 0.1});
    list.end({0.1, 1, 0.1});
    std::ifstream in(dir / "postProcessing" / "count" / "0" / "particleCount.csv");
    std::string header, row0, row1;
    std::getline(in, header);
    std::getline(in, row0);
    std::getline(in, row1);
    BOOST_TEST(header == "time,fluid,other");
    BOOST_TEST(row0 == "0,36,12");
    BOOST_TEST(row1.substr(row1.find(',')) == ",36,12");
    std::filesystem::remove_all(dir);
}
