// Checkpointer: everything that lets a run stop and go on again, for TimeLoop.
//   - Cadence: a checkpoint every checkpointInterval of simulated time (checkpointControl
//     runTime: at the first step on or after each k * interval), of steps (timeStep) or of wall
//     time since the last one (clockTime); one more at the end of the run.
//   - Writing: checkpoints/checkpoint_<step>.h5 (io::CheckpointSeries: atomic, the newest two
//     kept), holding the particles in their current order, the loop's position (time, step,
//     deltaT, the write and checkpoint schedules), the .vtp list, the scene's own state
//     (TimeLoop::saveState) and the integrator's.
//   - Restoring: resumeFrom(checkpoint) puts all of it back, so the continued run is bit-identical
//     to one that never stopped (re-sorting by cell resumes at the same steps); listed .vtp files
//     that no longer exist are dropped from the .pvd, and the log names them; a fresh start
//     removes an earlier run's checkpoints instead.
//   - Stopping: SIGINT/SIGTERM during the loop are caught; the loop then ends with a checkpoint
//     and an error saying how to continue.
//   - Blow-up: the state before each step is kept; on a blow-up it and the failed state go to
//     VTK/blowUp.pvd, the good one also to checkpoints/blowUp_lastGood.h5, to look at and to
//     continue from (decomposed: both gathered, written by rank 0).
//   - Domain decomposition (ProcessHooks, set by parallel/GatheredOutput.hpp): the checkpoint
//     holds the whole set gathered in the serial run's array order and is written by rank 0,
//     so it is the serial run's checkpoint and continues on any process count; on a restart
//     every process reads the whole set and keeps its own particles, in the checkpoint's order.
// Kept apart from the time loop so the loop shows only the algorithm of a step.
#pragma once

#include "sph/core/FatalError.hpp"
#include "sph/core/MemoryUse.hpp"
#include "sph/integrators/IntegratorNames.hpp"
#include "sph/io/Checkpoint.hpp"
#include "sph/io/RunControl.hpp"
#include "sph/io/VtpWriter.hpp"
#include "sph/scene/ParticleCheckpoint.hpp"
#include "sph/scene/RunLog.hpp"

#include <chrono>
#include <cmath>
#include <csignal>
#include <filesystem>
#include <functional>
#include <map>
#include <optional>
#include <ostream>
#include <string>

namespace sph
{

namespace detail
{
// The signal (SIGINT, SIGTERM) that asked the running loop to stop, 0 if none.
inline volatile std::sig_atomic_t stopSignal = 0;
extern "C" inline void recordStopSignal(int sig) { stopSignal = sig; }
} // namespace detail

// What the time loop and its checkpointer ask of the other processes of a decomposed run
// (parallel/GatheredOutput.hpp sets them); in a serial run 'decomposed' is false, 'writes' true
// and no hook is set.
template <int Dim>
struct ProcessHooks
{
    bool decomposed = false;
    bool writes = true;  // this process writes files (rank 0): output, checkpoints, clean-ups
    // The fastest speed over all processes (for dt).
    std::function<Real(Real)> maxOverProcesses;
    // The diagnosis of the first process whose particles failed the blow-up guard, on every
    // process (they stop together).
    std::function<std::optional<std::string>(const std::optional<std::string>&)> firstFailure;
    // The write of the particles gathered on rank 0, in place of the writer's.
    std::function<void(Real)> write;
    // The whole set in the serial run's array order, on the writing process (a collective call;
    // the other processes get an empty set).
    std::function<const ParticleSet<Dim>&()> whole;
    // The whole set of another own set (the blow-up's last good state), on the writing process
    // (a collective call).
    std::function<ParticleSet<Dim>(const ParticleSet<Dim>&)> wholeOf;
    // The same of per-particle state (the integrator's: the leapfrog's rates), each entry the
    // same number of values per own particle; the entries of all processes (a collective call).
    std::function<io::StateMap(const io::StateMap&)> wholeState;
    // Per-type particle counts summed over all processes.
    std::function<std::map<std::int64_t, std::size_t>(const std::map<std::int64_t, std::size_t>&)>
        countsOverProcesses;
    // The scene holds a checkpoint's whole set: each process keeps its own particles.
    std::function<void()> keepOwn;
    // The largest of the processes' values (the stop signal one of them caught), and rank 0's
    // value on every process (rank 0 reads a stopAt edit).
    std::function<long(long)> maxLong;
    std::function<long(long)> fromMaster;
    // Ends this process quietly, the writing process reporting why (throws).
    std::function<void()> quietStop;

