// FluidRunSettings: what every fluid application reads the same way: system/controlDict,
// system/sphSchemes (checked against the Model; smoothingLengthRatio, reorderInterval,
// densityBand) and the fluid's properties.
//
// Usage (system/sphSchemes, besides the scheme words):
//   smoothingLengthRatio 1.3;      // h / dx, [1, 3]
//   reorderInterval      100;      // steps between re-sorting particles by cell
//   densityBand          (0.5 1.5);// blow-up guard: allowed rho / rho0
//   interfaceDensity     fixed;    // boundary particles only: fixed (seed §4.2) | evolving
#pragma once

#include "sph/io/ArgList.hpp"
#include "sph/io/CaseFiles.hpp"
#include "sph/io/Checkpoint.hpp"
#include "sph/io/RunControl.hpp"
#include "sph/scene/ModelCheck.hpp"
#include "sph/functionObjects/FluidMonitor.hpp"
#include "sph/io/VtpWriter.hpp"
#include "sph/scene/TimeLoop.hpp"
#include "sph/setups/FluidProperties.hpp"

#include <cstdio>
#include <functional>
#include <iostream>
#include <memory>
#include <string>
#include <type_traits>
#include <utility>

namespace sph::setups
{

namespace detail
{
template <class I, class = void>
struct IsIntegratorChoice : std::false_type {};
template <class I>
struct IsIntegratorChoice<I, std::void_t<decltype(std::declval<I&>().select(std::string()))>>
    : std::true_type {};
} // namespace detail

struct FluidRunSettings
{
    io::RunControl control;
    const io::Dictionary* schemes = nullptr;
    Real hOverDx = 1.3;
    long reorderInterval = 100;
    Vec<2> densityBand = Vec<2>(0.5, 1.5);
    bool interfaceDensityEvolves = false;
    std::string timeIntegration;  // the scheme of system/sphSchemes (checked against the Model)
    FluidProperties fluid;
    // The checkpoint the run continues from (startFrom latestTime, -restart, -restartFrom), or
    // null for a run from t = 0. Read (and verified) before any output is touched.
    std::shared_ptr<const io::CheckpointData> start;

    // The restart time for monitors (CsvWriter's resumeAfter): -1 for a fresh run.
    double resumeAfter() const { return start ? start->time : -1.0; }

    template <class Model>
    static FluidRunSettings read(io::CaseFiles& files, const std::string& program,
                                 bool nuElsewhere = false, const io::ArgList* args = nullptr)
    {
        FluidRunSettings s;
        s.control = io::RunControl::read(files.dict("system/controlDict"), program);
        if (args)
        {
            s.control.restartRequired = args->restart();
            s.control.restartFile = args->restartFile();
        }
        const auto& schemes = files.dict("system/sphSchemes");
        s.schemes = &schemes;
        checkModelSchemes<Model>(schemes, program);
        s.timeIntegration = schemes.get<std::string>("timeIntegration");
        if (schemes.found("smoothingLengthRatio"))
            s.hOverDx = schemes.getInRange("smoothingLengthRatio", 1.0, 3.0);
        if (schemes.found("reorderInterval"))
            s.reorderInterval = static_cast<long>(schemes.getInRange("reorderInterval", 1, 1e9));
        s.densityBand = schemes.getOrDefault<Vec<2>>("densityBand", s.densityBand);
        if (!(s.densityBand[0] > 0 && s.densityBand[0] < 1 && s.densityBand[1] > 1))
            schemes.fatal("densityBand", "densityBand (low high) is relative to rho0 and needs "
                                         "0 < low < 1 < high");
        if (schemes.found("interfaceDensity"))
        {
            if (std::string(Model::Boundary::name) != "boundaryParticles")
                schemes.fatal("interfaceDensity", program + " has " + Model::Boundary::name +
                                                      " walls: interfaceDensity applies to boundary "
                                                      "particles only");
            s.interfaceDensityEvolves =
                schemes.getWord("interfaceDensity", {"fixed", "evolving"}) == "evolving";
        }
        s.fluid = FluidProperties::read(files, nuElsewhere);
        // An application opts in to restarts by passing its command line (and, if it has state
        // of its own, runFluidScene's saveState/restoreState); one that does not refuses them
        // rather than continue without its controller state.
        if (!args && s.control.startFrom == io::RunControl::StartFrom::LatestTime)
            files.dict("system/controlDict")
                .fatal("startFrom", program + " cannot continue from a checkpoint yet: use "
                                              "'startFrom startTime;'");
        if (!args && io::ArgList::restartOptionGiven())
            throw FatalError(program + " cannot continue from a checkpoint yet (-restart, "
                                       "-restartFrom)");
        if (auto cp = io::startingCheckpoint(files.dir(), s.control))
            s.start = std::make_shared<const io::CheckpointData>(std::move(*cp));
        else if (s.control.startFrom == io::RunControl::StartFrom::LatestTime)
            std::printf("startFrom latestTime: no checkpoint yet, starting at time 0\n");
        return s;
    }
};

// Run a built fluid scene to endTime as every fluid application does: .vtp/.pvd output, the
// fluid monitor every step, the blow-up guard, re-sorting by cell every reorderInterval steps,
// checkpoints and the restart from settings.start; 'extraMonitor' (may be empty) is called after
// each step with the time, 'stopRequested' after it (a non-empty reason ends the run early, e.g.
// at steady state), 'afterWrite' after each .vtp is written, with its time; 'saveState' and
// 'restoreState' put the scene's own state (a controller, ...) into every checkpoint and take it
// back on a restart (TimeLoop's hooks of the same names).
template <class Model, class Scene>
void runFluidScene(Scene& scene, const FluidRunSettings& settings, io::CaseFiles& files,
                   const TimeStepLimits& limits, const std::function<void(Real)>& extraMonitor,
                   const std::function<std::string()>& stopRequested = {},
                   const std::function<void(Real)>& afterWrite = {},
                   const std::function<io::StateMap()>& saveState = {},
                   const std::function<void(const io::CheckpointState&)>& restoreState = {})
{
    io::VtpWriter writer(files.dir(), files.name());
    functionObjects::FluidMonitor<2> monitor(files.dir(), settings.resumeAfter());
    BlowUpGuard<2> guard(settings.densityBand[0] * settings.fluid.rho0,
                         settings.densityBand[1] * settings.fluid.rho0);
    guard.setDomain(scene.domain());
    TimeLoop<Scene, typename Model::Integrator> loop(scene, settings.control, limits, guard,
                                                     writer, files.dir(), std::cout);
    if constexpr (detail::IsIntegratorChoice<typename Model::Integrator>::value)
    {
        loop.integrator().select(settings.timeIntegration);
        std::printf("Time integration: %s (%d force evaluation(s) per step)\n",
                    settings.timeIntegration.c_str(), loop.integrator().forceEvaluationsPerStep());
    }
    if (settings.start) loop.resumeFrom(*settings.start);
    loop.afterStep = [&](Real t, long step, Real dt) {
        monitor.write(scene.particles(), t, step, dt);
        if (extraMonitor) extraMonitor(t);
        if (step % settings.reorderInterval == 0) scene.sortByCell();
    };
    scene.evolveInterfaceDensity(settings.interfaceDensityEvolves);
    loop.stopRequested = stopRequested;
    loop.afterWrite = afterWrite;
    loop.saveState = saveState;
    loop.restoreState = restoreState;
    loop.run();
    std::printf("Wrote %zu time(s) to %s.pvd\n", writer.written().size(),
                (files.dir() / files.name()).string().c_str());
}

} // namespace sph::setups
