// FluidRunSettings: what every fluid application reads the same way: RunSettings (system/
// controlDict, the common entries of system/sphSchemes, the starting checkpoint), the wall
// treatment's interfaceDensity and the fluid's properties.
//
// Usage (system/sphSchemes, besides RunSettings' entries and the scheme words):
//   interfaceDensity     fixed;    // boundary particles only: fixed (seed §4.2) | evolving
//   wallDensityFloor     no;       // boundary particles only: yes raises a wall particle's
//                                  // density to rho0 at each step's start (WeaklyCompressibleFluid)
//   openSides            (yMax);   // where the application's Model allows it (damBreakSPH,
//                                  // fluidSPH): sides of the domain box (xMin xMax yMin yMax zMin
//                                  // zMax) the fluid may leave through, as through a tank's open
//                                  // top; a fluid particle past one is removed (the log counts
//                                  // them). Default (): none, and a particle more than the box's
//                                  // size outside stops the run (the blow-up guard).
#pragma once

#include "sph/boundary/GhostWalls.hpp"
#include "sph/functionObjects/FluidMonitor.hpp"
#include "sph/functionObjects/FunctionObjectTypes.hpp"
#include "sph/functionObjects/InterfaceHeight.hpp"
#include "sph/io/VtpWriter.hpp"
#include "sph/parallel/GatheredOutput.hpp"
#include "sph/scene/TimeLoop.hpp"
#include "sph/setups/FluidProperties.hpp"
#include "sph/setups/RunSettings.hpp"
#include "sph/terms/TransportVelocity.hpp"

#include <cstdio>
#include <functional>
#include <iostream>
#include <string>
#include <type_traits>
#include <ostream>
#include <utility>
#include <vector>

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

// An entry of system/sphSchemes that only one wall treatment reads ('what' in the message) must
// not come with another: it would be ignored silently.
inline void onlyWithWalls(const io::Dictionary& schemes, const std::string& key,
                          const std::string& walls, const std::string& what)
{
    if (!schemes.found(key)) return;
    const std::string asked = schemes.get<std::string>("wallModel");
    if (asked != walls)
        schemes.fatal(key, "the case's walls are " + asked + ": " + key + " applies to " + what +
                               " only");
}

// A side of the domain box: axis and which end.
struct DomainSide
{
    int axis = 0;
    bool upper = false;
};

// openSides: the words of system/sphSchemes' list, for a Dim-dimensional case.
inline std::vector<DomainSide> readOpenSides(const io::Dictionary& schemes, int dim)
{
    std::vector<DomainSide> sides;
    if (!schemes.found("openSides")) return sides;
    const char* names[] = {"xMin", "xMax", "yMin", "yMax", "zMin", "zMax"};
    for (const auto& word : schemes.get<std::vector<std::string>>("openSides"))
    {
        int k = 0;
        while (k < 2 * dim && word != names[k]) ++k;
        if (k == 2 * dim)
            schemes.fatal("openSides", "openSides: '" + word + "' is not a side of the " +
                                           std::to_string(dim) + "D domain box (" +
                                           (dim == 2 ? "xMin xMax yMin yMax" :
                                                       "xMin xMax yMin yMax zMin zMax") + ")");
        sides.push_back({k / 2, k % 2 == 1});
    }
    return sides;
}

struct FluidRunSettings : RunSettings
{
    std::vector<DomainSide> openSides;  // where fluid leaving the domain is removed
    bool interfaceDensityEvolves = false;
    bool wallDensityFloor = false;
    std::string timeIntegration;  // the scheme of system/sphSchemes (checked against the Model)
    FluidProperties fluid;

    // 'args': the command line of an application that can continue from a checkpoint (null:
    // restarts are refused).
    template <class Model>
    static FluidRunSettings read(io::CaseFiles& files, const std::string& program,
                                 bool nuElsewhere = false, const io::ArgList* args = nullptr)
    {
        FluidRunSettings s;
        s.readCommon<Model>(files, program, args);
        const auto& schemes = *s.schemes;
        s.timeIntegration = schemes.get<std::string>("timeIntegration");
        onlyWithWalls(schemes, "interfaceDensity", "boundaryParticles", "boundary particles");
        onlyWithWalls(schemes, "ghostVelocity", "ghostParticles", "ghostParticles walls");
        onlyWithWalls(schemes, "wallDensityFloor", "boundaryParticles", "boundary particles");
        if (schemes.found("wallDensityFloor"))
            s.wallDensityFloor = schemes.get<bool>("wallDensityFloor");
        if (schemes.found("interfaceDensity"))
            s.interfaceDensityEvolves =
                schemes.getWord("interfaceDensity", {"fixed", "evolving"}) == "evolving";
        s.openSides = readOpenSides(schemes, Model::dim);
        s.fluid = FluidProperties::read(files, nuElsewhere);
        s.readStart(files, program, args);
        return s;
    }
};

