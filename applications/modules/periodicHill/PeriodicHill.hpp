// modules::PeriodicHill<Model>: the solver module of periodicHillSPH. Its stages
// (setups/SolverModule):
//   read the case   system/controlDict, system/sphSchemes (FluidRunSettings, each term's
//                   entries), constant/transportProperties (rho0, and nu unless Re is given),
//                   constant/equationOfState, constant/periodicHillProperties
//                   (PeriodicHillParameters, the controller, steadyState, sampling); Re_h and
//                   the Mach number checked;
//   setUp           the fluid and the curved boundary-particle walls, the terms, the log;
//   run             the time loop, driving the flow to its bulk velocity with the controlled body
//                   force, sampling profiles and the lower wall at every write time and the
//                   final state (the function object hillSample, default entry 'sample'),
//                   stopping at steady state (or endTime);
//   postProcess     nothing more.
// Written: VTK/*.vtp + .pvd, postProcessing/fluidMonitor.csv, postProcessing/bulkVelocity.csv
// (the force history), postProcessing/sample/<time>/ (PeriodicHillSampler).
// With -parallel (setups/DecomposableModule.hpp) the case's system/decomposeParDict is read with
// the rest and setUp distributes the set (Scene::distributeOver); after every step the whole set
// is gathered on rank 0 in the serial run's order, and rank 0 measures the bulk velocity (sent
// to all: every process's controller gives the same force), writes bulkVelocity.csv and decides
// steady state (its reason sent to all), each sum made over the serial array as serially.
#pragma once

#include "modules/periodicHill/BulkVelocityController.hpp"
#include "modules/periodicHill/PeriodicHillParameters.hpp"
#include "modules/periodicHill/PeriodicHillSampler.hpp"
#include "modules/periodicHill/SteadyState.hpp"
#include "sph/functionObjects/FluidMonitor.hpp"
#include "sph/functionObjects/SphInterpolation.hpp"
#include "sph/io/ArgList.hpp"
#include "sph/io/CaseFiles.hpp"
#include "sph/io/CsvWriter.hpp"
#include "sph/parallel/Communicator.hpp"
#include "sph/parallel/Decomposition.hpp"
#include "sph/scene/FluidScene.hpp"
#include "sph/setups/DecomposableModule.hpp"
#include "sph/setups/FluidRunSettings.hpp"
#include "sph/setups/SceneSetUp.hpp"
#include "sph/terms/BodyForce.hpp"

#include <cstdio>
#include <memory>
#include <optional>
#include <string>

namespace sph::modules
{

// The sub-dictionaries of constant/periodicHillProperties that steer the run.
struct PeriodicHillRunSettings
{
    Real controllerTimeScale = 0;
    std::optional<SteadyStateCriterion> steady;
    HillSamplingSettings sampling;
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
        SteadyStateCriterion crit;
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
class PeriodicHill
{
    using Kernel = typename Model::Kernel;
    using Probe = functionObjects::SphInterpolation<2, Kernel>;

public:
    PeriodicHill(io::CaseFiles& files, const std::string& program, const io::ArgList& args)
        : files_(files),
          settings_(setups::FluidRunSettings::read<Model>(files, program, /*nuElsewhere*/ true,
                                                          &args))
    {
        const auto& hillDict = files.dict("constant/periodicHillProperties");
        hill_ = PeriodicHillParameters::read(hillDict, settings_.hOverDx);
        run_ = PeriodicHillRunSettings::read(hillDict, hill_);
        auto& fluid = settings_.fluid;
        const auto& transport = files.dict("constant/transportProperties");
        if (hill_.reynolds)
        {
            if (transport.found("nu"))
                transport.fatal("nu", "give either nu here or Re in constant/periodicHillProperties, "
                                      "not both");
            fluid.nu = hill_.bulkVelocity * hill_.hillHeight / *hill_.reynolds;
        }
        else if (fluid.nu == 0)
            transport.fatal("nu", "missing: give nu [m^2/s] here, or Re = U_b h / nu in "
                                  "constant/periodicHillProperties");
        reynolds_ = hill_.bulkVelocity * hill_.hillHeight / fluid.nu;
        if (reynolds_ > 200)
            hillDict.fatal(hill_.reynolds ? "Re" : "bulkVelocity",
                           "Re_h = " + str(reynolds_) + ": the 2D laminar periodic hill is steady "
                           "only up to about Re_h = 100-200 (it sheds vortices above); this "
                           "application solves laminar flow, Re_h <= 200");

        dx_ = hill_.dx;
        h_ = settings_.hOverDx * dx_;
        // The fastest flow is over the crest: 1.38 U_b in the OpenFOAM reference at Re_h = 100
        // (validation/periodicHill/reference/openfoam), 1.5 U_b for a plane channel.
        uRef_ = 1.5 * hill_.bulkVelocity;
        mach_ = setups::checkedMach(files.dict("constant/equationOfState"), fluid.c0, uRef_,
                                    "the peak speed 1.5 U_b = " + str(uRef_));
        if (args.parallel())
            decomposition_ = setups::readDecomposition(files, Model::dim);
    }