    // A serial run's: none set.
    static const ProcessHooks& serial()
    {
        static const ProcessHooks none;
        return none;
    }
};

// Where a run is, besides its particles and states: what the time loop advances and a
// checkpoint records.
struct RunPosition
{
    Real time = 0;
    long step = 0;
    Real deltaT = 0;      // the last step's
    long writeIndex = 1;  // the next .vtp write time is writeIndex * writeInterval
};

template <class Scene, class Integrator>
class Checkpointer
{
public:
    static constexpr int Dim = Scene::Dim;
    using Clock = std::chrono::steady_clock;

    // 'saveState' and 'restoreState' are the scene's hooks (TimeLoop's members of those names),
    // read when a checkpoint is written or restored, so they may be set after construction.
    // 'processes' likewise (TimeLoop::processes; by default a serial run's).
    Checkpointer(Scene& scene, Integrator& integrator, const io::RunControl& control,
                 io::VtpWriter& writer, std::filesystem::path caseDir, std::ostream& log,
                 const std::function<io::StateMap()>& saveState,
                 const std::function<void(const io::CheckpointState&)>& restoreState,
                 const ProcessHooks<Dim>& processes = ProcessHooks<Dim>::serial())
        : scene_(scene), integrator_(integrator), control_(control), writer_(writer),
          caseDir_(std::move(caseDir)), log_(log), saveState_(saveState),
          restoreState_(restoreState), processes_(processes)
    {
    }

    // The files an interrupted run may have left half-written (.vtp, .pvd, CSV, checkpoints)
    // go, before anything reads or continues them.
    void removeTemporariesOfInterruptedRun()
    {
        if (!processes_.writes) return;
        int stale = 0;
        for (const char* sub : {"", "VTK", "checkpoints", "postProcessing"})
            stale += io::VtpWriter::removeStaleTemporaries(caseDir_ / sub);
        if (stale > 0)
            log_ << "Removed " << stale << " temporary file(s) left by an interrupted run\n";
    }

    // Continue from this checkpoint (restore() puts it back).
    void resumeFrom(io::CheckpointData checkpoint) { resume_ = std::move(checkpoint); }
    bool resuming() const { return resume_.has_value(); }
    // Open sides (fluid leaving the domain through them is removed): a checkpoint may hold
    // fewer fluid particles than the case generates.
    void fluidMayLeave(bool may) { fluidMayLeave_ = may; }

    // A fresh start: checkpoints of an earlier run in this case would be mistaken for this one's.
    void startAfresh()
    {
        checkpointIndex_ = 1;
        if (!processes_.writes) return;
        const io::CheckpointSeries series(caseDir_);
        std::error_code ec;
        int removed = 0;
        for (const auto& f : series.list()) removed += std::filesystem::remove(f, ec) ? 1 : 0;
        if (std::filesystem::remove(series.folder() / "blowUp_lastGood.h5", ec)) ++removed;
        if (removed > 0)
            log_ << "Removed " << removed << " checkpoint(s) of an earlier run from "
                 << series.folder().string() << "\n";
    }

