// TimeLoop: the run of one scene from startTime to endTime, as OpenFOAM's solvers do it:
// choose dt (stability limits or fixed, shortened to land on write times), advance with the
// integrator, check for blow-up, write .vtp/.pvd and monitors, and log progress:
//
//   Time = 2  step 1000  deltaT = 0.002 (viscous)  800 particles  12.5% done  ETA 7 s
//   ExecutionTime = 1.52 s  ClockTime = 1 s
#pragma once

#include "sph/core/FatalError.hpp"
#include "sph/io/RunControl.hpp"
#include "sph/io/VtpWriter.hpp"
#include "sph/scene/BlowUpGuard.hpp"
#include "sph/scene/TimeStepLimits.hpp"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <ctime>
#include <functional>
#include <ostream>
#include <string>

namespace sph
{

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

    TimeLoop(Scene& scene, const io::RunControl& control, TimeStepLimits limits,
             BlowUpGuard<Dim> guard, io::VtpWriter& writer, std::filesystem::path caseDir,
             std::ostream& log)
        : scene_(scene), control_(control), limits_(limits), guard_(guard), writer_(writer),
          log_(log), caseDir_(std::move(caseDir))
    {
    }

    Real time() const { return time_; }
    long step() const { return step_; }
    Real lastDeltaT() const { return lastDt_; }

    void run()
    {
        startClock();
        write();
        // Write times are k * writeInterval, computed, not accumulated, so that they stay exact.
        long writeIndex = 1;
        Real nextWrite = control_.writeInterval;
        const Real endTime = control_.endTime;
        const Real eps = 1e-12 * endTime;
        log_ << "\nStarting time loop\n\n";

        while (time_ < endTime - eps)
        {
            Real dt = chooseDeltaT();
            const Real stableDt = dt;  // before shortening to a write time: what the log shows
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

            if (afterStep) afterStep(time_, step_, dt);
            if (!byTime && step_ % static_cast<long>(control_.writeInterval) == 0) writeNow = true;
            const std::string stopReason = stopRequested ? stopRequested() : std::string();
            if (!stopReason.empty() && !writeNow) writeNow = true;  // the final state is written
            if (writeNow)
            {
                write();
                nextWrite = ++writeIndex * control_.writeInterval;
            }
            lastStableDt_ = stableDt;
            if (writeNow || step_ % control_.logInterval == 0) logProgress(stableDt);
            if (!stopReason.empty())
            {
                log_ << "Stopping at time " << time_ << " before endTime: " << stopReason << "\n";
                break;
            }
        }
        if (loggedStep_ != step_) logProgress(lastStableDt_);
        log_ << "End\n" << std::flush;
    }

private:
    Real chooseDeltaT() const
    {
        if (!control_.adjustTimeStep) return control_.deltaT;
        Real vmax = 0;
        const auto& ps = scene_.particles();
        for (std::size_t i = 0; i < ps.realCount(); ++i) vmax = std::max(vmax, ps.v[i].norm());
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

    [[noreturn]] void fail(const std::string& diagnosis)
    {
        // Keep the bad state for ParaView next to, not in, the run's .pvd.
        std::string where;
        try
        {
            io::VtpWriter dump(caseDir_, "blowUp");
            dump.write(scene_.particles(), time_);
            where = "\n    The state at failure is in " + (caseDir_ / "VTK/blowUp_000000.vtp").string() +
                    " (open it in ParaView next to the last good time of the .pvd).";
        }
        catch (const std::exception&)
        {
        }
        char head[160];
        std::snprintf(head, sizeof head, "simulation blew up at step %ld, time %.9g (deltaT %.6g):\n    ",
                      step_, time_, lastDt_);
        throw FatalError(head + diagnosis + where +
                         "\n    Output written before this step is intact. Usual causes: a sound speed "
                         "too low for the flow speed, a time step above the stability limit "
                         "(safetyFactor), or missing stabilisation.");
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
    std::chrono::steady_clock::time_point wallStart_;
    std::clock_t cpuStart_ = 0;
};

} // namespace sph