    void setUp()
    {
        const auto& fluid = settings_.fluid;
        // First guess of the force: plane Poiseuille flow through the crest gap.
        crestGap_ = hill_.top() - hill_.hill.height(0.0);
        force0_ = 12 * fluid.nu * hill_.bulkVelocity / (crestGap_ * crestGap_);
        const Kernel kernel(h_);
        const auto ctx = setups::fluidTermContext(settings_, h_, dx_, Vec<2>(force0_, 0.0),
                                                  kernel.value(dx_));
        scene_.emplace(hill_.particles(fluid.rho0), hill_.domain(), kernel, fluid.tait(),
                       Model::Terms::fromCase(ctx), hill_.walls());
        auto& scene = *scene_;
        scene.allowWallSuction(true);
        if (!decomposition_) scene.sortByCell();
        std::size_t nFluid = 0;
        Real fluidArea = 0;
        for (std::size_t i = 0; i < scene.particles().realCount(); ++i)
            if (scene.particles().type[i] == static_cast<int>(ParticleType::Fluid))
            {
                ++nFluid;
                fluidArea += scene.particles().m[i] / fluid.rho0;
            }

        limits_ = setups::timeStepLimits(h_, fluid.c0, fluid.nu, 0.0, scene.terms());
        setups::logModel<Model>(scene.terms(), settings_.timeIntegration);
        std::printf("Hills   : h %g m, period 9h, top wall 3.035h, dx = h/%d, h_sph = %g dx; "
                    "%zu fluid + %zu boundary particles (%d wall layers); fluid area %.6g h^2\n",
                    hill_.hillHeight, hill_.resolution, settings_.hOverDx, nFluid,
                    scene.particles().realCount() - nFluid, hill_.wallLayers,
                    fluidArea / (hill_.hillHeight * hill_.hillHeight));
        std::printf("Flow    : U_b %g m/s, nu %g m^2/s, Re_h = %g, Mach 1.5 U_b / c0 = %g, "
                    "p0 = %g Pa; started %s\n",
                    hill_.bulkVelocity, fluid.nu, reynolds_, mach_, fluid.p0,
                    hill_.startFromPoiseuille ? "from local Poiseuille profiles" : "at rest");
        setups::logTransportVelocity(scene, fluid);
        std::printf("Driving : body force by a PI controller, timeScale %g s, first guess %g "
                    "m/s^2%s\n",
                    run_.controllerTimeScale, force0_,
                    hill_.hill.flat() ? " (lowerWall flat: the exact steady force of the plane "
                                        "channel)"
                                      : "");
        if (run_.steady)
            std::printf("Steady  : stop when over %g s the bulk velocity stays within %g%% of "
                        "U_b and force and kinetic energy vary by < %g%% and < %g%%\n",
                        run_.steady->window, 100 * run_.steady->bulkTolerance,
                        100 * run_.steady->forceTolerance, 100 * run_.steady->energyTolerance);
        std::printf("deltaT  : at 1.5 U_b with c0: acoustic %g s, viscous %g s, artificial "
                    "viscosity %g s; safety factor %g (each step from the particles' |v|, c, "
                    "|a|)\n",
                    limits_.acoustic(uRef_), limits_.viscous(),
                    limits_.artificialViscosity(uRef_), settings_.control.safetyFactor);
        setups::warnIfMachAbove01(mach_);
        if (decomposition_)
            setups::distributeScene(scene, distribution_.emplace(parallel::Communicator::world(),
                                                                 *decomposition_));
    }