    // The state of the checkpoint given to resumeFrom(): particles, scene and integrator state
    // and the .vtp list back in place, the loop's position into 'at'.
    void restore(RunPosition& at)
    {
        const io::CheckpointData& d = *resume_;
        // Decomposed: checked against the whole set, restored on it (the integrator's rates
        // too), then distributed (below).
        if (processes_.keepOwn)
        {
            const auto here = particlesPerType(scene_.particles());
            const auto counts = processes_.countsOverProcesses(here);
            const bool wallDistances =
                processes_.maxLong(scene_.particles().wallDistance.empty() ? 0 : 1) != 0;
            scene_.particles() = restoreParticles<Dim>(d, counts, wallDistances);
        }
        else scene_.particles() = restoreParticles<Dim>(d, scene_.particles(), fluidMayLeave_);
        at.time = d.time;
        at.step = d.step;
        at.deltaT = d.deltaT;
        checkpointIndex_ = d.checkpointIndex;
        at.writeIndex = d.writeIndex;
        if (d.writeInterval != control_.writeInterval &&
            control_.writeControl == io::RunControl::WriteControl::AdjustableRunTime)
        {
            // The write schedule changed: the next multiple of the new interval.
            at.writeIndex =
                static_cast<long>(std::floor(at.time / control_.writeInterval + 1e-9)) + 1;
            log_ << "writeInterval changed since the checkpoint: next write at "
                 << at.writeIndex * control_.writeInterval << "\n";
        }
        if (processes_.writes) writer_.resume(existingOutput(d));
        if constexpr (hasIntegratorState) integrator_.restoreState(scene_, {d.state, d.source});
        // The integrator's entries ('<scheme>.<field>') are its own; the rest is the scene's.
        io::StateMap sceneState;
        for (const auto& entry : d.state)
            if (!isIntegratorEntry(entry.first)) sceneState.insert(entry);
        if (restoreState_)
        {
            io::CheckpointState state{sceneState, d.source};
            restoreState_(state);
        }
        else if (!sceneState.empty())
            throw FatalError(d.source, 0, "", "the checkpoint holds controller state ('" +
                                                  sceneState.begin()->first +
                                                  "', ...) that this application does not use");
        if (processes_.keepOwn) processes_.keepOwn();
        lastCheckpointStep_ = at.step;
        log_ << "Restarting from " << d.source << ": time " << RunLog::exact(at.time)
             << ", step " << at.step << ", " << d.particleCount << " particles\n";
        resume_.reset();
    }

    // The .vtp files the checkpoint lists that are still there (the .pvd of the continued run
    // lists them and its own). The missing ones (removed since, e.g. by Allclean or by hand)
    // are dropped, and the log names them: the run goes on, as an OpenFOAM run continues
    // whatever time folders were deleted.
    std::vector<std::pair<double, std::string>> existingOutput(const io::CheckpointData& d)
    {
        std::vector<std::pair<double, std::string>> kept;
        std::vector<std::string> missing;
        for (std::size_t k = 0; k < d.writtenFiles.size(); ++k)
        {
            std::error_code ec;
            if (std::filesystem::is_regular_file(caseDir_ / d.writtenFiles[k], ec))
                kept.emplace_back(d.writtenTimes[k], d.writtenFiles[k]);
            else
                missing.push_back(d.writtenFiles[k] + " (time " +
                                  RunLog::exact(d.writtenTimes[k]) + ")");
        }
        if (!missing.empty())
        {
            log_ << "--> sphSuite Warning: " << missing.size() << " of the "
                 << d.writtenFiles.size() << " .vtp files listed in " << d.source
                 << " are missing; dropped from the .pvd:";
            for (const auto& m : missing) log_ << "\n    " << m;
            log_ << "\n";
        }
        return kept;
    }

    // The time loop starts: clockTime cadence counts from here.
    void startClock(Clock::time_point now = Clock::now()) { lastCheckpointClock_ = now; }

