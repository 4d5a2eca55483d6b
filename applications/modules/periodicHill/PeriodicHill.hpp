// runPeriodicHill<Model>: the whole of periodicHillSPH once its Model is fixed: read the case,
// lay the fluid and the curved boundary-particle walls, drive the flow to its bulk velocity with
// the controlled body force, sample profiles and the lower wall at every write time, and stop
// at steady state (or endTime).
//
// Case files read: system/controlDict, system/sphSchemes (FluidRunSettings, each term's entries),
// constant/transportProperties (rho0, and nu unless Re is given), constant/equationOfState,
// constant/periodicHillProperties (PeriodicHill, the controller, steadyState, sampling).
// Written: VTK/*.vtp + .pvd, postProcessing/fluidMonitor.csv, postProcessing/bulkVelocity.csv
// (the force history), postProcessing/sample/<time>/ (PeriodicHillSampler).
#pragma once

#include "sph/control/BulkVelocityController.hpp"
#include "sph/control/SteadyState.hpp"
#include "sph/functionObjects/FluidMonitor.hpp"
#include "sph/functionObjects/PeriodicHillSampler.hpp"
#include "sph/io/CsvWriter.hpp"
#include "sph/scene/Application.hpp"
#include "sph/scene/FluidScene.hpp"
#include "sph/terms/TransportVelocity.hpp"
#include "sph/setups/FluidRunSettings.hpp"
#include "sph/setups/PeriodicHill.hpp"

#include <cstdio>
#include <iostream>

namespace sph::setups
{

// The sub-dictionaries of constant/periodicHillProperties that steer the run.
struct PeriodicHillRunSettings
{
    Real controllerTimeScale = 0;
    std::optional<control::SteadyStateCriterion> steady;
    functionObjects::HillSamplingSettings sampling;
    long monitorInterval = 20;

