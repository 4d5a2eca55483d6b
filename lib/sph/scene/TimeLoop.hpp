// TimeLoop: the run of one scene from startTime to endTime, as OpenFOAM's solvers do it:
// choose dt (stability limits or fixed, shortened to land on write times), advance with the
// integrator, check for blow-up, write .vtp/.pvd and monitors, and log progress:
//
//   Time = 2  step 1000  deltaT = 0.002 (viscous)  800 particles  12.5% done  ETA 7 s
//   ExecutionTime = 1.52 s  ClockTime = 1 s
//
// Checkpoints (io::Checkpoint, HDF5) every checkpointInterval (RunControl), at the end of the
// run, on SIGINT/SIGTERM (then the run stops) and, on a blow-up, of the last good state. A run
// continued from one (resumeFrom) is bit-identical to one that never stopped: the checkpoint
// holds the particles in their current order (re-sorting by cell resumes at the same steps),
// time, step, the write schedule, the .vtp list and the scene's controller state.
//
// A scene with state of its own (a controller, per-particle fields outside the ParticleSet)
// puts it in every checkpoint with two hooks:
//   loop.saveState = [&] { return io::StateMap{{"bodyForce", {f[0], f[1]}}, {"stress", s}}; };
//   loop.restoreState = [&](const io::CheckpointState& c) {
//       const auto& v = c.get("bodyForce", 2); f = Vec<2>(v[0], v[1]);   // FatalError if absent
//       s = c.get("stress", 4 * n); };
// and, where the run is set up, continues from a checkpoint when the case asks for one:
//   if (auto start = io::startingCheckpoint(caseDir, control)) loop.resumeFrom(*start);
// (monitors then append: CsvWriter's resumeAfter = start->time).
#pragma once

#include "sph/core/FatalError.hpp"
#include "sph/io/Checkpoint.hpp"
#include "sph/io/RunControl.hpp"
#include "sph/io/VtpWriter.hpp"
#include "sph/scene/BlowUpGuard.hpp"
#include "sph/scene/ParticleCheckpoint.hpp"
#include "sph/scene/TimeStepLimits.hpp"
#include "sph/integrators/IntegratorNames.hpp"

#include <chrono>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <ctime>
#include <functional>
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

template <class Scene, class Integrator>
class TimeLoop
{
public:
    static constexpr int Dim = Scene::Dim;

    // Called after every step (monitors, controllers) with time, step and dt.
    std::function<void(Real, long, Real)> afterStep;
    // Asked after every step (after afterStep): a non-empty answer ends the run there, with the
    // answer as the reason in the log (steady state reached, ...). Empty by default.
    std::function<std::string()> stopRequested;
    // Called after each .vtp is written, with its time (sampling function objects).
    std::function<void(Real)> afterWrite;
    // Extra arrays for each .vtp (stress, ...); empty by default.
    std::function<std::vector<io::PointArray>()> extraArrays;
    // The scene's own state for checkpoints (see the header comment); empty by default.
    std::function<io::StateMap()> saveState;
    std::function<void(const io::CheckpointState&)> restoreState;

    TimeLoop(Scene& scene, const io::RunControl& control, TimeStepLimits limits,
             BlowUpGuard<Dim> guard, io::VtpWriter& writer, std::filesystem::path caseDir,
             std::ostream& log)
        : scene_(scene), control_(control), limits_(limits), guard_(guard), writer_(writer),
          log_(log), caseDir_(std::move(caseDir))
    {
    }

    Real time() const { return time_; }
    long step() const { return step_; }
    // The integrator (a Model's IntegratorChoice is told the case's scheme here).
    Integrator& integrator() { return integrator_; }
    Real lastDeltaT() const { return lastDt_; }

    // Continue from this checkpoint when run() starts (instead of writing the initial state).
    void resumeFrom(io::CheckpointData checkpoint) { resume_ = std::move(checkpoint); }