    void run()
    {
        controller_.emplace(hill_.bulkVelocity, run_.controllerTimeScale, force0_);
        sampler_.emplace(hill_.hill, hill_.bulkVelocity, settings_.fluid.nu, dx_, run_.sampling);
        if (measures())
            history_.emplace(files_.dir() / "postProcessing" / "bulkVelocity.csv",
                             std::vector<std::string>{"time", "step", "force", "bulkVolumeAverage",
                                                      "bulkCrest", "kineticEnergy", "fluidMass",
                                                      "rhoMin", "rhoMax", "particlesBehindWalls"},
                             settings_.resumeAfter());
        if (run_.steady)
        {
            steady_.emplace(*run_.steady, hill_.bulkVelocity);
            settings_.mayStopAt = "steady state";
        }
        using Scene = FluidScene<Model>;
        using View = functionObjects::SceneViewOf<Scene>;
        const auto addMonitors = [this](functionObjects::FunctionObjectTableOf<Scene>& table) {
            table.add("hillSample", HillSample<View>::keys(),
                      [this](const functionObjects::FunctionObjectContext& c, const View& view) {
                          return std::make_unique<HillSample<View>>(c, view, *sampler_);
                      });
            table.addDefault("sample", "hillSample");
        };
        setups::runFluidScene<Model>(
            *scene_, settings_, files_, limits_, [this](Real t) { afterStep(t); },
            [this] { return steadyReason_; }, {}, [this] { return saveState(); },
            [this](const io::CheckpointState& c) { restoreState(c); }, addMonitors);
    }

    void postProcess() {}

private:
    // The controller measures the bulk velocity as the flow-rate-equivalent volume average
    // (as meanVelocityForce does): every section carries the same Q, so
    // sum_i V_i u_i = Q L and U_crest = sum_i V_i u_i / (L crestGap). Exact at steady state,
    // cheap, and free of the sampling noise of a single section.
    Real volumeAverageBulk(const ParticleSet<2>& ps) const
    {
        Real sum = 0;
        for (std::size_t i = 0; i < ps.realCount(); ++i)
            if (ps.type[i] == static_cast<int>(ParticleType::Fluid))
                sum += ps.m[i] / ps.rho[i] * ps.v[i][0];
        return sum / (hill_.length() * crestGap_);
    }

    // This process measures the flow: a serial run, or rank 0 of a decomposed one.
    bool measures() const { return !distribution_ || distribution_->communicator().master(); }

    // After every step: the controller's force; every monitorInterval steps a row of
    // bulkVelocity.csv and the steady-state test. Decomposed: measured on rank 0 from the whole
    // set gathered in the serial order; the bulk velocity and the steady-state answer sent to
    // every process.
    void afterStep(Real t)
    {
        auto& scene = *scene_;
        ++step_;
        const Real dt = t - previousTime_;
        previousTime_ = t;
        if (distribution_) whole_ = distribution_->gather(scene.particles());
        const ParticleSet<2>& ps = distribution_ ? whole_ : scene.particles();
        std::vector<double> measured{measures() ? volumeAverageBulk(ps) : 0.0};
        if (distribution_) distribution_->communicator().broadcast(measured);
        const Real bulk = measured[0];  // also the monitor's, below
        const Real force = controller_->update(bulk, dt);
        scene.terms().template get<terms::BodyForce<2>>().setForce(Vec<2>(force, 0.0));
        if (step_ % run_.monitorInterval != 0) return;
        if (measures()) monitor(t, bulk, force, ps);
        if (distribution_) steadyReason_ = distribution_->communicator().broadcast(steadyReason_);
    }

