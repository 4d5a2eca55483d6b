// Checkpointer: which steps and times make a checkpoint due under runTime, timeStep and
// clockTime control (none without an interval), that only the newest two checkpoint files stay,
// the checkpoint at the end of a run, and that a checkpoint written and restored gives back the
// run's position, particles and the scene's state.
#define BOOST_TEST_MODULE testCheckpointer
#include <boost/test/unit_test.hpp>

#include "sph/scene/Checkpointer.hpp"

#include <chrono>
#include <filesystem>
#include <sstream>
#include <unistd.h>
#include <vector>

using namespace sph;
namespace fs = std::filesystem;

namespace
{
// The least a scene and an integrator need to be checkpointed: particles, a scheme name.
struct StubScene
{
    static constexpr int Dim = 2;
    ParticleSet<2> ps;
    ParticleSet<2>& particles() { return ps; }
    const ParticleSet<2>& particles() const { return ps; }
};
struct StubIntegrator
{
    static constexpr const char* name = "stub";
};

io::RunControl control(io::RunControl::CheckpointControl how, double interval)
{
    io::RunControl c;
    c.application = "testSPH";
    c.endTime = 1;
    c.writeInterval = 0.25;
    c.checkpointControl = how;
    c.checkpointInterval = interval;
    return c;
}

fs::path emptyFolder(const std::string& name)
{
    const fs::path dir = fs::temp_directory_path() /
                         ("testCheckpointer_" + name + "_" + std::to_string(getpid()));
    fs::remove_all(dir);
    return dir;
}

// A case folder of its own, removed afterwards, and a checkpointer on a few particles in it.
struct Fixture
{
    Fixture(const io::RunControl& c, const std::string& name)
        : dir(emptyFolder(name)), writer(dir, "case"),
          checkpointer(scene, integrator, c, writer, dir, log, saveState, restoreState)
    {
        for (int i = 0; i < 4; ++i)
            scene.ps.addReal(Vec<2>(0.1 * i, 0.2), Vec<2>(i, -i), 1000 + i, 1, ParticleType::Fluid);
    }
    ~Fixture() { fs::remove_all(dir); }

    RunPosition at(long step, Real time) const { return {time, step, 0.01, 3}; }

    std::vector<std::string> files() const
    {
        std::vector<std::string> names;
        for (const auto& f : io::CheckpointSeries(dir).list())
            names.push_back(f.filename().string());
        return names;
    }

    fs::path dir;
    StubScene scene;
    StubIntegrator integrator;
    std::ostringstream log;
    std::function<io::StateMap()> saveState;
    std::function<void(const io::CheckpointState&)> restoreState;
    io::VtpWriter writer;
    Checkpointer<StubScene, StubIntegrator> checkpointer;
};
} // namespace

BOOST_AUTO_TEST_CASE(runTimeCadenceIsDueOnceAtOrAfterEachMultiple)
{
    Fixture f(control(io::RunControl::CheckpointControl::RunTime, 0.1), "runTime");
    f.checkpointer.startAfresh();
    // time -> due: the first step on or after k * 0.1; a step over several multiples checkpoints
    // once; round-off just below a multiple counts as on it.
    const std::vector<std::pair<Real, bool>> steps = {
        {0.05, false}, {0.1, true},  {0.15, false}, {0.2 - 1e-14, true}, {0.21, false},
        {0.25, false}, {0.31, true}, {0.55, true},  {0.58, false},       {0.6, true}};
    long step = 0;
    for (const auto& [time, expected] : steps)
        BOOST_TEST(f.checkpointer.due(f.at(++step, time)) == expected, "time " << time);
}

BOOST_AUTO_TEST_CASE(timeStepCadenceIsDueEveryIntervalSteps)
{
    Fixture f(control(io::RunControl::CheckpointControl::TimeStep, 3), "timeStep");
    std::vector<long> dueAt;
    for (long step = 1; step <= 10; ++step)
        if (f.checkpointer.due(f.at(step, 0.01 * step))) dueAt.push_back(step);
    BOOST_TEST(dueAt == std::vector<long>({3, 6, 9}), boost::test_tools::per_element());
}