// The log's "Motion" line when the scene's Model lists the transport velocity and the case
// switches it on.
template <class Scene>
void logTransportVelocity(const Scene& scene, const FluidProperties& fluid)
{
    if constexpr (Scene::hasTransport)
    {
        const Real pb = scene.terms().template get<terms::TransportVelocity>().backgroundPressure();
        if (pb > 0)
            std::printf("Motion  : transport velocity (Adami et al. 2013), background pressure "
                        "p_b = %g Pa = %g rho0 c0^2\n",
                        pb, pb / (fluid.rho0 * fluid.c0 * fluid.c0));
    }
}

// The open sides of a fluid scene (openSides in system/sphSchemes): after each step, fluid
// particles past one of them are removed, as water leaving a tank through its open top (what
// DualSPHysics does with particles leaving its domain, and interFoam's open atmosphere
// boundary). The log reports the removals at each written time, and the total mass removed.
template <class Scene>
class OpenSides
{
public:
    OpenSides(Scene& scene, const FluidRunSettings& settings, std::ostream& log)
        : scene_(scene), sides_(settings.openSides), log_(log)
    {
        if (sides_.empty()) return;
        if (scene.distribution())
            settings.schemes->fatal("openSides", "openSides: removing particles is not "
                                                 "available in a decomposed run (-parallel) yet");
        const auto& domain = scene.domain();
        const char* axes = "xyz";
        std::string names;
        for (const auto& side : sides_)
        {
            if (domain.periodic[side.axis])
                settings.schemes->fatal("openSides", std::string("openSides: the ") +
                                                         axes[side.axis] +
                                                         " axis is periodic; a periodic side "
                                                         "cannot be open");
            names += std::string(names.empty() ? "" : ", ") + axes[side.axis] +
                     (side.upper ? "Max" : "Min") + " = " +
                     std::to_string(side.upper ? domain.upper[side.axis]
                                               : domain.lower[side.axis]);
        }
        const auto& ps = scene.particles();
        for (std::size_t i = 0; i < ps.realCount(); ++i)
            if (ps.type[i] == static_cast<int>(ParticleType::Fluid)) fluidMass0_ += ps.m[i];
        log_ << "Domain  : open sides " << names
             << " (fluid leaving through them is removed: openSides)\n";
    }

    bool on() const { return !sides_.empty(); }

    void removeLeaving(Real t)
    {
        if (sides_.empty()) return;
        auto& ps = scene_.particles();
        const auto& domain = scene_.domain();
        const std::size_t n = ps.realCount();
        std::vector<char> drop(n, 0);
        std::size_t count = 0;
        Real mass = 0;
        for (std::size_t i = 0; i < n; ++i)
        {
            if (ps.type[i] != static_cast<int>(ParticleType::Fluid)) continue;
            for (const auto& side : sides_)
                if (side.upper ? ps.x[i][side.axis] > domain.upper[side.axis]
                               : ps.x[i][side.axis] < domain.lower[side.axis])
                {
                    drop[i] = 1;
                    ++count;
                    mass += ps.m[i];
                    break;
                }
        }
        if (count == 0) return;
        scene_.removeReal(drop);
        if (sinceReport_ == 0) firstSinceReport_ = t;
        sinceReport_ += count;
        removed_ += count;
        removedMass_ += mass;
    }

    // The removals since the last report, once per written time (not one line per step).
    void report(Real t)
    {
        if (sinceReport_ == 0) return;
        log_ << "Open sides: " << sinceReport_ << " fluid particle(s) left between t = "
             << firstSinceReport_ << " and " << t << " s, removed (" << removed_ << " in all, "
             << 100 * removedMass_ / fluidMass0_ << "% of the fluid's mass)\n";
        sinceReport_ = 0;
    }

    void summary(Real t)
    {
        if (sides_.empty()) return;
        report(t);
        log_ << "Open sides, in all: " << removed_ << " fluid particle(s) removed in this run, "
             << 100 * removedMass_ / fluidMass0_ << "% of the fluid's mass at its start\n";
    }

private:
    Scene& scene_;
    std::vector<DomainSide> sides_;
    std::ostream& log_;
    Real fluidMass0_ = 0;
    std::size_t removed_ = 0;
    Real removedMass_ = 0;
    std::size_t sinceReport_ = 0;
    Real firstSinceReport_ = 0;
};