    // A row of bulkVelocity.csv and the steady-state test, from the whole set 'ps'.
    void monitor(Real t, Real bulk, Real force, const ParticleSet<2>& ps)
    {
        auto& scene = *scene_;
        const Probe probe(ps, scene.domain(), scene.kernel());
        const Real crest = sampler_->crestBulkVelocity(probe);
        const auto summary = functionObjects::FluidSummary<2>::of(ps);
        std::size_t behind = 0;
        for (std::size_t i = 0; i < ps.realCount(); ++i)
            behind += ps.type[i] == static_cast<int>(ParticleType::Fluid) &&
                      scene.boundary().crossed(ps.x[i]);
        history_->row({t, double(step_), force, bulk, crest, summary.kineticEnergy, summary.mass,
                       summary.rhoMin, summary.rhoMax, double(behind)});
        // The bulk-velocity condition uses the flow-rate measure the controller holds; the
        // crest section's interpolated value reads 0.5-1.5% low at h/10 (the Shepard sum next
        // to the walls) and is written for comparison only.
        if (steady_) steadyReason_ = steady_->sample(t, bulk, force, summary.kineticEnergy);
    }

    // A checkpoint carries the controller, the steady-state window and this run's counters,
    // so that a restart continues bit for bit.
    io::StateMap saveState() const
    {
        io::StateMap m{{"controller", {controller_->integral(), controller_->force()}},
                       {"hillCounters", {double(step_), previousTime_}}};
        if (steady_)
        {
            const auto w = steady_->save();
            m["steadyTime"] = w[0];
            m["steadyBulk"] = w[1];
            m["steadyForce"] = w[2];
            m["steadyEnergy"] = w[3];
        }
        return m;
    }

    void restoreState(const io::CheckpointState& c)
    {
        const auto& ctl = c.get("controller", 2);
        controller_->restore(ctl[0], ctl[1]);
        scene_->terms().template get<terms::BodyForce<2>>().setForce(Vec<2>(ctl[1], 0.0));
        const auto& counters = c.get("hillCounters", 2);
        step_ = static_cast<long>(counters[0]);
        previousTime_ = counters[1];
        if (steady_ && c.has("steadyTime"))
            steady_->restore(c.get("steadyTime"), c.get("steadyBulk"), c.get("steadyForce"),
                             c.get("steadyEnergy"));
    }

    io::CaseFiles& files_;
    setups::FluidRunSettings settings_;
    PeriodicHillParameters hill_;
    PeriodicHillRunSettings run_;
    Real reynolds_ = 0, dx_ = 0, h_ = 0;
    Real uRef_ = 0, mach_ = 0;       // the peak speed 1.5 U_b and its Mach number
    Real crestGap_ = 0, force0_ = 0; // the crest section's height, the first guess of the force
    std::optional<FluidScene<Model>> scene_;
    TimeStepLimits limits_;
    std::optional<parallel::Decomposition> decomposition_;  // -parallel only
    std::optional<typename FluidScene<Model>::Distribution> distribution_;
    ParticleSet<2> whole_;  // -parallel, rank 0: the whole set after the step

    // The run's controller, monitors and counters (in every checkpoint).
    std::optional<BulkVelocityController> controller_;
    std::optional<PeriodicHillSampler<Kernel>> sampler_;
    std::optional<io::CsvWriter> history_;
    std::optional<SteadyState> steady_;
    std::string steadyReason_;
    long step_ = 0;
    Real previousTime_ = 0;
};

} // namespace sph::modules