BOOST_AUTO_TEST_CASE(clockTimeCadenceCountsWallSecondsSinceTheLastCheckpoint)
{
    using namespace std::chrono_literals;
    Fixture f(control(io::RunControl::CheckpointControl::ClockTime, 2), "clockTime");
    const auto start = std::chrono::steady_clock::now();
    f.checkpointer.startClock(start);
    BOOST_TEST(!f.checkpointer.due(f.at(1, 0.01), start + 1s));
    BOOST_TEST(f.checkpointer.due(f.at(2, 0.02), start + 2s));
    BOOST_TEST(f.checkpointer.due(f.at(3, 0.03), start + 3s));  // still due: none written
    f.checkpointer.write(f.at(3, 0.03));
    const auto written = std::chrono::steady_clock::now();
    BOOST_TEST(!f.checkpointer.due(f.at(4, 0.04), written + 1s));
    BOOST_TEST(f.checkpointer.due(f.at(5, 0.05), written + 2500ms));
}

BOOST_AUTO_TEST_CASE(noIntervalNoPeriodicCheckpoint)
{
    for (auto how : {io::RunControl::CheckpointControl::RunTime,
                     io::RunControl::CheckpointControl::TimeStep,
                     io::RunControl::CheckpointControl::ClockTime})
    {
        Fixture f(control(how, 0), "none");
        f.checkpointer.startAfresh();
        f.checkpointer.startClock(std::chrono::steady_clock::now() - std::chrono::hours(1));
        for (long step = 1; step <= 5; ++step)
            BOOST_TEST(!f.checkpointer.due(f.at(step, 0.2 * step)));
        f.checkpointer.atEnd(f.at(5, 1.0));
        BOOST_TEST(f.files().empty());
    }
}

BOOST_AUTO_TEST_CASE(theNewestTwoAreKept)
{
    Fixture f(control(io::RunControl::CheckpointControl::TimeStep, 10), "newestTwo");
    for (long step : {10, 20, 30, 40})
    {
        const auto file = f.checkpointer.write(f.at(step, 0.01 * step));
        BOOST_TEST(fs::exists(file));
    }
    BOOST_TEST(f.files() == std::vector<std::string>({"checkpoint_000000030.h5",
                                                      "checkpoint_000000040.h5"}),
               boost::test_tools::per_element());
    BOOST_TEST(f.log.str().find("Checkpoint " + (f.dir / "checkpoints" /
                                                  "checkpoint_000000040.h5").string() +
                                " (time 0.4, step 40)\n") != std::string::npos);
    // The run's end adds one unless its last step has one already.
    f.checkpointer.atEnd(f.at(40, 0.4));
    BOOST_TEST(f.files().size() == 2u);
    f.checkpointer.atEnd(f.at(43, 0.43));
    BOOST_TEST(f.files().back() == "checkpoint_000000043.h5");
    // A fresh start in the same case removes them all.
    f.checkpointer.startAfresh();
    BOOST_TEST(f.files().empty());
}

BOOST_AUTO_TEST_CASE(aWrittenCheckpointRestoresTheRun)
{
    Fixture f(control(io::RunControl::CheckpointControl::RunTime, 0.1), "restore");
    f.saveState = [] { return io::StateMap{{"controller", {1.5, -2}}}; };
    const RunPosition at{0.375, 42, 0.0125, 2};
    BOOST_TEST(f.checkpointer.due(at));  // the next runTime checkpoint is now at 0.4
    const auto checkpoint = io::CheckpointData::read(f.checkpointer.write(at));
    const ParticleSet<2> before = f.scene.ps;
    f.scene.ps.x[1] = Vec<2>(9, 9);
    f.checkpointer.startAfresh();  // forgets the schedule (and removes the file)

    std::vector<double> controller;
    f.restoreState = [&](const io::CheckpointState& c) { controller = c.get("controller", 2); };
    f.checkpointer.resumeFrom(checkpoint);
    BOOST_TEST(f.checkpointer.resuming());
    RunPosition back;
    f.checkpointer.restore(back);
    BOOST_TEST(!f.checkpointer.resuming());
    BOOST_TEST(back.time == at.time);
    BOOST_TEST(back.step == at.step);
    BOOST_TEST(back.deltaT == at.deltaT);
    BOOST_TEST(back.writeIndex == at.writeIndex);
    BOOST_TEST(controller == std::vector<double>({1.5, -2}), boost::test_tools::per_element());
    for (std::size_t i = 0; i < before.realCount(); ++i)
    {
        BOOST_TEST(f.scene.ps.x[i] == before.x[i]);
        BOOST_TEST(f.scene.ps.v[i] == before.v[i]);
        BOOST_TEST(f.scene.ps.rho[i] == before.rho[i]);
    }
    BOOST_TEST(f.checkpointer.data(back).checkpointIndex == 4);
    BOOST_TEST(!f.checkpointer.due({0.39, 43, 0.015, 2}));
    BOOST_TEST(f.checkpointer.due({0.4, 44, 0.01, 2}));
}