    void run()
    {
        startClock();
        const Real endTime = control_.endTime;
        const Real eps = 1e-12 * endTime;
        int stale = 0;
        for (const char* sub : {"", "VTK", "checkpoints", "postProcessing"})
            stale += io::VtpWriter::removeStaleTemporaries(caseDir_ / sub);
        if (stale > 0)
            log_ << "Removed " << stale << " temporary file(s) left by an interrupted run\n";
        if (resume_) restore();
        else
        {
            removeEarlierCheckpoints();
            write();
            // Write times are k * writeInterval, computed, not accumulated, so they stay exact.
            writeIndex_ = 1;
            checkpointIndex_ = 1;
        }
        Real nextWrite = writeIndex_ * control_.writeInterval;
        const Real floor = deltaTFloor();
        lastCheckpointClock_ = std::chrono::steady_clock::now();
        detail::stopSignal = 0;
        auto oldInt = std::signal(SIGINT, detail::recordStopSignal);
        auto oldTerm = std::signal(SIGTERM, detail::recordStopSignal);
        struct RestoreSignals
        {
            decltype(oldInt) i, t;
            ~RestoreSignals()
            {
                std::signal(SIGINT, i);
                std::signal(SIGTERM, t);
            }
        } restoreSignals{oldInt, oldTerm};
        log_ << "\nStarting time loop\n\n";
        if (time_ >= endTime - eps)
            log_ << "Time " << time_ << " is already endTime " << endTime
                 << ": nothing to run (raise endTime in system/controlDict to go on)\n";

        while (time_ < endTime - eps)
        {
            keepLastGood();
            Real dt = chooseDeltaT();
            const Real stableDt = dt;  // before shortening to a write time: what the log shows
            if (control_.adjustTimeStep && dt < floor) failDeltaT(dt, floor);
            const bool byTime = control_.writeControl == io::RunControl::WriteControl::AdjustableRunTime;
            bool writeNow = false;
            // Land exactly on the next write time (and on endTime).
            const Real target = byTime ? std::min(nextWrite, endTime) : endTime;
            if (time_ + dt >= target - eps)
            {
                dt = target - time_;
                writeNow = byTime && target >= nextWrite - eps;
            }
            integrator_.step(scene_, time_, dt);
            ++step_;
            time_ = (time_ + dt >= target - eps) ? target : time_ + dt;
            lastDt_ = dt;

            if (auto failure = guard_.check(scene_.particles(), [&](const Vec<Dim>& x) {
                    return scene_.boundary().crossed(x);
                }))
                fail(*failure);

            if (!memoryLogged_) logMemory();
            if (afterStep) afterStep(time_, step_, dt);
            if (!byTime && step_ % static_cast<long>(control_.writeInterval) == 0) writeNow = true;
            const std::string stopReason = stopRequested ? stopRequested() : std::string();
            if (!stopReason.empty() && !writeNow) writeNow = true;  // the final state is written
            if (writeNow)
            {
                write();
                nextWrite = ++writeIndex_ * control_.writeInterval;
            }
            lastStableDt_ = stableDt;
            if (writeNow || step_ % control_.logInterval == 0) logProgress(stableDt);
            if (checkpointDue(eps)) checkpoint();
            if (detail::stopSignal != 0)
            {
                const int sig = detail::stopSignal;
                logProgress(stableDt);
                const auto file = checkpoint();
                throw FatalError("stopped by signal " + std::string(sig == SIGINT ? "SIGINT" : "SIGTERM") +
                                 " after step " + std::to_string(step_) + ", time " + fmtTime(time_) +
                                 ".\n    The state is in the checkpoint " + file.string() +
                                 "; continue the run with -restart.");
            }
            if (!stopReason.empty())
            {
                log_ << "Stopping at time " << time_ << " before endTime: " << stopReason << "\n";
                break;
            }
        }
        if (loggedStep_ != step_) logProgress(lastStableDt_);
        if (control_.checkpointInterval > 0 && lastCheckpointStep_ != step_) checkpoint();
        log_ << "End\n" << std::flush;
    }

