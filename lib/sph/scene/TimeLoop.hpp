// TimeLoop: the run of one scene from startTime to endTime, as OpenFOAM's solvers do it. Each
// step: choose dt (the stability limits of TimeStepLimits at the particles' |v|max, largest
// local sound speed and |a|max, times safetyFactor, or the fixed deltaT, shortened to land on
// the next write time and on endTime), advance with the integrator, check for blow-up,
// call the scene's hooks, write .vtp/.pvd on the write schedule (writeControl
// adjustableRunTime: every writeInterval seconds, exactly; timeStep: every writeInterval
// steps), and stop at endTime, when stopRequested answers, or on a blow-up (the dt collapsing
// below its floor, or the BlowUpGuard failing), or when system/controlDict is edited to 'stopAt
// writeNow;' (the step's .vtp and a checkpoint are written) or 'stopAt noWriteNow;' (nothing is;
// io::StopAtWatch re-reads the entry). The checkpoints, the restart, the stop signals
// and the blow-up dumps are the Checkpointer's; the progress lines the RunLog's:
//
//   Time = 2  step 1000  deltaT = 0.002 (viscous)  800 particles  12.5% done  ETA 7 s
//   ExecutionTime = 1.52 s  ClockTime = 1 s
//
// (every logInterval steps, every logClockInterval wall-clock seconds and at every write).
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
#include "sph/scene/Checkpointer.hpp"
#include "sph/scene/RunLog.hpp"
#include "sph/scene/TimeStepLimits.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <functional>
#include <optional>
#include <ostream>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

namespace sph
{

namespace detail
{
// Whether the scene's equation of state gives a local sound speed (Tait does; LinearSolid's
// dp/drho is constant).
template <class S, class = void>
struct HasLocalSoundSpeed : std::false_type {};
template <class S>
struct HasLocalSoundSpeed<
    S, std::void_t<decltype(std::declval<const S&>().eos().soundSpeed(Real()) /
                            std::declval<const S&>().eos().c0())>> : std::true_type {};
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

    // Domain decomposition (parallel/GatheredOutput.hpp sets these; Checkpointer.hpp says
    // what each does); unset in a serial run. A decomposed run takes its dt from all processes,
    // stops all of them on a blow-up seen by any (the dumps gathered), writes from rank 0 the
    // output and the checkpoints of the whole set, stops all after the same step when any
    // process catches SIGINT/SIGTERM, and follows rank 0's reading of stopAt.
    ProcessHooks<Dim> processes;

    TimeLoop(Scene& scene, const io::RunControl& control, TimeStepLimits limits,
             BlowUpGuard<Dim> guard, io::VtpWriter& writer, std::filesystem::path caseDir,
             std::ostream& log)
        : scene_(scene), control_(control), limits_(limits), guard_(guard), writer_(writer),
          log_(log, control.endTime, control.logClockInterval), stopAtWatch_(control, log),
          checkpointer_(scene, integrator_, control, writer, std::move(caseDir), log,
                        saveLoopState_, restoreLoopState_, processes)
    {
        // The checkpoint carries the loop's |a|max with the scene's state, so that the first
        // step of a restarted run has the force limit of the uninterrupted one.
        saveLoopState_ = [this] {
            io::StateMap state = saveState ? saveState() : io::StateMap{};
            state[accelerationKey] = {extremes_.acceleration};
            return state;
        };
        restoreLoopState_ = [this](const io::CheckpointState& c) {
            io::CheckpointState rest = c;
            extremes_.acceleration = rest.has(accelerationKey) ? c.get(accelerationKey, 1)[0] : 0;
            rest.values.erase(accelerationKey);
            if (restoreState) restoreState(rest);
            else if (!rest.values.empty())
                throw FatalError(c.file, 0, "", "the checkpoint holds controller state ('" +
                                                    rest.values.begin()->first +
                                                    "', ...) that this application does not use");
        };
    }
    // The checkpointer holds on to this loop's integrator and hooks.
    TimeLoop(const TimeLoop&) = delete;
    TimeLoop& operator=(const TimeLoop&) = delete;