    // Whether a periodic checkpoint is due after the step that reached 'at' ('now': the wall
    // clock, for clockTime). With runTime control the next checkpoint time moves on past 'at'.
    bool due(const RunPosition& at, Clock::time_point now = Clock::now())
    {
        if (control_.checkpointInterval <= 0) return false;
        switch (control_.checkpointControl)
        {
        case io::RunControl::CheckpointControl::TimeStep:
            return at.step % static_cast<long>(control_.checkpointInterval) == 0;
        case io::RunControl::CheckpointControl::ClockTime:
            return std::chrono::duration<double>(now - lastCheckpointClock_).count() >=
                   control_.checkpointInterval;
        default:
        {
            const Real eps = 1e-12 * control_.endTime;
            if (at.time < checkpointIndex_ * control_.checkpointInterval - eps) return false;
            // The next checkpoint time after this one (several may have passed in one step).
            while (checkpointIndex_ * control_.checkpointInterval <= at.time + eps)
                ++checkpointIndex_;
            return true;
        }
        }
    }

    // Write the checkpoint of 'at' (checkpoint_<step>.h5, the newest two kept); returns its path.
    // Decomposed: a collective call (the set is gathered); rank 0 writes, the others return
    // an empty path.
    std::filesystem::path write(const RunPosition& at)
    {
        const io::CheckpointData d = data(at);
        lastCheckpointStep_ = at.step;
        lastCheckpointClock_ = Clock::now();
        if (!processes_.writes) return {};
        const auto file = io::CheckpointSeries(caseDir_).write(d);
        log_ << "Checkpoint " << file.string() << " (time " << RunLog::exact(at.time)
             << ", step " << at.step << ")\n";
        return file;
    }

    // The checkpoint of 'at' unless this step has one already.
    void writeUnlessDone(const RunPosition& at)
    {
        if (lastCheckpointStep_ != at.step) write(at);
    }

    // The run ends: a last checkpoint unless periodic ones are off or this step has one.
    void atEnd(const RunPosition& at)
    {
        if (control_.checkpointInterval > 0) writeUnlessDone(at);
    }

    // The checkpoint of the current state (decomposed: a collective call; the particles are
    // on rank 0 only).
    io::CheckpointData data(const RunPosition& at) const
    {
        io::CheckpointData d;
        d.application = control_.application;
        d.time = at.time;
        d.step = at.step;
        d.deltaT = at.deltaT;
        d.writeIndex = at.writeIndex;
        d.writeInterval = control_.writeInterval;
        d.checkpointIndex = checkpointIndex_;
        saveParticles(processes_.whole ? processes_.whole() : scene_.particles(), d);
        if (saveState_) d.state = saveState_();
        if constexpr (hasIntegratorState)
        {
            io::StateMap own = integrator_.saveState(scene_);
            if (processes_.wholeState) own = processes_.wholeState(own);
            for (auto& entry : own) d.state.insert(std::move(entry));
        }
        for (const auto& [t, f] : writer_.written())
        {
            d.writtenTimes.push_back(t);
            d.writtenFiles.push_back(f);
        }
        return d;
    }

    // While one of these lives (the time loop), SIGINT and SIGTERM are recorded instead of
    // killing the program; the previous handlers come back with its end.
    class StopSignals
    {
    public:
        StopSignals()
        {
            detail::stopSignal = 0;
            oldInt_ = std::signal(SIGINT, detail::recordStopSignal);
            oldTerm_ = std::signal(SIGTERM, detail::recordStopSignal);
        }
        ~StopSignals()
        {
            std::signal(SIGINT, oldInt_);
            std::signal(SIGTERM, oldTerm_);
        }
        StopSignals(const StopSignals&) = delete;
        StopSignals& operator=(const StopSignals&) = delete;

    private:
        void (*oldInt_)(int) = nullptr;
        void (*oldTerm_)(int) = nullptr;
    };

