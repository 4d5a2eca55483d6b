// An application's own monitors as function objects: a type's default schedule (ringBodies
// every 10 steps, hillSample at write times) and how an entry overrides it; the ring collision's
// bodies file as the default entry of its table (initial, every 10 steps, final), thinned by an
// entry, switched off by 'enabled no;', and another application's type refused with this
// table's list; the bodies measured once a step for the file and the module's summary.
#define BOOST_TEST_MODULE testApplicationMonitors
#include <boost/test/unit_test.hpp>

#include "modules/ringCollision/BodyMonitor.hpp"
#include "sph/core/FatalError.hpp"
#include "sph/functionObjects/FunctionObjectTypes.hpp"
#include "sph/kernels/CubicSpline.hpp"

#include <fstream>
#include <unistd.h>

using namespace sph;
using namespace sph::functionObjects;
namespace fs = std::filesystem;

namespace
{
using Kernel = kernels::CubicSpline<2>;
using View = SceneView<2, Kernel>;

fs::path scratch(const std::string& name)
{
    const fs::path d =
        fs::temp_directory_path() / ("sphAppMonitorTest" + std::to_string(::getpid())) / name;
    fs::remove_all(d);
    fs::create_directories(d);
    return d;
}

std::size_t lineCount(const fs::path& file)
{
    std::ifstream in(file);
    std::size_t n = 0;
    for (std::string line; std::getline(in, line);) ++n;
    return n;
}

// Two bodies of three particles in a row, spacing 0.01, 0.03 apart.
struct TwoBodies
{
    ParticleSet<2> ps;
    std::vector<int> body;
    Domain<2> domain = Domain<2>::box(Vec<2>(-0.1, -0.1), Vec<2>(0.2, 0.1), {false, false});
    Kernel kernel{0.013};

    TwoBodies()
    {
        for (int k = 0; k < 6; ++k)
        {
            const int b = k < 3 ? 0 : 1;
            const Vec<2> x(0.01 * k + 0.02 * b, 0.0);
            ps.addReal(x, Vec<2>(b == 0 ? 1.0 : -1.0, 0.0), 1000.0, 0.1, ParticleType::Solid);
            body.push_back(b);
        }
    }
    View view() const { return {ps, domain, kernel}; }
};

// The table of a ring collision run: the generic types and ringBodies, default entry 'bodies'.
FunctionObjectTable<View> ringTable(modules::BodySampler& sampler)
{
    auto table = genericFunctionObjects<View>();
    table.add("ringBodies", modules::BodyMonitor::keys(),
              [&](const FunctionObjectContext& c, const View&) {
                  return std::make_unique<modules::BodyMonitor>(c, sampler, c.resumeAfter);
              });
    table.addDefault("bodies", "ringBodies");
    return table;
}

// A run of 'steps' steps of 0.1 s with the function objects of 'functionsText' ("" for none).
void run(const std::string& functionsText, const fs::path& dir, long steps)
{
    TwoBodies scene;
    modules::BodySampler sampler(scene.ps, scene.body, 2, 0.015, 0.026);
    const auto d = io::Dictionary::fromString(functionsText, "controlDict");
    auto list = ringTable(sampler).create(functionsText.empty() ? nullptr : &d.subDict("functions"),
                                          scene.view(), dir, -1.0);
    list.start({0.0, 0, 0.0});
    for (long s = 1; s <= steps; ++s) list.execute({0.1 * s, s, 0.1});
    list.end({0.1 * steps, steps, 0.1});
}
} // namespace

BOOST_AUTO_TEST_CASE(a_type_has_its_own_default_schedule_until_its_entry_gives_one)
{
    const auto read = [](const std::string& text, const std::string& control, double interval) {
        return WriteSchedule::read(io::Dictionary::fromString(text, "entry"), 0.0, control,
                                   interval);
    };
    auto every10 = read("", "timeStep", 10);
    BOOST_TEST(every10.interval() == 10);
    BOOST_TEST(!every10.dueAfterStep({0.5, 5, 0.1}));
    BOOST_TEST(every10.dueAfterStep({1.0, 10, 0.1}));
    BOOST_TEST(read("writeInterval 2;", "timeStep", 10).interval() == 2);
    BOOST_TEST(read("writeControl timeStep;", "timeStep", 10).interval() == 10);
    // Another writeControl counts from 1 (not 10 seconds or 10 write times).
    BOOST_TEST(read("writeControl runTime;", "timeStep", 10).interval() == 1);
    const auto atWrites = read("", "writeTime", 1);
    BOOST_TEST((atWrites.control() == WriteSchedule::Control::WriteTime));
    BOOST_TEST(atWrites.dueAtWrite(3));
    BOOST_TEST((read("writeControl timeStep;", "writeTime", 1).control() ==
                WriteSchedule::Control::TimeStep));
}

BOOST_AUTO_TEST_CASE(the_bodies_file_is_a_default_entry_that_a_case_can_thin_out_or_switch_off)
{
    // Default: the initial state, steps 10 and 20, and the final state (25).
    const auto byDefault = scratch("default");
    run("", byDefault, 25);
    BOOST_TEST(lineCount(byDefault / "postProcessing" / "bodies.csv") == 1 + 4);

    const auto thinned = scratch("thinned");
    run("functions { bodies { type ringBodies; writeInterval 5; } }", thinned, 25);
    BOOST_TEST(lineCount(thinned / "postProcessing" / "bodies.csv") == 1 + 6);

    const auto off = scratch("off");
    run("functions { bodies { type ringBodies; enabled no; } }", off, 25);
    BOOST_TEST(!fs::exists(off / "postProcessing" / "bodies.csv"));

    // A second entry of the type writes a file of its own name.
    const auto second = scratch("second");
    run("functions { everyStep { type ringBodies; writeInterval 1; } }", second, 25);
    BOOST_TEST(lineCount(second / "postProcessing" / "bodies.csv") == 1 + 4);
    BOOST_TEST(lineCount(second / "postProcessing" / "everyStep.csv") == 1 + 26);
}

BOOST_AUTO_TEST_CASE(another_applications_type_is_refused_with_this_tables_list)
{
    const auto dir = scratch("otherType");
    std::string message;
    try
    {
        run("functions { front { type damBreakFront; } }", dir, 1);
    }
    catch (const FatalError& e)
    {
        message = e.what();
    }
    BOOST_TEST(message.find("Unknown function object type damBreakFront. Valid types are: "
                            "(fieldMinMax probes ringBodies)") != std::string::npos);
}

BOOST_AUTO_TEST_CASE(the_bodies_are_measured_once_a_step)
{
    TwoBodies scene;
    modules::BodySampler sampler(scene.ps, scene.body, 2, 0.015, 0.026);
    const auto& first = sampler.at(1);
    BOOST_TEST(first.bodies.size() == 2u);
    BOOST_TEST(first.bodies[0].clusters == 1);
    BOOST_TEST(first.bodies[1].clusters == 1);
    BOOST_TEST(first.bodies[0].velocity[0] == 1.0);
    BOOST_TEST(first.minGap == 0.026);  // 0.03 apart: capped at the contact range
    // Moved without a new step: the same (cached) sample; at the next step, measured again.
    scene.ps.x[3][0] = 0.035;
    BOOST_TEST(sampler.at(1).minGap == 0.026);
    BOOST_TEST(sampler.at(2).minGap == 0.015, boost::test_tools::tolerance(1e-12));
}