    Real time() const { return at_.time; }
    long step() const { return at_.step; }
    // The integrator (a Model's IntegratorChoice is told the case's scheme here).
    Integrator& integrator() { return integrator_; }
    Real lastDeltaT() const { return at_.deltaT; }

    // What may end the run before endTime ("steady state"), for the log's ETA.
    void mayStopAt(std::string earlyStop) { log_.mayStopAt(std::move(earlyStop)); }
    // Open sides: a checkpoint may hold fewer fluid particles than the case generates.
    void fluidMayLeave(bool may) { checkpointer_.fluidMayLeave(may); }

    // Continue from this checkpoint when run() starts (instead of writing the initial state).
    void resumeFrom(io::CheckpointData checkpoint)
    {
        checkpointer_.resumeFrom(std::move(checkpoint));
    }

    // The checkpoint of the current state.
    io::CheckpointData checkpointData() const { return checkpointer_.data(at_); }

    void run()
    {
        log_.startClock();
        const Real endTime = control_.endTime;
        const Real eps = 1e-12 * endTime;
        checkpointer_.removeTemporariesOfInterruptedRun();
        if (checkpointer_.resuming()) checkpointer_.restore(at_);
        else
        {
            checkpointer_.startAfresh();
            write();
            // Write times are k * writeInterval, computed, not accumulated, so they stay exact.
            at_.writeIndex = 1;
        }
        Real nextWrite = at_.writeIndex * control_.writeInterval;
        const Real floor = deltaTFloor();
        const bool byTime =
            control_.writeControl == io::RunControl::WriteControl::AdjustableRunTime;
        checkpointer_.startClock();
        const auto stopSignals = checkpointer_.catchStopSignals();
        log_.startingLoop(at_.time);

        Real stableDt = 0;  // before shortening to a write time: what the log shows
        io::RunControl::StopAt stopAt = io::RunControl::StopAt::EndTime;
        while (at_.time < endTime - eps)
        {
            checkpointer_.keepLastGood(at_);
            Real dt = chooseDeltaT();
            stableDt = dt;
            if (control_.adjustTimeStep && dt < floor) failDeltaT(dt, floor);
            bool writeNow = false;
            // Land exactly on the next write time (and on endTime).
            const Real target = byTime ? std::min(nextWrite, endTime) : endTime;
            if (at_.time + dt >= target - eps)
            {
                dt = target - at_.time;
                writeNow = byTime && target >= nextWrite - eps;
            }
            integrator_.step(scene_, at_.time, dt);
            measureAcceleration();
            ++at_.step;
            at_.time = (at_.time + dt >= target - eps) ? target : at_.time + dt;
            at_.deltaT = dt;

            auto failure = guard_.check(scene_.particles(), [&](const Vec<Dim>& x) {
                return scene_.boundary().crossed(x);
            });
            if (processes.firstFailure) failure = processes.firstFailure(failure);
            if (failure) fail(*failure);

            if (!log_.memoryLogged()) logMemory();
            if (afterStep) afterStep(at_.time, at_.step, dt);
            if (!byTime && at_.step % static_cast<long>(control_.writeInterval) == 0)
                writeNow = true;
            const std::string stopReason = stopRequested ? stopRequested() : std::string();
            if (!stopReason.empty()) writeNow = true;  // the final state is written
            if (writeNow)
            {
                write();
                nextWrite = ++at_.writeIndex * control_.writeInterval;
            }
            if (writeNow || at_.step % control_.logInterval == 0 || log_.clockDue())
                logProgress(stableDt);
            if (checkpointer_.due(at_)) checkpointer_.write(at_);
            if (checkpointer_.stopSignalled())
            {
                logProgress(stableDt);
                checkpointer_.stopForSignal(at_);
            }
            if (!stopReason.empty())
            {
                log_.stoppingEarly(at_.time, stopReason);
                break;
            }
            stopAt = pollStopAt();
            if (stopAt != io::RunControl::StopAt::EndTime)
            {
                if (stopAt == io::RunControl::StopAt::WriteNow)
                {
                    if (!writeNow) write();
                    checkpointer_.writeUnlessDone(at_);
                }
                log_.stoppingEarly(at_.time,
                                   std::string("stopAt ") + io::RunControl::stopAtWord(stopAt) +
                                       " in " + control_.fileName +
                                       (stopAt == io::RunControl::StopAt::WriteNow
                                            ? " (this time written: .vtp and checkpoint)"
                                            : " (nothing written at this time)"));
                break;
            }
        }
        if (!log_.logged(at_.step)) logProgress(stableDt);
        if (stopAt != io::RunControl::StopAt::NoWriteNow) checkpointer_.atEnd(at_);
        log_.end();
    }

private:
    // The controlDict's stopAt as it is now; an edit that makes it invalid stops the run with
    // a checkpoint to continue from once it is fixed.
    // Decomposed: rank 0 reads it, every process follows.
    io::RunControl::StopAt pollStopAt()
    {
        if (!processes.decomposed)
        {
            try
            {
                return stopAtWatch_.poll();
            }
            catch (const FatalError& e)
            {
                checkpointer_.stopForBadEdit(at_, &e);
            }
        }
        constexpr long badEdit = -1;
        long stopAt = 0;
        std::optional<FatalError> error;
        if (processes.writes)
        {
            try
            {
                stopAt = static_cast<long>(stopAtWatch_.poll());
            }
            catch (const FatalError& e)
            {
                error = e;
                stopAt = badEdit;
            }
        }
        stopAt = processes.fromMaster(stopAt);
        if (stopAt == badEdit) checkpointer_.stopForBadEdit(at_, error ? &*error : nullptr);
        return static_cast<io::RunControl::StopAt>(stopAt);
    }

