// modules::Solid<Model>: the solver module of solidSPH, elastic bodies whose particles come from
// constant/geometryDict (lib/sph/geometry). Its stages (setups/SolverModule):
//   read the case   system/controlDict, system/sphSchemes (SolidRunSettings and each term's own
//                   entries), constant/solidProperties (rho0 E nu, as ringCollisionSPH's),
//                   constant/geometryDict: its dimensions, solid regions only (no fluid, no
//                   wall: the elastic solid has no wall treatment), at least one that moves,
//                   each initial speed below c0; 'fixed yes;' regions (the clamp, SolidFixed)
//                   exactly when wallModel is fixedParticles;
//   setUp           the particles of the geometry at rho0, unstressed, mass rho0 dx^Dim (rho0
//                   times its share of its ring with 'lattice concentric'), each solid region
//                   one body; the terms; the log; with -dryRun the particles are written
//                   (<case>/sphParticles/) and the run ends there;
//   run             the time loop with .vtp/.pvd output (U, p, rho, stress components, von
//                   Mises, 'body' = region index), the function objects: solidEnergy every step
//                   (postProcessing/solidEnergy.csv: energies, momentum, angular momentum) and
//                   the type solidBodies (BodyMonitor, default entry 'bodies' every 10 steps:
//                   each body's centre, velocity, clusters at 1.5 dx, the smallest gap); the
//                   summary's own samples every 10 steps;
//   postProcess     the summary logged and written to postProcessing/solidSummary.csv:
//   momentumError          max over every step of |P(t) - P(0)| / sum_i m_i |v_i(0)|, P the
//                          total linear momentum (the pair terms are antisymmetric: round-off;
//                          a clamp takes momentum, so with fixed particles it is not a check)
//   energyBalanceError     max over every step of |E + W_AV - E0| / E0 (solidEnergy's balance)
//   energyLoss             1 - E(end) / E0
//   maxClustersB, minLargestB   worst integrity of body B over the sampled steps
//   contactStart, contactEnd    first and last sampled time two bodies interact (gap < 2h; -1:
//                               never)
//   finalUxB ... (UyB, UzB)     each body's centre-of-mass velocity at the end
// system/sphSchemes' 'solidFormulation totalLagrangian;' runs the total-Lagrangian solid
// (solid/TotalLagrangianScene.hpp; entries: solid/TotalLagrangianCase.hpp) instead of the seed's
// updated-Lagrangian one: in 2D, for a single free body (with any 'fixed' clamp regions or
// fixedPart): it has no contact between bodies, so two or more free bodies are refused.
// With -parallel (setups/DecomposableModule.hpp) the case's system/decomposeParDict is read
// with the rest, setUp distributes the sorted set over the processes, and the monitors and the
// summary run on rank 0 on the whole set gathered after every step (setups::monitoredScene);
// -dryRun is a serial run's.
// SolidInDimension<ModelOf> holds Solid<ModelOf<2>> or Solid<ModelOf<3>> with the case's walls,
// as the geometryDict's 'dimensions' and sphSchemes' 'wallModel' ask: one binary runs all four.
#pragma once

#include "modules/ringCollision/BodyMonitor.hpp"
#include "sph/boundary/WallChoice.hpp"
#include "sph/core/FatalError.hpp"
#include "sph/core/Format.hpp"
#include "sph/geometry/GeometryDict.hpp"
#include "sph/io/ArgList.hpp"
#include "sph/io/CaseFiles.hpp"
#include "sph/io/VtpWriter.hpp"
#include "sph/scene/SolidScene.hpp"
#include "sph/setups/DecomposableModule.hpp"
#include "sph/setups/SceneSetUp.hpp"
#include "sph/setups/SolidRunSettings.hpp"
#include "sph/solid/TotalLagrangianCase.hpp"
#include "sph/solid/TotalLagrangianScene.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <optional>
#include <string>
#include <type_traits>
#include <utility>
#include <variant>
#include <vector>

namespace sph::modules
{

template <class Model>
class Solid
{
public:
    static constexpr int Dim = Model::dim;