    StopSignals catchStopSignals() const { return {}; }
    // Whether a stop signal arrived (decomposed: at any process; a collective call, so that
    // every process stops after the same step).
    bool stopSignalled()
    {
        signal_ = processes_.maxLong ? static_cast<int>(processes_.maxLong(detail::stopSignal))
                                     : static_cast<int>(detail::stopSignal);
        return signal_ != 0;
    }

    // A stop signal arrived: the checkpoint of 'at', then a FatalError saying how to continue
    // (decomposed: rank 0 says it, the others stop quietly).
    [[noreturn]] void stopForSignal(const RunPosition& at)
    {
        const int sig = signal_;
        const auto file = write(at);
        if (!processes_.writes) processes_.quietStop();
        throw FatalError("stopped by signal " + std::string(sig == SIGINT ? "SIGINT" : "SIGTERM") +
                         " after step " + std::to_string(at.step) + ", time " +
                         RunLog::exact(at.time) + ".\n    The state is in the checkpoint " +
                         file.string() + "; continue the run with -restart.");
    }

    // The running case's controlDict was edited into an error ('error', naming file, line and
    // key): the checkpoint of 'at', then the error with how to continue.
    // Decomposed: rank 0 read the edit; the others, which call this with 'error' null, write
    // their part and stop quietly.
    [[noreturn]] void stopForBadEdit(const RunPosition& at, const FatalError* error)
    {
        const auto file = write(at);
        if (!error)
        {
            processes_.quietStop();
            throw FatalError("stopAt: the edit was reported by process 0");
        }
        throw FatalError(error->file(), error->line(), error->key(),
                         error->reason() + "\n    (an edit of the running case) The run stopped "
                         "after step " + std::to_string(at.step) + ", time " +
                         RunLog::exact(at.time) + "; the state is in the checkpoint " +
                         file.string() + ": correct the entry and continue with -restart.");
    }

    // The state at 'at', before the step about to be taken, for a blow-up: the fields a step
    // changes (ParticleSet::copyStepStateFrom); the rest is the scene's when it is dumped.
    void keepLastGood(const RunPosition& at)
    {
        lastGood_.particles.copyStepStateFrom(scene_.particles());
        lastGood_.at = at;
        lastGood_.checkpointIndex = checkpointIndex_;
        lastGood_.written = writer_.written().size();
        if (saveState_) lastGood_.state = saveState_();
    }

    // The bytes the last good copy holds, for the memory line.
    MemoryGroup lastGoodMemory() const
    {
        MemoryGroup group = lastGood_.particles.memoryUse("lastGood");
        for (const auto& [key, values] : lastGood_.state) group.add(key, values);
        return group;
    }