    // The time-step collapse floor: minDeltaT, or by default half the stable dt at rest (the
    // acoustic limit halves when the fastest particle reaches the sound speed).
    Real deltaTFloor() const
    {
        if (!control_.adjustTimeStep) return 0;
        if (control_.minDeltaT >= 0) return control_.minDeltaT;
        Real dt = control_.safetyFactor * limits_.stable(ParticleExtremes{});
        if (control_.maxDeltaT > 0) dt = std::min(dt, control_.maxDeltaT);
        if (control_.deltaT > 0) dt = std::min(dt, control_.deltaT);
        return 0.5 * dt;
    }

    // The fixed deltaT, or safetyFactor times the stability limit at the particles' extremes
    // (kept for the log and a collapse report), capped by maxDeltaT and deltaT.
    Real chooseDeltaT()
    {
        if (!control_.adjustTimeStep) return control_.deltaT;
        measureSpeeds();
        deciding_ = limits_.deciding(extremes_);
        Real dt = control_.safetyFactor * limits_.stable(extremes_);
        if (control_.maxDeltaT > 0) dt = std::min(dt, control_.maxDeltaT);
        if (control_.deltaT > 0) dt = std::min(dt, control_.deltaT);
        return dt;
    }

    // |v|max over the real particles (the fastest kept for a collapse report) and the largest
    // local sound speed over those whose density evolves: c0 scaled by c(rho) / c(rho0) of the
    // scene's equation of state, at their largest density (Tait's c rises with rho for its
    // gamma >= 1: one pow a step, not one a particle). Serial maxima: the same whatever the
    // thread count.
    void measureSpeeds()
    {
        Real vmax = 0, rhoMax = 0;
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
            if constexpr (detail::HasLocalSoundSpeed<Scene>::value)
                if (scene_.evolvesDensity(i)) rhoMax = std::max(rhoMax, ps.rho[i]);
        }
        // A decomposed run steps with the maxima over all processes (order-free: exact).
        if (processes.maxOverProcesses)
        {
            vmax = processes.maxOverProcesses(vmax);
            rhoMax = processes.maxOverProcesses(rhoMax);
        }
        Real ratio = 0;
        if constexpr (detail::HasLocalSoundSpeed<Scene>::value)
            if (rhoMax > 0) ratio = scene_.eos().soundSpeed(rhoMax) / scene_.eos().c0();
        extremes_.speed = vmax;
        extremes_.soundSpeed = ratio > 0 ? ratio * limits_.c0 : limits_.c0;
    }