    Solid(io::CaseFiles& files, const std::string& program, const io::ArgList& args,
          geometry::GeometryDict geometry)
        : files_(files), geometry_(std::move(geometry)), dryRun_(args.dryRun()),
          settings_(setups::SolidRunSettings::read<Model>(files, program, &args))
    {
        if (dryRun_ && args.parallel())
            throw FatalError("-dryRun writes the particles from one process: run it without "
                             "-parallel (and mpirun)");
        checkRegions();
        checkFormulation();
        dx_ = geometry_.dx();
        h_ = settings_.hOverDx * dx_;
        if (args.parallel() && totalLagrangian_)
            settings_.schemes->fatal("solidFormulation",
                                     "the total-Lagrangian solid does not run decomposed "
                                     "(-parallel) yet: run it serially, or use 'solidFormulation "
                                     "updatedLagrangian;'");
        if (args.parallel())
        {
            decomposition_ = setups::readDecomposition(files, Dim);
            writes_ = parallel::Communicator::world().master();
        }
    }

    void setUp()
    {
        const auto& mat = settings_.material;
        // The geometry's densities: solids at rho0 (the Tait law is not used for them).
        const eos::Tait atRest(mat.rho0, mat.c0(), 7.0, 0.0);
        const auto generated = geometry_.template generate<Dim>();
        auto particles = geometry::toParticleSet(generated, atRest);
        std::printf("Particles (constant/geometryDict):\n%s",
                    geometry::regionSummary(generated).c_str());
        if (dryRun_)
        {
            const auto vtp = geometry::writeParticles(files_.dir(), files_.name(), generated,
                                                      particles);
            std::printf("-dryRun: wrote %s; no time step taken\n", vtp.string().c_str());
            return;
        }
        nBodies_ = int(generated.regionNames.size());
        bodyNames_ = generated.regionNames;
        for (std::size_t i = 0; i < particles.realCount(); ++i)
        {
            speed_ = std::max(speed_, particles.v[i].norm());
            momentumScale_ += particles.m[i] * particles.v[i].norm();
        }
        const typename Model::Kernel kernel(h_);
        if (totalLagrangian_)
        {
            setUpTotalLagrangian(std::move(particles), generated, kernel);
            return;
        }
        scene_.emplace(std::move(particles), generated.region, boundingBox(generated.x), kernel,
                       mat.eos(), Model::Terms::fromCase(settings_.termContext(dx_, kernel)),
                       typename Model::Boundary());
        auto& scene = *scene_;
        scene.sortByCell();
        limits_ = settings_.limits(h_, scene.terms());
        contact_ = kernel.support();

        setups::logModel<Model>(scene.terms());
        std::printf("Solid   : %dD, dx %g m, h = %g dx; %zu particles in %d bodies; fastest "
                    "initial speed %g m/s (%g c0)\n",
                    Dim, dx_, settings_.hOverDx, scene.particles().realCount(), nBodies_, speed_,
                    speed_ / mat.c0());
        std::printf("Material: rho0 %g, E %g, nu %g: K %g, mu %g, c0 %g m/s, longitudinal %g m/s\n",
                    mat.rho0, mat.E, mat.nu, mat.bulkModulus(), mat.shearModulus(), mat.c0(),
                    mat.longitudinalSpeed());
        std::printf("deltaT  : acoustic %g s, artificial viscosity %g s; safety factor %g\n",
                    limits_.acoustic(speed_), limits_.artificialViscosity(speed_),
                    settings_.control.safetyFactor);
        if (decomposition_) setups::distributeScene(scene, *decomposition_, distribution_);
    }

    void run()
    {
        if (dryRun_) return;
        if (tl_) runScene<solid::TotalLagrangianModel>(*tl_);
        else runScene<Model>(*scene_);
    }