    // On a blow-up at 'at': the last good state and, if 'failedStepTaken' (the failed state is
    // after the step, not before it), the scene's state go to VTK/blowUp.pvd, the last good
    // state also to checkpoints/blowUp_lastGood.h5. Returns what to tell the user about them
    // (where to look, how to continue), or why they could not be written.
    // Decomposed: a collective call; both states gathered, written by rank 0 (the others
    // return nothing).
    std::string dumpBlowUp(const RunPosition& at, bool failedStepTaken) const
    {
        // The step moved the particles it started from, in the same order (a blow-up stops the
        // run before any re-sort or migration): the copy takes their constants back.
        const ParticleSet<Dim> goodOwn = lastGood_.particles.withConstantsOf(scene_.particles());
        ParticleSet<Dim> goodWhole, failedWhole;
        if (processes_.wholeOf)
        {
            goodWhole = processes_.wholeOf(goodOwn);
            if (failedStepTaken) failedWhole = processes_.wholeOf(scene_.particles());
            if (!processes_.writes) return {};
        }
        const ParticleSet<Dim>& good = processes_.wholeOf ? goodWhole : goodOwn;
        const ParticleSet<Dim>& failed = processes_.wholeOf ? failedWhole : scene_.particles();
        std::string look;
        const std::string app = control_.application;
        const Real goodTime = lastGood_.at.time;
        try
        {
            io::VtpWriter dump(caseDir_, "blowUp", writer_.format());
            dump.setSmoothingLength(writer_.smoothingLength());
            dump.write(good, goodTime);
            if (failedStepTaken) dump.write(failed, at.time);
            look += "\n    To look: open " + (caseDir_ / "blowUp.pvd").string() + " in ParaView: " +
                    (failedStepTaken ? "time " + RunLog::exact(goodTime) +
                                           " is the last good state, time " +
                                           RunLog::exact(at.time) + " the failed one"
                                     : "the state at time " + RunLog::exact(goodTime)) +
                    " (VTK/blowUp_00000*.vtp; colour by rho, p or U; the particle id is the 'id' "
                    "array); the run's own output up to then is in " +
                    (caseDir_ / (writer_.name() + ".pvd")).string() + ".";
        }
        catch (const std::exception& e)
        {
            look += "\n    (the blow-up state could not be written: " + std::string(e.what()) + ")";
        }
        try
        {
            io::CheckpointData d;
            d.application = app;
            d.time = goodTime;
            d.step = lastGood_.at.step;
            d.deltaT = lastGood_.at.deltaT;
            d.writeIndex = lastGood_.at.writeIndex;
            d.writeInterval = control_.writeInterval;
            d.checkpointIndex = lastGood_.checkpointIndex;
            saveParticles(good, d);
            d.state = lastGood_.state;
            const auto& w = writer_.written();
            for (std::size_t k = 0; k < lastGood_.written && k < w.size(); ++k)
            {
                d.writtenTimes.push_back(w[k].first);
                d.writtenFiles.push_back(w[k].second);
            }
            std::error_code ec;
            std::filesystem::create_directories(caseDir_ / "checkpoints", ec);
            const auto file = caseDir_ / "checkpoints" / "blowUp_lastGood.h5";
            d.write(file);
            look += "\n    The last good state (step " + std::to_string(lastGood_.at.step) +
                    ") is the checkpoint " + file.string() + ": after fixing the case, continue " +
                    "from it with '" + app + " -case " + caseDir_.string() +
                    " -restartFrom checkpoints/blowUp_lastGood.h5', or from the last regular " +
                    "checkpoint with -restart.";
        }
        catch (const std::exception& e)
        {
            look += "\n    (the last good checkpoint could not be written: " +
                    std::string(e.what()) + ")";
        }
        return look;
    }

private:
    // An integrator that carries state between steps (the leapfrog's rates) checkpoints it.
    static constexpr bool hasIntegratorState =
        integrators::HasIntegratorState<Integrator, Scene>::value;

    static bool isIntegratorEntry(const std::string& key)
    {
        for (const std::string& scheme : integratorNames<Integrator>())
            if (key.compare(0, scheme.size() + 1, scheme + ".") == 0) return true;
        return false;
    }

    Scene& scene_;
    Integrator& integrator_;
    io::RunControl control_;
    io::VtpWriter& writer_;
    std::filesystem::path caseDir_;
    std::ostream& log_;
    const std::function<io::StateMap()>& saveState_;
    const std::function<void(const io::CheckpointState&)>& restoreState_;
    const ProcessHooks<Dim>& processes_;

    int signal_ = 0;  // the stop signal (stopSignalled())
    long checkpointIndex_ = 1;  // the next runTime checkpoint is at checkpointIndex * interval
    long lastCheckpointStep_ = -1;
    Clock::time_point lastCheckpointClock_;
    std::optional<io::CheckpointData> resume_;
    bool fluidMayLeave_ = false;
    struct LastGood
    {
        ParticleSet<Dim> particles;
        io::StateMap state;
        RunPosition at;
        long checkpointIndex = 1;
        std::size_t written = 0;  // how many .vtp had been written
    } lastGood_;
};

} // namespace sph