// Run a built fluid scene to endTime as every fluid application does: .vtp/.pvd output, the
// function objects of system/controlDict's 'functions' (the fluid monitor, on by default, probes,
// fieldMinMax: functionObjects/FunctionObjectTable.hpp), the blow-up guard, re-sorting by cell
// every reorderInterval steps, checkpoints and the restart from settings.start; 'extraMonitor'
// (may be empty) is called after each step with the time, 'stopRequested' after it (a non-empty
// reason ends the run early, e.g. at steady state), 'afterWrite' after each .vtp is written, with
// its time; 'saveState' and 'restoreState' put the scene's own state (a controller, ...) into
// every checkpoint and take it back on a restart (TimeLoop's hooks of the same names);
// 'addFunctionObjects' adds the application's own function-object types and default entries
// (its monitors) to the table, after fluidMonitor.
template <class Model, class Scene>
void runFluidScene(Scene& scene, const FluidRunSettings& settings, io::CaseFiles& files,
                   const TimeStepLimits& limits, const std::function<void(Real)>& extraMonitor,
                   const std::function<std::string()>& stopRequested = {},
                   const std::function<void(Real)>& afterWrite = {},
                   const std::function<io::StateMap()>& saveState = {},
                   const std::function<void(const io::CheckpointState&)>& restoreState = {},
                   const functionObjects::AddFunctionObjects<Scene>& addFunctionObjects = {})
{
    // writeGhosts: only a ghost-particle wall has ghosts to show.
    using Walls = std::decay_t<decltype(scene.boundary())>;
    constexpr bool hasGhosts = std::is_same_v<Walls, boundary::GhostWalls<Scene::Dim>>;
    if (settings.control.writeGhosts && !hasGhosts)
        settings.control.refuse("writeGhosts", std::string("writeGhosts yes: this case has no "
                                "ghost particles to write (its walls: ") + Walls::name + ")");
    // A decomposed scene (parallel/): its output and function objects see the whole set on rank 0.
    parallel::GatheredOutput<Scene> output(scene);
    const functionObjects::SceneViewOf<Scene> view{output.particles(), scene.domain(),
                                                   scene.kernel()};
    using View = std::decay_t<decltype(view)>;
    auto table = functionObjects::genericFunctionObjects<View>();
    table.template add<functionObjects::FluidMonitor<View>>("fluidMonitor");
    table.addDefault("fluidMonitor", "fluidMonitor");
    table.template add<functionObjects::InterfaceHeight<View>>("interfaceHeight");
    if (addFunctionObjects) addFunctionObjects(table);
    auto functions = output.onMaster([&] {
        return table.create(settings.control.functions.get(), view, files.dir(),
                            settings.resumeAfter(), &std::cout);
    });
    io::VtpWriter writer(files.dir(), settings.control.outputNameOr(files.name()),
                         {settings.control.asciiOutput, settings.control.writePrecision});
    writer.setSmoothingLength(scene.kernel().h());
    if constexpr (hasGhosts)
        if (settings.control.writeGhosts)
            writer.addGhostsWith<Scene::Dim>([&scene](ParticleSet<Scene::Dim>& ps) {
                scene.boundary().update(ps, scene.kernel().support());
            });
    BlowUpGuard<Scene::Dim> guard(settings.densityBand[0] * settings.fluid.rho0,
                                  settings.densityBand[1] * settings.fluid.rho0);
    guard.setDomain(scene.domain());
    TimeLoop<Scene, typename Model::Integrator> loop(scene, settings.control, limits, guard,
                                                     writer, files.dir(), std::cout);
    output.attach(loop, writer, settings.control.gatheredOutput);
    if constexpr (detail::IsIntegratorChoice<typename Model::Integrator>::value)
    {
        loop.integrator().select(settings.timeIntegration);
        std::printf("Time integration: %s (%d force evaluation(s) per step)\n",
                    settings.timeIntegration.c_str(), loop.integrator().forceEvaluationsPerStep());
    }
    loop.mayStopAt(settings.mayStopAt);
    OpenSides<Scene> openSides(scene, settings, std::cout);
    loop.fluidMayLeave(openSides.on());
    if (settings.start) loop.resumeFrom(*settings.start);
    else functions.start({0.0, 0, 0.0});
    loop.afterStep = [&](Real t, long step, Real dt) {
        openSides.removeLeaving(t);
        output.gather();
        functions.execute({t, step, dt});
        if (extraMonitor) extraMonitor(t);
        if (step % settings.reorderInterval == 0) scene.sortByCell();
        else scene.migrate();
    };
    scene.evolveInterfaceDensity(settings.interfaceDensityEvolves);
    // wallDensityFloor (boundary-particle walls only, checked when read).
    if (settings.wallDensityFloor)
    {
        if (scene.wallsMayPull())
            settings.schemes->fatal("wallDensityFloor",
                                    "wallDensityFloor yes: this application's walls are always "
                                    "wetted and may pull (internal flow); a density floor does "
                                    "not apply");
        scene.floorWallDensity(true);
        std::printf("Walls   : boundary-particle density floored at rho0 = %g kg/m^3 at each "
                    "step's start (wallDensityFloor yes)\n", scene.eos().rho0());
    }
    loop.stopRequested = stopRequested;
    loop.afterWrite = [&](Real t) {
        openSides.report(t);
        functions.executeAtWrite({t, loop.step(), loop.lastDeltaT()},
                                 static_cast<long>(writer.written().size()) - 1);
        if (afterWrite) afterWrite(t);
    };
    loop.saveState = saveState;
    loop.restoreState = restoreState;
    try
    {
        loop.run();
    }
    catch (...)  // a blow-up: what had left before it is part of its diagnosis
    {
        openSides.summary(loop.time());
        throw;
    }
    openSides.summary(loop.time());
    functions.end({loop.time(), loop.step(), loop.lastDeltaT()});
    std::printf("Wrote %zu time(s) to %s.pvd\n", writer.written().size(),
                (files.dir() / writer.name()).string().c_str());
}

} // namespace sph::setups