    // The run tail (setups::runSolidScene) with the bodies' monitors, for either formulation.
    template <class RunModel, class Scene>
    void runScene(Scene& scene)
    {
        const Scene& seen = monitored(scene);  // -parallel: rank 0's whole
        sampler_.emplace(seen.particles(), seen.body(), nBodies_, 1.5 * dx_, contact_);
        maxClusters_.assign(nBodies_, 0);
        minLargest_.assign(nBodies_, 1);
        BodyFiles<Dim> bodyFiles("solidBodies", *sampler_, settings_);
        const auto addMonitors = [&](functionObjects::FunctionObjectTableOf<Scene>& table) {
            bodyFiles.addTo(table);
        };
        auto monitor = [&](Real t, long step, const functionObjects::SolidEnergyOf<Dim>& e) {
            if (step == 0)
            {
                E0_ = e.total();
                P0_ = e.momentum;
            }
            Eend_ = e.total();
            balanceErr_ = std::max(balanceErr_, std::abs(e.balance() - E0_) / E0_);
            if (momentumScale_ > 0)
                momentumErr_ = std::max(momentumErr_, (e.momentum - P0_).norm() / momentumScale_);
            lastStep_ = step;
            if (step % 10 != 0) return;
            const auto& sample = sampler_->at(step);
            worst(sample.bodies);
            if (sample.minGap < contact_)
            {
                if (contactStart_ < 0) contactStart_ = t;
                contactEnd_ = t;
            }
        };
        setups::runSolidScene<RunModel>(
            scene, settings_, files_, limits_, "body", monitor, {},
            [&] {
                io::StateMap state{{"solidMonitor", io::packScalars(running())}};
                for (int k = 0; k < Dim; ++k) state["solidMonitor"].push_back(P0_[k]);
                state["solidBodies"] = maxClusters_;
                state["solidBodies"].insert(state["solidBodies"].end(), minLargest_.begin(),
                                            minLargest_.end());
                bodyFiles.saveTo(state);
                return state;
            },
            [&](const io::CheckpointState& c) {
                const auto scalars = running();
                const auto values = c.get("solidMonitor", scalars.size() + Dim);
                for (std::size_t k = 0; k < scalars.size(); ++k) *scalars[k] = values[k];
                for (int k = 0; k < Dim; ++k) P0_[k] = values[scalars.size() + k];
                const auto bodies = c.get("solidBodies", 2 * nBodies_);
                maxClusters_.assign(bodies.begin(), bodies.begin() + nBodies_);
                minLargest_.assign(bodies.begin() + nBodies_, bodies.end());
            },
            addMonitors, wholeOf(scene));
    }

    // -parallel: what the monitors see on rank 0 (setups::monitoredScene) and rank 0's whole
    // copy; the total-Lagrangian solid does not run decomposed (refused), so it is its own.
    template <class Scene>
    const Scene& monitored(Scene& scene)
    {
        if constexpr (std::is_same_v<Scene, SolidScene<Model>>)
            return setups::monitoredScene(scene, whole_);
        else return scene;
    }
    template <class Scene>
    Scene* wholeOf(Scene&)
    {
        if constexpr (std::is_same_v<Scene, SolidScene<Model>>) return whole_ ? &*whole_ : nullptr;
        else return nullptr;
    }

    void postProcess()
    {
        if (dryRun_ || !writes_) return;  // -parallel: rank 0 sums up
        const auto& final = sampler_->at(lastStep_);
        worst(final.bodies);
        std::vector<std::pair<std::string, double>> figures{
            {"momentumError", momentumScale_ > 0 ? momentumErr_ : NAN},
            {"energyBalanceError", balanceErr_},
            {"energyLoss", 1.0 - Eend_ / E0_}};
        for (int b = 0; b < nBodies_; ++b)
        {
            figures.push_back({"maxClusters" + std::to_string(b), maxClusters_[b]});
            figures.push_back({"minLargest" + std::to_string(b), minLargest_[b]});
        }
        figures.push_back({"contactStart", contactStart_});
        figures.push_back({"contactEnd", contactEnd_});
        const char* axes[] = {"Ux", "Uy", "Uz"};
        for (int b = 0; b < nBodies_; ++b)
            for (int k = 0; k < Dim; ++k)
                figures.push_back({std::string("final") + axes[k] + std::to_string(b),
                                   final.bodies[b].velocity[k]});
        figures.push_back({"finalGap", final.minGap});
        figures.push_back({"kernelSupport", contact_});
        std::printf("\nSolid summary (postProcessing/solidSummary.csv; bodies:");
        for (int b = 0; b < nBodies_; ++b) std::printf(" %d %s", b, bodyNames_[b].c_str());
        std::printf("):\n");
        std::string text = "quantity,value\n";
        for (const auto& [name, value] : figures)
        {
            std::printf("    %-26s %.6g\n", name.c_str(), value);
            char line[96];
            std::snprintf(line, sizeof line, "%s,%.9g\n", name.c_str(), value);
            text += line;
        }
        io::VtpWriter::writeFileAtomically(files_.dir() / "postProcessing" / "solidSummary.csv",
                                           text);
    }

private:
    // 'solidFormulation totalLagrangian;': its sphSchemes entries, 2D, one free body.
    void checkFormulation()
    {
        const io::Dictionary& schemes = *settings_.schemes;
        totalLagrangian_ = solid::totalLagrangianChosen(schemes);
        if (!totalLagrangian_)
        {
            if (schemes.get<std::string>("timeIntegration") == "leapfrog")
                schemes.fatal("timeIntegration", "leapfrog steps the total-Lagrangian solid "
                                                 "(solidFormulation totalLagrangian); the "
                                                 "updated-Lagrangian solid integrates its stress "
                                                 "with predictorCorrector");
            return;
        }
        solid::checkTotalLagrangianSchemes(schemes);
        if (Dim != 2)
            schemes.fatal("solidFormulation", "the total-Lagrangian solid runs in 2D only so "
                                              "far (constant/geometryDict is 3D)");
        const io::Dictionary& regions = geometry_.dict().subDict("regions");
        std::vector<std::string> free;
        for (const auto& name : regions.keys())
        {
            const io::Dictionary& region = regions.subDict(name);
            if (!(region.found("fixed") && region.get<bool>("fixed"))) free.push_back(name);
        }
        if (free.size() > 1)
            schemes.fatal("solidFormulation",
                          "the total-Lagrangian solid has no contact between bodies, and "
                          "constant/geometryDict has " + std::to_string(free.size()) +
                              " free bodies ('" + free[0] + "', '" + free[1] + "'" +
                              (free.size() > 2 ? ", ..." : "") + "): use 'solidFormulation "
                              "updatedLagrangian;' (the default), or one free body (clamps: "
                              "'fixed yes;' regions or a fixedPart)");
    }

