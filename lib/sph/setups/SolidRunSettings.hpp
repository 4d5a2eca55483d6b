// SolidRunSettings: what every elastic-solid application reads the same way: RunSettings
// (system/controlDict, the common entries of system/sphSchemes, the starting checkpoint) and
// the material, constant/solidProperties (solid/ElasticMaterial). runSolidScene: the run tail
// the solid applications share.
#pragma once

#include "sph/functionObjects/FunctionObjectTypes.hpp"
#include "sph/functionObjects/SolidEnergyMonitor.hpp"
#include "sph/io/VtpWriter.hpp"
#include "sph/parallel/GatheredOutput.hpp"
#include "sph/scene/TimeLoop.hpp"
#include "sph/setups/RunSettings.hpp"
#include "sph/solid/ElasticMaterial.hpp"

#include <cmath>
#include <cstdio>
#include <functional>
#include <iostream>
#include <memory>
#include <optional>
#include <string>
#include <type_traits>
#include <utility>

namespace sph::setups
{

struct SolidRunSettings : RunSettings
{
    solid::ElasticMaterial material;

    // 'args': the command line of an application that can continue from a checkpoint (null:
    // restarts are refused).
    template <class Model>
    static SolidRunSettings read(io::CaseFiles& files, const std::string& program,
                                 const io::ArgList* args = nullptr)
    {
        SolidRunSettings s;
        s.readCommon<Model>(files, program, args);
        s.material = solid::ElasticMaterial::read(files.dict("constant/solidProperties"));
        s.readStart(files, program, args);
        return s;
    }

    // The context the terms build themselves from (of the kernel's dimension).
    template <class Kernel>
    terms::TermContext<Kernel::dim> termContext(Real dx, const Kernel& kernel) const
    {
        terms::TermContext<Kernel::dim> c;
        c.h = kernel.h();
        c.dx = dx;
        c.rho0 = material.rho0;
        c.c0 = material.c0();
        c.kernelAtSpacing = kernel.value(dx);
        c.shearModulus = material.shearModulus();
        c.schemes = schemes;
        return c;
    }