    static PeriodicHillRunSettings read(const io::Dictionary& d, const PeriodicHillParameters& p)
    {
        PeriodicHillRunSettings s;
        const Real flowTime = p.hillHeight / p.bulkVelocity;
        s.controllerTimeScale = 2 * flowTime;
        if (d.found("controller"))
        {
            const auto& c = d.subDict("controller");
            c.allowKeys({"timeScale"});
            if (c.found("timeScale")) s.controllerTimeScale = c.getPositive("timeScale");
        }
        control::SteadyStateCriterion crit;
        crit.window = p.length() / p.bulkVelocity;
        bool steadyOn = true;
        if (d.found("steadyState"))
        {
            if (!d.isDict("steadyState"))
            {
                d.getWord("steadyState", {"off"});  // anything else than a dictionary or 'off'
                steadyOn = false;
            }
            else
            {
                const auto& c = d.subDict("steadyState");
                c.allowKeys({"window", "bulkTolerance", "forceTolerance", "energyTolerance"});
                if (c.found("window")) crit.window = c.getPositive("window");
                if (c.found("bulkTolerance")) crit.bulkTolerance = c.getInRange("bulkTolerance", 1e-6, 0.5);
                if (c.found("forceTolerance"))
                    crit.forceTolerance = c.getInRange("forceTolerance", 1e-6, 0.5);
                if (c.found("energyTolerance"))
                    crit.energyTolerance = c.getInRange("energyTolerance", 1e-6, 0.5);
            }
        }
        if (steadyOn) s.steady = crit;
        if (d.found("sampling"))
        {
            const auto& c = d.subDict("sampling");
            c.allowKeys({"profilePoints", "wallStations", "wallDistance"});
            if (c.found("profilePoints"))
                s.sampling.profilePoints = static_cast<int>(c.getInRange("profilePoints", 3, 10000));
            if (c.found("wallStations"))
                s.sampling.wallStations = static_cast<int>(c.getInRange("wallStations", 10, 100000));
            if (c.found("wallDistance")) s.sampling.wallDistance = c.getInRange("wallDistance", 0.1, 5.0);
        }
        return s;
    }
};

template <class Model>
int runPeriodicHill(int argc, char** argv, const std::string& program, const std::string& description)
{
    return runApplication(argc, argv, program, description, [&](const io::ArgList& args) {
        io::CaseFiles files(args.caseDir());
        auto settings = FluidRunSettings::read<Model>(files, program, /*nuElsewhere*/ true, &args);
        const auto& hillDict = files.dict("constant/periodicHillProperties");
        const auto hill = PeriodicHillParameters::read(hillDict, settings.hOverDx);
        const auto run = PeriodicHillRunSettings::read(hillDict, hill);
        auto& fluid = settings.fluid;
        const auto& transport = files.dict("constant/transportProperties");
        if (hill.reynolds)
        {
            if (transport.found("nu"))
                transport.fatal("nu", "give either nu here or Re in constant/periodicHillProperties, "
                                      "not both");
            fluid.nu = hill.bulkVelocity * hill.hillHeight / *hill.reynolds;
        }
        else if (fluid.nu == 0)
            transport.fatal("nu", "missing: give nu [m^2/s] here, or Re = U_b h / nu in "
                                  "constant/periodicHillProperties");
        const Real Re = hill.bulkVelocity * hill.hillHeight / fluid.nu;
        if (Re > 200)
            hillDict.fatal(hill.reynolds ? "Re" : "bulkVelocity",
                           "Re_h = " + str(Re) + ": the 2D laminar periodic hill is steady only up to "
                           "about Re_h = 100-200 (it sheds vortices above); this application "
                           "solves laminar flow, Re_h <= 200");

        const Real dx = hill.dx, h = settings.hOverDx * dx;
        // The fastest flow is over the crest: 1.38 U_b in the OpenFOAM reference at Re_h = 100
        // (validation/periodicHill/reference/openfoam), 1.5 U_b for a plane channel.
        const Real uRef = 1.5 * hill.bulkVelocity;
        const Real mach = uRef / fluid.c0;
        const auto& eosDict = files.dict("constant/equationOfState");
        if (mach >= 1.0)
            eosDict.fatal("c0", "c0 = " + str(fluid.c0) + " is below the peak speed 1.5 U_b = " +
                                    str(uRef) + ": the weakly-compressible model needs "
                                    "Mach <= 0.1");

        // First guess of the force: plane Poiseuille flow through the crest gap.
        const Real crestGap = hill.top() - hill.hill.height(0.0);
        const Real force0 = 12 * fluid.nu * hill.bulkVelocity / (crestGap * crestGap);
        const typename Model::Kernel kernel(h);
        terms::TermContext<2> ctx;
        ctx.h = h;
        ctx.dx = dx;
        ctx.rho0 = fluid.rho0;
        ctx.nu = fluid.nu;
        ctx.c0 = fluid.c0;
        ctx.bodyForce = Vec<2>(force0, 0.0);
        ctx.kernelAtSpacing = kernel.value(dx);
        ctx.schemes = settings.schemes;

        FluidScene<Model> scene(hill.particles(fluid.rho0), hill.domain(), kernel, fluid.tait(),
                                Model::Terms::fromCase(ctx), hill.walls());
        scene.allowWallSuction(true);
        scene.sortByCell();
        std::size_t nFluid = 0;
        Real fluidArea = 0;
        for (std::size_t i = 0; i < scene.particles().realCount(); ++i)
            if (scene.particles().type[i] == static_cast<int>(ParticleType::Fluid))
            {
                ++nFluid;
                fluidArea += scene.particles().m[i] / fluid.rho0;
            }

        TimeStepLimits limits{h, fluid.c0, fluid.nu, 0.0};
        std::printf("Model   : kernel %s, terms (%s), walls %s, integrator %s\n",
                    Model::Kernel::name, Model::Terms::names().c_str(), Model::Boundary::name,
                    integratorName<typename Model::Integrator>().c_str());
        std::printf("Hills   : h %g m, period 9h, top wall 3.035h, dx = h/%d, h_sph = %g dx; "
                    "%zu fluid + %zu boundary particles (%d wall layers); fluid area %.6g h^2\n",
                    hill.hillHeight, hill.resolution, settings.hOverDx, nFluid,
                    scene.particles().realCount() - nFluid, hill.wallLayers,
                    fluidArea / (hill.hillHeight * hill.hillHeight));
        std::printf("Flow    : U_b %g m/s, nu %g m^2/s, Re_h = %g, Mach 1.5 U_b / c0 = %g, p0 = %g Pa; "
                    "started %s\n",
                    hill.bulkVelocity, fluid.nu, Re, mach, fluid.p0,
                    hill.startFromPoiseuille ? "from local Poiseuille profiles" : "at rest");
        logTransportVelocity(scene, fluid);
        std::printf("Driving : body force by a PI controller, timeScale %g s, first guess %g m/s^2%s\n",
                    run.controllerTimeScale, force0,
                    hill.hill.flat() ? " (lowerWall flat: the exact steady force of the plane channel)" : "");
        if (run.steady)
            std::printf("Steady  : stop when over %g s the bulk velocity stays within %g%% of "
                        "U_b and force and kinetic energy vary by < %g%% and < %g%%\n",
                        run.steady->window, 100 * run.steady->bulkTolerance,
                        100 * run.steady->forceTolerance, 100 * run.steady->energyTolerance);
        std::printf("deltaT  : acoustic %g s, viscous %g s; safety factor %g\n",
                    limits.acoustic(uRef), limits.viscous(), settings.control.safetyFactor);
        if (mach > 0.1)
            std::printf("Warning : Mach %g > 0.1: raise c0 in constant/equationOfState\n", mach);

        // The controller measures the bulk velocity as the flow-rate-equivalent volume average
        // (as meanVelocityForce does): every section carries the same Q, so
        // sum_i V_i u_i = Q L and U_crest = sum_i V_i u_i / (L crestGap). Exact at steady state,
        // cheap, and free of the sampling noise of a single section.
        control::BulkVelocityController controller(hill.bulkVelocity, run.controllerTimeScale, force0);
        const auto volumeAverageBulk = [&] {
            const auto& ps = scene.particles();
            Real sum = 0;
            for (std::size_t i = 0; i < ps.realCount(); ++i)
                if (ps.type[i] == static_cast<int>(ParticleType::Fluid))
                    sum += ps.m[i] / ps.rho[i] * ps.v[i][0];
            return sum / (hill.length() * crestGap);
        };
        functionObjects::PeriodicHillSampler<typename Model::Kernel> sampler(
            files.dir(), hill.hill, hill.bulkVelocity, fluid.nu, dx, run.sampling);
        io::CsvWriter history(files.dir() / "postProcessing" / "bulkVelocity.csv",
                              {"time", "step", "force", "bulkVolumeAverage", "bulkCrest",
                               "kineticEnergy", "fluidMass", "rhoMin", "rhoMax",
                               "particlesBehindWalls"},
                              settings.resumeAfter());
        std::optional<control::SteadyState> steady;
        if (run.steady) steady.emplace(*run.steady, hill.bulkVelocity);
        std::string steadyReason;
        long step = 0;
        Real lastSampled = -1;

        Real previousTime = 0;
        const auto afterStep = [&](Real t) {
            ++step;
            const Real dt = t - previousTime;
            previousTime = t;
            const Real bulk = volumeAverageBulk();  // also the monitor's, below
            const Real force = controller.update(bulk, dt);
            scene.terms().template get<terms::BodyForce<2>>().setForce(Vec<2>(force, 0.0));
            if (step % run.monitorInterval != 0) return;
            const auto& ps = scene.particles();
            const functionObjects::SphInterpolation<2, typename Model::Kernel> probe(ps, scene.domain(),
                                                                                   scene.kernel());
            const Real crest = sampler.crestBulkVelocity(probe);
            const auto summary = functionObjects::FluidSummary<2>::of(ps);
            std::size_t behind = 0;
            for (std::size_t i = 0; i < ps.realCount(); ++i)
                behind += ps.type[i] == static_cast<int>(ParticleType::Fluid) &&
                          scene.boundary().crossed(ps.x[i]);
            history.row({t, double(step), force, bulk, crest, summary.kineticEnergy,
                         summary.mass, summary.rhoMin, summary.rhoMax, double(behind)});
            // The bulk-velocity condition uses the flow-rate measure the controller holds; the
            // crest section's interpolated value reads 0.5-1.5% low at h/10 (the Shepard sum next
            // to the walls) and is written for comparison only.
            if (steady) steadyReason = steady->sample(t, bulk, force, summary.kineticEnergy);
        };
        const auto sample = [&](Real t) {
            const functionObjects::SphInterpolation<2, typename Model::Kernel> probe(
                scene.particles(), scene.domain(), scene.kernel());
            const auto s = sampler.write(probe, t);
            lastSampled = t;
            std::printf("Sampled : time %g: lower-wall separation x/h = %s, reattachment x/h = %s, "
                        "crest bulk velocity %.5g U_b\n",
                        t, s.separation ? str(*s.separation).c_str() : "none",
                        s.reattachment ? str(*s.reattachment).c_str() : "none",
                        sampler.crestBulkVelocity(probe) / hill.bulkVelocity);
        };
        // A checkpoint carries the controller, the steady-state window and this run's counters,
        // so that a restart continues bit for bit.
        const auto saveState = [&] {
            io::StateMap m{{"controller", {controller.integral(), controller.force()}},
                           {"hillCounters", {double(step), previousTime, lastSampled}}};
            if (steady)
            {
                const auto w = steady->save();
                m["steadyTime"] = w[0];
                m["steadyBulk"] = w[1];
                m["steadyForce"] = w[2];
                m["steadyEnergy"] = w[3];
            }
            return m;
        };
        const auto restoreState = [&](const io::CheckpointState& c) {
            const auto& ctl = c.get("controller", 2);
            controller.restore(ctl[0], ctl[1]);
            scene.terms().template get<terms::BodyForce<2>>().setForce(Vec<2>(ctl[1], 0.0));
            const auto& counters = c.get("hillCounters", 3);
            step = static_cast<long>(counters[0]);
            previousTime = counters[1];
            lastSampled = counters[2];
            if (steady && c.has("steadyTime"))
                steady->restore(c.get("steadyTime"), c.get("steadyBulk"), c.get("steadyForce"),
                                c.get("steadyEnergy"));
        };
        runFluidScene<Model>(scene, settings, files, limits, afterStep,
                             [&] { return steadyReason; }, sample, saveState, restoreState);
        if (previousTime != lastSampled) sample(previousTime);
    });
}

} // namespace sph::setups