    void setUpTotalLagrangian(ParticleSet<Dim> particles,
                              const geometry::GeneratedParticles<Dim>& generated,
                              const typename Model::Kernel& kernel)
    {
        const auto& mat = settings_.material;
        auto terms = Model::Terms::fromCase(settings_.termContext(dx_, kernel));
        limits_ = settings_.limits(h_, terms);
        contact_ = kernel.support();
        const auto& av = terms.template get<terms::ArtificialViscosity>();
        tl_.emplace(std::move(particles), generated.region, boundingBox(generated.x), kernel, mat,
                    av.zeta1(), av.zeta2());
        std::printf("Solid   : total-Lagrangian (reference neighbours and kernel-corrected "
                    "gradient, St Venant-Kirchhoff), %zu pairs; artificial viscosity zeta1 %g "
                    "zeta2 %g; kick-drift-kick\n",
                    tl_->solid().pairCount(), av.zeta1(), av.zeta2());
        std::printf("Solid   : %dD, dx %g m, h = %g dx; %zu particles in %d bodies; fastest "
                    "initial speed %g m/s (%g c0)\n",
                    Dim, dx_, settings_.hOverDx, tl_->particles().realCount(), nBodies_, speed_,
                    speed_ / mat.c0());
        std::printf("deltaT  : acoustic %g s, artificial viscosity %g s; safety factor %g\n",
                    limits_.acoustic(speed_), limits_.artificialViscosity(speed_),
                    settings_.control.safetyFactor);
    }

    // The geometry solidSPH runs (the module's header).
    void checkRegions() const
    {
        const io::Dictionary& regions = geometry_.dict().subDict("regions");
        const std::string walls = settings_.schemes->get<std::string>("wallModel");
        bool anyFixed = false, anyFree = false;
        for (const auto& name : regions.keys())
        {
            const io::Dictionary& region = regions.subDict(name);
            const std::string type = region.get<std::string>("type");
            if (type != "solid")
                region.fatal("type", "region '" + name + "' is a " + type + ": solidSPH runs "
                                     "solid regions only (fluids and walls: fluidSPH)");
            const bool fixed = region.found("fixed") && region.get<bool>("fixed");
            const bool clamp = fixed || region.found("fixedPart");
            anyFixed = anyFixed || clamp;
            anyFree = anyFree || !fixed;
            if (clamp && walls != boundary::FixedParticles<Dim>::name)
                region.fatal(fixed ? "fixed" : "fixedPart",
                             "region '" + name + "' is or holds a clamp: system/"
                                      "sphSchemes must say 'wallModel fixedParticles;' (it says "
                                      "'" + walls + "')");
            if (region.found("modeShape"))
            {
                const io::Dictionary& mode = region.subDict("modeShape");
                const Vec<Dim> tip = mode.get<Vec<Dim>>("tipVelocity");
                if (!(tip.norm() < settings_.material.c0()))
                    mode.fatal("tipVelocity", "the tip speed " + str(tip.norm()) + " m/s of "
                                              "region '" + name + "' must be below c0 = " +
                                              str(settings_.material.c0()) + " m/s");
            }
            if (!region.found("velocity")) continue;
            const Vec<Dim> v = region.get<Vec<Dim>>("velocity");
            if (!(v.norm() < settings_.material.c0()))
                region.fatal("velocity", "the initial speed " + str(v.norm()) + " m/s of "
                                         "region '" + name + "' must be below c0 = " +
                                         str(settings_.material.c0()) + " m/s (the model is "
                                         "weakly compressible)");
        }
        if (!anyFree)
            geometry_.dict().fatal("regions", "no solid region that moves: every region is "
                                              "fixed");
        if (!anyFixed && walls == boundary::FixedParticles<Dim>::name)
            settings_.schemes->fatal("wallModel", "wallModel fixedParticles holds the solid by "
                                                  "its fixed particles, but no region of "
                                                  "constant/geometryDict is 'fixed yes;'");
    }