    // Stability limits: the acoustic limit with the longitudinal wave speed (the fastest signal
    // of the solid) and Monaghan's artificial-viscosity limit for the case's zeta1, zeta2.
    template <class Terms>
    TimeStepLimits limits(Real h, const Terms& terms) const
    {
        return timeStepLimits(h, material.longitudinalSpeed(), 0.0, 0.0, terms);
    }
};

// The .vtp point arrays of a solid: stress components (sigma = -p I + S; in 2D plane strain,
// sigma_zz = -p - (S_xx + S_yy); in 3D sigma_zz, and sigmaXZ, sigmaYZ after the others), von
// Mises stress sqrt(3/2 S:S), and the body label under 'bodyName'.
template <class Scene>
std::vector<io::PointArray> solidArrays(const Scene& scene, const std::string& bodyName)
{
    constexpr bool is3D = Scene::Dim == 3;
    const auto& ps = scene.particles();
    const std::size_t n = ps.realCount();
    io::PointArray xx{"sigmaXX", 1, {}}, yy{"sigmaYY", 1, {}}, xy{"sigmaXY", 1, {}},
        zz{"sigmaZZ", 1, {}}, vm{"vonMises", 1, {}}, body{bodyName, 1, {}},
        xz{"sigmaXZ", 1, {}}, yz{"sigmaYZ", 1, {}};
    for (auto* a : {&xx, &yy, &xy, &zz, &vm, &body}) a->values.resize(n);
    if constexpr (is3D)
        for (auto* a : {&xz, &yz}) a->values.resize(n);
    const auto& S = scene.deviatoricStress();
    for (std::size_t i = 0; i < n; ++i)
    {
        const auto sigma = scene.stress(i);
        xx.values[i] = sigma(0, 0);
        yy.values[i] = sigma(1, 1);
        xy.values[i] = sigma(0, 1);
        if constexpr (is3D)
        {
            zz.values[i] = sigma(2, 2);
            xz.values[i] = sigma(0, 2);
            yz.values[i] = sigma(1, 2);
        }
        else
            zz.values[i] = -ps.p[i] - S[i].trace();
        vm.values[i] = std::sqrt(1.5 * scene.deviatoricSquared(i));
        body.values[i] = scene.body()[i];
    }
    if constexpr (is3D) return {xx, yy, xy, zz, vm, body, xz, yz};
    else return {xx, yy, xy, zz, vm, body};
}

namespace detail
{
// A scene that sums its own energy balance (energies(): the total-Lagrangian solid's strain
// energy and exact viscous work) instead of the updated-Lagrangian one of SolidEnergyOf::of.
template <class Scene, class = void>
struct HasOwnEnergies : std::false_type {};
template <class Scene>
struct HasOwnEnergies<Scene, std::void_t<decltype(std::declval<const Scene&>().energies())>>
    : std::true_type {};
} // namespace detail

// -parallel: the scene the solid's monitors see on rank 0, the whole set gathered in the serial
// run's order (a copy of the scene, not decomposed, that runSolidScene refreshes after every
// step), so that their sums run in the serial order and their files are the serial run's byte
// for byte; in a serial run, and on the other processes, the scene itself.
template <class Scene>
const Scene& monitoredScene(const Scene& scene, std::optional<Scene>& whole)
{
    if (!scene.distribution() || !scene.distribution()->communicator().master()) return scene;
    whole.emplace(scene.undistributedCopy());
    return *whole;
}

// Run a built solid scene to endTime (or until 'stop' answers a reason): .vtp/.pvd output with
// the stress arrays, the function objects of system/controlDict's 'functions' (the energy
// monitor solidEnergy, on by default, probes, fieldMinMax: functionObjects/
// FunctionObjectTable.hpp),
// the blow-up guard, re-sorting by cell, checkpoints and the restart from settings.start;
// 'extraMonitor' (may be empty) is called after each step (and, on a fresh start, for the
// initial state at step 0) with time, step and the energies. The scene's stress and body labels
// go into every checkpoint; 'saveState' and 'restoreState' add the application's own (its
// monitors' running figures); 'addFunctionObjects' adds the application's own function-object
// types and default entries (its monitors) to the table, after solidEnergy.
// Decomposed (Scene::distributeOver): 'whole' is monitoredScene's copy on rank 0 (null on the
// others): the function objects, the energies, the artificial viscosity's work and
// 'extraMonitor' run there only, on the whole set gathered after every step (with the stress
// and body labels); the output and the checkpoints are those of parallel/GatheredOutput.hpp
// (the stress arrays of each piece or of the gathered set; the stress and body labels in the
// checkpoint gathered in the serial run's order).
template <class Model, class Scene>
void runSolidScene(Scene& scene, const SolidRunSettings& settings, io::CaseFiles& files,
                   const TimeStepLimits& limits, const std::string& bodyName,
                   const std::function<void(Real, long,
                                            const functionObjects::SolidEnergyOf<Scene::Dim>&)>&
                       extraMonitor,
                   const std::function<std::string()>& stop = {},
                   const std::function<io::StateMap()>& saveState = {},
                   const std::function<void(const io::CheckpointState&)>& restoreState = {},
                   const functionObjects::AddFunctionObjects<Scene>& addFunctionObjects = {},
                   Scene* whole = nullptr)
{
    parallel::GatheredOutput<Scene> output(scene);
    if (output.decomposed() && output.writes() != (whole != nullptr))
        throw FatalError("runSolidScene: a decomposed run needs the whole scene on rank 0 "
                         "(monitoredScene)");
    const Scene& seen = whole ? *whole : scene;
    if (output.decomposed())
    {
        output.gatherStateWith([&scene] { return scene.saveState(); },
                               [whole](const ParticleSet<Scene::Dim>& ps, const io::StateMap& s) {
                                   whole->particles() = ps;
                                   whole->restoreState(io::CheckpointState{s, "(gathered)"});
                               });
        output.gather();
        output.ownArrays = [&] { return solidArrays(scene, bodyName); };
        output.wholeArrays = [&] { return solidArrays(seen, bodyName); };
    }
    const bool monitors = output.writes();  // rank 0 or a serial run
    // The energies of the current step, summed once for the solidEnergy file and extraMonitor
    // (the scene's own, or the updated-Lagrangian balance with the sampled viscous work).
    constexpr bool ownEnergies = detail::HasOwnEnergies<Scene>::value;
    const Real shearModulus = settings.material.shearModulus();
    long step = 0, energyStep = -1;
    functionObjects::SolidEnergyOf<Scene::Dim> energy;
    // the artificial viscosity's work, its power sampled every 10 steps (ViscousWork), checkpointed
    functionObjects::ViscousWork viscousWork(10);
    const auto energies = [&]() {
        if (energyStep != step)
        {
            if constexpr (ownEnergies) energy = seen.energies();
            else
            {
                energy = functionObjects::SolidEnergyOf<Scene::Dim>::of(seen, shearModulus);
                viscousWork.fill(energy);
            }
        }
        energyStep = step;
        return energy;
    };
    const auto view = functionObjects::sceneView(seen);
    using View = std::decay_t<decltype(view)>;
    auto table = functionObjects::genericFunctionObjects<View>();
    using EnergyMonitor = functionObjects::SolidEnergyMonitor<Scene::Dim>;
    table.add("solidEnergy", EnergyMonitor::keys(),
              [&](const functionObjects::FunctionObjectContext& c, const View&) {
                  return std::make_unique<EnergyMonitor>(c, energies);
              });
    table.addDefault("solidEnergy", "solidEnergy");
    if (addFunctionObjects) addFunctionObjects(table);
    auto functions = output.onMaster([&] {
        return table.create(settings.control.functions.get(), view, files.dir(),
                            settings.resumeAfter(), &std::cout);
    });
    if (settings.control.writeGhosts)
        settings.control.refuse("writeGhosts", "writeGhosts yes: an elastic solid has no ghost "
                                               "particles to write");
    io::VtpWriter writer(files.dir(), settings.control.outputNameOr(files.name()),
                         {settings.control.asciiOutput, settings.control.writePrecision});
    writer.setSmoothingLength(scene.kernel().h());
    BlowUpGuard<Scene::Dim> guard(settings.densityBand[0] * settings.material.rho0,
                                  settings.densityBand[1] * settings.material.rho0);
    TimeLoop<Scene, typename Model::Integrator> loop(scene, settings.control, limits, guard,
                                                     writer, files.dir(), std::cout);
    output.attach(loop, writer, settings.control.gatheredOutput);
    loop.mayStopAt(settings.mayStopAt);
    if (settings.start) loop.resumeFrom(*settings.start);
    else if (monitors)
    {
        if constexpr (!ownEnergies) viscousWork.start(seen);
        // The monitor files of a restarted run hold the initial rows already.
        functions.start({0.0, 0, 0.0});
        if (extraMonitor) extraMonitor(0.0, 0, energies());
    }
    if (!output.decomposed()) loop.extraArrays = [&]() { return solidArrays(scene, bodyName); };
    loop.afterStep = [&](Real t, long s, Real dt) {
        step = s;
        output.gather();  // decomposed: the whole set into 'seen' on rank 0
        if (monitors)
        {
            if constexpr (!ownEnergies) viscousWork.afterStep(seen, dt);
            functions.execute({t, s, dt});
            if (extraMonitor) extraMonitor(t, s, energies());
        }
        if (s % settings.reorderInterval == 0) scene.sortByCell();
        else scene.migrate();  // decomposed: particles that left their process's cells
    };
    loop.afterWrite = [&](Real t) {
        functions.executeAtWrite({t, loop.step(), loop.lastDeltaT()},
                                 static_cast<long>(writer.written().size()) - 1);
    };
    if (stop) loop.stopRequested = stop;
    // Decomposed: a collective call (the stress and body labels gathered; rank 0 writes).
    loop.saveState = [&] {
        auto state = output.decomposed() ? output.wholeStateOf(scene.saveState())
                                         : scene.saveState();
        if constexpr (!ownEnergies) state["viscousWork"] = viscousWork.state();
        if (saveState) state.merge(saveState());
        return state;
    };
    loop.restoreState = [&](const io::CheckpointState& c) {
        scene.restoreState(c);
        if constexpr (!ownEnergies) viscousWork.restore(c.get("viscousWork", 4));
        if (restoreState) restoreState(c);
    };
    loop.run();
    output.gather();  // decomposed: the final state for the application's summary on rank 0
    functions.end({loop.time(), loop.step(), loop.lastDeltaT()});
    std::printf("Wrote %zu time(s) to %s.pvd\n", writer.written().size(),
                (files.dir() / writer.name()).string().c_str());
}

} // namespace sph::setups