    // |a|max of the moving particles at the step's last force evaluation.
    void measureAcceleration()
    {
        const auto& rates = scene_.rates();
        const std::size_t n = scene_.particles().realCount();
        Real amax = 0;
        if (rates.size() >= n)
            for (std::size_t i = 0; i < n; ++i)
                if (scene_.movesParticle(i)) amax = std::max(amax, rates[i].dvdt.norm());
        if (processes.maxOverProcesses) amax = processes.maxOverProcesses(amax);
        extremes_.acceleration = amax;
    }

    [[noreturn]] void failDeltaT(Real dt, Real floor)
    {
        const std::string what =
            "its speed |U| = " + RunLog::exact(extremes_.speed) + " (c0 = " +
            RunLog::exact(limits_.c0) + ", largest c = " + RunLog::exact(extremes_.soundSpeed) +
            ", |a|max = " + RunLog::exact(extremes_.acceleration) + ") sets the " +
            TimeStepLimits::name(deciding_) + " limit: deltaT = " +
            RunLog::exact(dt) + " collapsed below the floor " + RunLog::exact(floor) +
            (control_.minDeltaT >= 0
                 ? " (minDeltaT)"
                 : " (half the stable deltaT at rest; set minDeltaT to change it)");
        fail("the time step collapsed. The fastest " +
                 BlowUpGuard<Dim>::diagnose(scene_.particles(), fastest_, what),
             false);
    }

    // Stop on a blow-up, with the diagnosis and the dumps of the last good and the failed state.
    // 'stepTaken': the failed state is after the step (guard), not before it (dt collapse).
    [[noreturn]] void fail(const std::string& diagnosis, bool stepTaken = true)
    {
        // Decomposed: every process is here (the failure and dt are reduced over processes);
        // the dumps are of the gathered sets, written by rank 0, which alone reports.
        const std::string look = checkpointer_.dumpBlowUp(at_, stepTaken);
        if (!processes.writes && processes.quietStop) processes.quietStop();
        char head[200];
        std::snprintf(head, sizeof head,
                      "simulation blew up at step %ld, time %.9g (deltaT %.6g):\n    ",
                      stepTaken ? at_.step : at_.step + 1, at_.time, at_.deltaT);
        throw FatalError(head + diagnosis + look +
                         "\n    Output written before this step is intact. Usual causes: a sound "
                         "speed too low for the flow speed, a time step above the stability "
                         "limit (safetyFactor, deltaT), or missing stabilisation.");
    }

    void write()
    {
        if (processes.write) processes.write(at_.time);
        else writer_.write(scene_.particles(), at_.time,
                           extraArrays ? extraArrays() : std::vector<io::PointArray>{});
        if (afterWrite) afterWrite(at_.time);
    }

    void logProgress(Real dt)
    {
        log_.progress(at_.time, at_.step, dt,
                      control_.adjustTimeStep ? TimeStepLimits::name(deciding_) : "",
                      scene_.particles().realCount());
    }

    // After the first step, when every buffer has its size: the bytes per particle of each
    // field the scene, its integrator and the blow-up guard's last good copy hold.
    void logMemory()
    {
        MemoryUse use = scene_.memoryUse();
        use.push_back(integrator_.memoryUse());
        use.push_back(checkpointer_.lastGoodMemory());
        log_.memory(use, scene_.particles().realCount());
    }

    Scene& scene_;
    Integrator integrator_;
    io::RunControl control_;
    TimeStepLimits limits_;
    BlowUpGuard<Dim> guard_;
    io::VtpWriter& writer_;
    RunLog log_;
    io::StopAtWatch stopAtWatch_;
    // The hooks the checkpointer calls: the scene's saveState/restoreState and the loop's |a|max.
    static constexpr const char* accelerationKey = "timeLoop.maxAcceleration";
    std::function<io::StateMap()> saveLoopState_;
    std::function<void(const io::CheckpointState&)> restoreLoopState_;
    Checkpointer<Scene, Integrator> checkpointer_;
    RunPosition at_;
    ParticleExtremes extremes_;  // at the last dt choice (|a|max: the last force evaluation)
    TimeStepLimits::Limit deciding_ = TimeStepLimits::Limit::Acoustic;  // and what it chose
    std::size_t fastest_ = 0;    // the fastest particle's index
};

} // namespace sph