    // The particles' bounding box, no axis periodic (the scene's domain: informative, the cell
    // list spans the particles).
    static Domain<Dim> boundingBox(const std::vector<Vec<Dim>>& x)
    {
        Vec<Dim> lo = x[0], hi = x[0];
        for (const auto& p : x) lo = lo.cwiseMin(p), hi = hi.cwiseMax(p);
        return Domain<Dim>::box(lo, hi, {});
    }

    void worst(const std::vector<BodyStateOf<Dim>>& bodies)
    {
        for (int b = 0; b < nBodies_; ++b)
        {
            maxClusters_[b] = std::max(maxClusters_[b], Real(bodies[b].clusters));
            minLargest_[b] = std::min(minLargest_[b], bodies[b].largestShare);
        }
    }

    // The summary's running figures go into every checkpoint.
    std::vector<Real*> running()
    {
        return {&E0_, &Eend_, &balanceErr_, &momentumErr_, &contactStart_, &contactEnd_};
    }

    io::CaseFiles& files_;
    geometry::GeometryDict geometry_;
    bool dryRun_ = false;
    setups::SolidRunSettings settings_;
    Real dx_ = 0, h_ = 0, speed_ = 0, contact_ = 0;
    int nBodies_ = 0;
    std::vector<std::string> bodyNames_;
    std::optional<SolidScene<Model>> scene_;
    bool totalLagrangian_ = false;
    std::optional<solid::TotalLagrangianScene<typename Model::Kernel>> tl_;
    TimeStepLimits limits_;
    std::optional<parallel::Decomposition> decomposition_;  // -parallel only
    std::optional<typename SolidScene<Model>::Distribution> distribution_;
    std::optional<SolidScene<Model>> whole_;  // -parallel, rank 0: what the monitors see
    bool writes_ = true;                      // this process sums up (rank 0 or serial)

    std::optional<BodySamplerOf<Dim>> sampler_;
    long lastStep_ = 0;
    Real momentumScale_ = 0;  // sum m |v(0)|
    Vec<Dim> P0_ = Vec<Dim>::Zero();
    Real E0_ = 0, Eend_ = 0, balanceErr_ = 0, momentumErr_ = 0;
    Real contactStart_ = -1, contactEnd_ = -1;
    std::vector<Real> maxClusters_, minLargest_;
};

// The module solidSPH runs: Solid<M> with M = ModelOf<2> or ModelOf<3> as constant/geometryDict's
// 'dimensions' says, its walls the treatment system/sphSchemes' 'wallModel' names.
template <template <int> class ModelOf>
class SolidInDimension
{
public:
    SolidInDimension(io::CaseFiles& files, const std::string& program, const io::ArgList& args)
    {
        auto geometry = geometry::GeometryDict::read(files.dir());
        const io::Dictionary& schemes = files.dict("system/sphSchemes");
        const std::string walls = schemes.getWord(
            "wallModel", boundary::wallModelNames<typename ModelOf<2>::Boundary>());
        const auto build = [&](auto model) {
            using M = typename decltype(model)::type;
            solver_.template emplace<Solid<M>>(files, program, args, std::move(geometry));
        };
        if (geometry.dimensions() == 2) boundary::withChosenWalls<ModelOf<2>>(walls, build);
        else boundary::withChosenWalls<ModelOf<3>>(walls, build);
    }

    void setUp() { visit([](auto& s) { s.setUp(); }); }
    void run() { visit([](auto& s) { s.run(); }); }
    void postProcess() { visit([](auto& s) { s.postProcess(); }); }

private:
    template <int D, int W>
    using Chosen = Solid<boundary::WithWalls<
        ModelOf<D>, std::conditional_t<W == 0, boundary::NoWalls<D>, boundary::FixedParticles<D>>>>;

    template <class F>
    void visit(F&& f)
    {
        std::visit(
            [&](auto& s) {
                if constexpr (!std::is_same_v<std::decay_t<decltype(s)>, std::monostate>) f(s);
            },
            solver_);
    }

    std::variant<std::monostate, Chosen<2, 0>, Chosen<2, 1>, Chosen<3, 0>, Chosen<3, 1>> solver_;
};

} // namespace sph::modules