    // The checkpoint of the current state (also what the tests compare).
    io::CheckpointData checkpointData() const
    {
        io::CheckpointData d;
        d.application = control_.application;
        d.time = time_;
        d.step = step_;
        d.deltaT = lastDt_;
        d.writeIndex = writeIndex_;
        d.writeInterval = control_.writeInterval;
        d.checkpointIndex = checkpointIndex_;
        saveParticles(scene_.particles(), d);
        if (saveState) d.state = saveState();
        if constexpr (hasIntegratorState)
            for (auto& entry : integrator_.saveState(scene_)) d.state.insert(std::move(entry));
        for (const auto& [t, f] : writer_.written())
        {
            d.writtenTimes.push_back(t);
            d.writtenFiles.push_back(f);
        }
        return d;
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

    static std::string fmtTime(double t)
    {
        char b[32];
        std::snprintf(b, sizeof b, "%.9g", t);
        return b;
    }

    // Restore the state of the checkpoint given to resumeFrom().
    void restore()
    {
        const io::CheckpointData& d = *resume_;
        scene_.particles() = restoreParticles<Dim>(d, scene_.particles());
        time_ = d.time;
        step_ = d.step;
        lastDt_ = d.deltaT;
        checkpointIndex_ = d.checkpointIndex;
        writeIndex_ = d.writeIndex;
        if (d.writeInterval != control_.writeInterval &&
            control_.writeControl == io::RunControl::WriteControl::AdjustableRunTime)
        {
            // The write schedule changed: the next multiple of the new interval.
            writeIndex_ = static_cast<long>(std::floor(time_ / control_.writeInterval + 1e-9)) + 1;
            log_ << "writeInterval changed since the checkpoint: next write at "
                 << writeIndex_ * control_.writeInterval << "\n";
        }
        std::vector<std::pair<double, std::string>> written;
        for (std::size_t k = 0; k < d.writtenFiles.size(); ++k)
            written.emplace_back(d.writtenTimes[k], d.writtenFiles[k]);
        writer_.resume(std::move(written));
        if constexpr (hasIntegratorState) integrator_.restoreState(scene_, {d.state, d.source});
        // The integrator's entries ('<scheme>.<field>') are its own; the rest is the scene's.
        io::StateMap sceneState;
        for (const auto& entry : d.state)
            if (!isIntegratorEntry(entry.first)) sceneState.insert(entry);
        if (restoreState)
        {
            io::CheckpointState state{sceneState, d.source};
            restoreState(state);
        }
        else if (!sceneState.empty())
            throw FatalError(d.source, 0, "", "the checkpoint holds controller state ('" +
                                                  sceneState.begin()->first +
                                                  "', ...) that this application does not use");
        lastCheckpointStep_ = step_;
        log_ << "Restarting from " << d.source << ": time " << fmtTime(time_) << ", step "
             << step_ << ", " << d.particleCount << " particles\n";
        resume_.reset();
    }

    // A fresh start: checkpoints of an earlier run in this case would be mistaken for this one's.
    void removeEarlierCheckpoints()
    {
        const io::CheckpointSeries series(caseDir_);
        std::error_code ec;
        int removed = 0;
        for (const auto& f : series.list()) removed += std::filesystem::remove(f, ec) ? 1 : 0;
        if (std::filesystem::remove(series.folder() / "blowUp_lastGood.h5", ec)) ++removed;
        if (removed > 0)
            log_ << "Removed " << removed << " checkpoint(s) of an earlier run from "
                 << series.folder().string() << "\n";
    }

    bool checkpointDue(Real eps)
    {
        if (control_.checkpointInterval <= 0) return false;
        switch (control_.checkpointControl)
        {
        case io::RunControl::CheckpointControl::TimeStep:
            return step_ % static_cast<long>(control_.checkpointInterval) == 0;
        case io::RunControl::CheckpointControl::ClockTime:
            return std::chrono::duration<double>(std::chrono::steady_clock::now() -
                                                 lastCheckpointClock_)
                       .count() >= control_.checkpointInterval;
        default:
            if (time_ < checkpointIndex_ * control_.checkpointInterval - eps) return false;
            // The next checkpoint time after this one (several may have passed in one step).
            while (checkpointIndex_ * control_.checkpointInterval <= time_ + eps) ++checkpointIndex_;
            return true;
        }
    }

    std::filesystem::path checkpoint()
    {
        const auto file = io::CheckpointSeries(caseDir_).write(checkpointData());
        lastCheckpointStep_ = step_;
        lastCheckpointClock_ = std::chrono::steady_clock::now();
        log_ << "Checkpoint " << file.string() << " (time " << fmtTime(time_) << ", step " << step_
             << ")\n";
        return file;
    }

    // After the first step, when every buffer has its size: the bytes per particle of each
    // field the scene, its integrator and the blow-up guard's last good copy hold.
    void logMemory()
    {
        memoryLogged_ = true;
        MemoryUse use = scene_.memoryUse();
        use.push_back(integrator_.memoryUse());
        MemoryGroup guard = lastGood_.particles.memoryUse("lastGood");
        for (const auto& [key, values] : lastGood_.state) guard.add(key, values);
        use.push_back(guard);
        log_ << "Memory  : " << describeMemory(use, scene_.particles().realCount()) << "\n";
    }

    // The state before the step about to be taken, for the blow-up report.
    void keepLastGood()
    {
        lastGood_.particles.copyRealFrom(scene_.particles());
        lastGood_.time = time_;
        lastGood_.step = step_;
        lastGood_.dt = lastDt_;
        lastGood_.writeIndex = writeIndex_;
        lastGood_.checkpointIndex = checkpointIndex_;
        lastGood_.written = writer_.written().size();
        if (saveState) lastGood_.state = saveState();
    }

    // The time-step collapse floor: minDeltaT, or by default half the stable dt at rest (the
    // acoustic limit halves when the fastest particle reaches the sound speed).
    Real deltaTFloor() const
    {
        if (!control_.adjustTimeStep) return 0;
        if (control_.minDeltaT >= 0) return control_.minDeltaT;
        Real dt = control_.safetyFactor * limits_.stable(0);
        if (control_.maxDeltaT > 0) dt = std::min(dt, control_.maxDeltaT);
        if (control_.deltaT > 0) dt = std::min(dt, control_.deltaT);
        return 0.5 * dt;
    }

    [[noreturn]] void failDeltaT(Real dt, Real floor)
    {
        const std::string what =
            "its speed |U| = " + fmtTime(maxSpeed_) + " (c0 = " + fmtTime(limits_.c0) +
            ") sets the " + limits_.deciding(maxSpeed_) + " limit: deltaT = " + fmtTime(dt) +
            " collapsed below the floor " + fmtTime(floor) +
            (control_.minDeltaT >= 0 ? " (minDeltaT)" : " (half the stable deltaT at rest; set minDeltaT to change it)");
        fail("the time step collapsed. The fastest " +
             BlowUpGuard<Dim>::diagnose(scene_.particles(), fastest_, what), false);
    }

    Real chooseDeltaT() const
    {
        if (!control_.adjustTimeStep) return control_.deltaT;
        Real vmax = 0;
        const auto& ps = scene_.particles();
        for (std::size_t i = 0; i < ps.realCount(); ++i)
        {
            const Real s = ps.v[i].norm();
            if (s > vmax || !std::isfinite(s))
            {
                vmax = s;
                fastest_ = i;
                if (!std::isfinite(s)) break;
            }
        }
        maxSpeed_ = vmax;
        Real dt = control_.safetyFactor * limits_.stable(vmax);
        if (control_.maxDeltaT > 0) dt = std::min(dt, control_.maxDeltaT);
        if (control_.deltaT > 0) dt = std::min(dt, control_.deltaT);
        return dt;
    }

    void write()
    {
        writer_.write(scene_.particles(), time_, extraArrays ? extraArrays() : std::vector<io::PointArray>{});
        if (afterWrite) afterWrite(time_);
    }

    // Stop on a blow-up: the last good state (before this step) and the failed one go to
    // VTK/blowUp.pvd (2 times), the last good state also to checkpoints/blowUp_lastGood.h5.
    // 'stepTaken': the failed state is after the step (guard), not before it (dt collapse).
    [[noreturn]] void fail(const std::string& diagnosis, bool stepTaken = true)
    {
        std::string look;
        const std::string app = control_.application;
        try
        {
            io::VtpWriter dump(caseDir_, "blowUp");
            dump.write(lastGood_.particles, lastGood_.time);
            if (stepTaken) dump.write(scene_.particles(), time_);
            look += "\n    To look: open " + (caseDir_ / "blowUp.pvd").string() + " in ParaView: " +
                    (stepTaken ? "time " + fmtTime(lastGood_.time) + " is the last good state, time " +
                                     fmtTime(time_) + " the failed one"
                               : "the state at time " + fmtTime(lastGood_.time)) +
                    " (VTK/blowUp_00000*.vtp; colour by rho, p or U; the particle id is the 'id' "
                    "array); the run's own output up to then is in " +
                    (caseDir_ / (caseDirName() + ".pvd")).string() + ".";
        }
        catch (const std::exception& e)
        {
            look += "\n    (the blow-up state could not be written: " + std::string(e.what()) + ")";
        }
        try
        {
            io::CheckpointData d;
            d.application = app;
            d.time = lastGood_.time;
            d.step = lastGood_.step;
            d.deltaT = lastGood_.dt;
            d.writeIndex = lastGood_.writeIndex;
            d.writeInterval = control_.writeInterval;
            d.checkpointIndex = lastGood_.checkpointIndex;
            saveParticles(lastGood_.particles, d);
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
            look += "\n    The last good state (step " + std::to_string(lastGood_.step) +
                    ") is the checkpoint " + file.string() + ": after fixing the case, continue " +
                    "from it with '" + app + " -case " + caseDir_.string() +
                    " -restartFrom checkpoints/blowUp_lastGood.h5', or from the last regular " +
                    "checkpoint with -restart.";
        }
        catch (const std::exception& e)
        {
            look += "\n    (the last good checkpoint could not be written: " + std::string(e.what()) + ")";
        }
        char head[200];
        std::snprintf(head, sizeof head, "simulation blew up at step %ld, time %.9g (deltaT %.6g):\n    ",
                      stepTaken ? step_ : step_ + 1, time_, lastDt_);
        throw FatalError(head + diagnosis + look +
                         "\n    Output written before this step is intact. Usual causes: a sound speed "
                         "too low for the flow speed, a time step above the stability limit "
                         "(safetyFactor, deltaT), or missing stabilisation.");
    }

    std::string caseDirName() const
    {
        auto p = std::filesystem::absolute(caseDir_).lexically_normal();
        if (p.filename().empty()) p = p.parent_path();
        return p.filename().string();
    }

    void startClock()
    {
        wallStart_ = std::chrono::steady_clock::now();
        cpuStart_ = std::clock();
    }

    void logProgress(Real dt)
    {
        loggedStep_ = step_;
        const double wall =
            std::chrono::duration<double>(std::chrono::steady_clock::now() - wallStart_).count();
        const double cpu = double(std::clock() - cpuStart_) / CLOCKS_PER_SEC;
        const double done = time_ / control_.endTime;
        const double eta = done > 0 ? wall * (1.0 - done) / done : 0.0;
        char line[320];
        std::snprintf(line, sizeof line,
                      "Time = %.8g  step %ld  deltaT = %.4g%s  %zu particles  %.1f%% done  ETA %.0f s\n"
                      "ExecutionTime = %.2f s  ClockTime = %.0f s\n\n",
                      time_, step_, dt,
                      control_.adjustTimeStep ? (" (" + limits_.deciding(maxSpeed_) + ")").c_str() : "",
                      scene_.particles().realCount(), 100.0 * done, eta, cpu, wall);
        log_ << line << std::flush;
    }

    Scene& scene_;
    Integrator integrator_;
    io::RunControl control_;
    TimeStepLimits limits_;
    BlowUpGuard<Dim> guard_;
    io::VtpWriter& writer_;
    std::ostream& log_;
    std::filesystem::path caseDir_;
    Real time_ = 0;
    long step_ = 0;
    long loggedStep_ = -1;
    Real lastDt_ = 0;
    Real lastStableDt_ = 0;
    mutable Real maxSpeed_ = 0;
    mutable std::size_t fastest_ = 0;
    long writeIndex_ = 1;
    long checkpointIndex_ = 1;
    long lastCheckpointStep_ = -1;
    std::chrono::steady_clock::time_point lastCheckpointClock_;
    std::optional<io::CheckpointData> resume_;
    struct LastGood
    {
        ParticleSet<Dim> particles;
        io::StateMap state;
        Real time = 0, dt = 0;
        long step = 0, writeIndex = 1, checkpointIndex = 1;
        std::size_t written = 0;
    } lastGood_;
    bool memoryLogged_ = false;
    std::chrono::steady_clock::time_point wallStart_;
    std::clock_t cpuStart_ = 0;
};

} // namespace sph
