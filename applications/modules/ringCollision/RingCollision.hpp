// modules::RingCollision<Model>: the solver module of ringCollisionSPH. Its stages
// (setups/SolverModule):
//   read the case   system/controlDict, system/sphSchemes, constant/solidProperties (rho0 E nu),
//                   constant/ringProperties (RingsParameters);
//   setUp           the two rings flying at each other, the terms, the log;
//   run             the time loop with .vtp/.pvd output (U, p, rho, stress components, von Mises,
//                   ringId), the function objects: postProcessing/solidEnergy.csv every step and
//                   postProcessing/bodies.csv (the type ringBodies, BodyMonitor: ring centres,
//                   velocities, clusters per ring at 1.5 dx, smallest gap) every 10 steps; the
//                   summary's samples every 10 steps (whatever the bodies file's schedule);
//   postProcess     the final state sampled; the summary logged and written to
//                   postProcessing/ringSummary.csv:
//   energyBalanceError         max over every step of |E + W_AV - E0| / E0, E = kinetic +
//                              elastic, W_AV the artificial viscosity's work so far
//                              (solidEnergy's balance): what neither the motion, the strain nor
//                              the viscosity holds
//   energyLoss                 1 - E(end) / E0
//   viscousLoss                W_AV(end) / E0, the part of it the artificial viscosity dissipated
//   momentumError              max |sum m v| / (M_ring v0) over the run (initially 0)
//   angularMomentumError       max |sum m x x v| / (M_ring v0 R_outer)
//   maxClusters0/1, minLargest0/1   worst integrity of each ring over the run
//   contactStart, contactEnd   first and last sampled time the rings interact (gap < 2h)
//   finalUx0, finalUx1         ring velocities at the end (rebound: signs reversed)
//   finalGap                   smallest distance between the rings at the end (capped at 2h)
// With -parallel (setups/DecomposableModule.hpp) the case's system/decomposeParDict is read
// with the rest, setUp distributes the sorted set over the processes, and the monitors and the
// summary run on rank 0 on the whole set gathered after every step (setups::monitoredScene).
#pragma once

#include "modules/ringCollision/BodyMonitor.hpp"
#include "modules/ringCollision/RingsParameters.hpp"
#include "sph/io/ArgList.hpp"
#include "sph/io/CaseFiles.hpp"
#include "sph/io/VtpWriter.hpp"
#include "sph/scene/SolidScene.hpp"
#include "sph/setups/DecomposableModule.hpp"
#include "sph/setups/SceneSetUp.hpp"
#include "sph/setups/SolidRunSettings.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace sph::modules
{

template <class Model>
class RingCollision
{
public:
    RingCollision(io::CaseFiles& files, const std::string& program, const io::ArgList& args)
        : files_(files), settings_(setups::SolidRunSettings::read<Model>(files, program, &args)),
          rings_(RingsParameters::read(files.dict("constant/ringProperties")))
    {
        // The total-Lagrangian solid (oscillatingPlateSPH) keeps every particle's reference
        // neighbours: two bodies would never meet. The rings need the updated-Lagrangian one.
        const auto& schemes = files.dict("system/sphSchemes");
        if (schemes.found("solidFormulation") &&
            schemes.getWord("solidFormulation", {"updatedLagrangian", "totalLagrangian"}) ==
                "totalLagrangian")
            schemes.fatal("solidFormulation", "the total-Lagrangian solid has no contact between "
                                              "bodies (its neighbours are those of the reference "
                                              "configuration): the rings need "
                                              "'solidFormulation updatedLagrangian;' (the default)");
        dx_ = rings_.dx;
        h_ = settings_.hOverDx * dx_;
        speed_ = rings_.machNumber * settings_.material.c0();
        if (args.parallel())
        {
            decomposition_ = setups::readDecomposition(files, Model::dim);
            writes_ = parallel::Communicator::world().master();
        }
    }

    void setUp()
    {
        const auto& mat = settings_.material;
        const typename Model::Kernel kernel(h_);
        std::vector<int> body;
        auto particles = rings_.particles(mat.rho0, speed_, body);
        scene_.emplace(std::move(particles), std::move(body), rings_.domain(), kernel, mat.eos(),
                       Model::Terms::fromCase(settings_.termContext(dx_, kernel)),
                       typename Model::Boundary());
        auto& scene = *scene_;
        scene.sortByCell();
        limits_ = settings_.limits(h_, scene.terms());
        const std::size_t n = scene.particles().realCount();
        for (std::size_t i = 0; i < n; ++i)
            ringMass_ += scene.body()[i] == 0 ? scene.particles().m[i] : 0;
        contact_ = kernel.support();

        setups::logModel<Model>(scene.terms());
        std::printf("Rings   : inner radius %g, outer %g m, gap %g m, dx %g m (%d layers), "
                    "h = %g dx; %zu particles, ring mass %g kg\n",
                    rings_.innerRadius, rings_.outerRadius, rings_.gap, dx_, rings_.layers,
                    settings_.hOverDx, n, ringMass_);
        std::printf("Material: rho0 %g, E %g, nu %g: K %g, mu %g, c0 %g m/s, longitudinal %g m/s\n",
                    mat.rho0, mat.E, mat.nu, mat.bulkModulus(), mat.shearModulus(), mat.c0(),
                    mat.longitudinalSpeed());
        std::printf("Flight  : each ring at %g m/s (%g c0) towards the other\n", speed_,
                    rings_.machNumber);
        const auto& terms = scene.terms();
        if constexpr (Model::Terms::template has<terms::SolidArtificialStress>())
        {
            const auto& as = terms.template get<terms::SolidArtificialStress>();
            std::printf("Stabil. : artificial stress %s (xi %g, n %d)\n", as.active() ? "on" : "OFF",
                        as.xi(), as.n());
        }
        std::printf("deltaT  : acoustic %g s, artificial viscosity %g s; safety factor %g\n",
                    limits_.acoustic(speed_), limits_.artificialViscosity(speed_),
                    settings_.control.safetyFactor);
        if (decomposition_) setups::distributeScene(scene, *decomposition_, distribution_);
    }

    void run()
    {
        auto& scene = *scene_;
        const auto& seen = setups::monitoredScene(scene, whole_);  // -parallel: rank 0's whole
        sampler_.emplace(seen.particles(), seen.body(), 2, 1.5 * dx_, contact_);
        // The bodies files (ringBodies entries), their last row times in every checkpoint.
        BodyFiles<2> bodyFiles("ringBodies", *sampler_, settings_);
        using Scene = SolidScene<Model>;
        const auto addMonitors = [&](functionObjects::FunctionObjectTableOf<Scene>& table) {
            bodyFiles.addTo(table);
        };
        const Real p0 = ringMass_ * speed_, L0 = p0 * rings_.outerRadius;
        auto monitor = [&](Real t, long step, const functionObjects::SolidEnergy& e) {
            if (step == 0) E0_ = e.total();
            Eend_ = e.total();
            Wend_ = e.viscousWork;
            balanceErr_ = std::max(balanceErr_, std::abs(e.balance() - E0_) / E0_);
            lastStep_ = step;
            momentumErr_ = std::max(momentumErr_, e.momentum.norm() / p0);
            angularErr_ = std::max(angularErr_, std::abs(e.angularMomentum) / L0);
            if (step % 10 != 0) return;
            const BodySample& sample = sampler_->at(step);
            last_ = sample.bodies;
            if (sample.minGap < contact_)
            {
                if (contactStart_ < 0) contactStart_ = t;
                contactEnd_ = t;
            }
            worst();
        };
        setups::runSolidScene<Model>(
            scene, settings_, files_, limits_, "ringId", monitor, {},
            [&] {
                io::StateMap state{{"ringMonitor", io::packScalars(running())}};
                bodyFiles.saveTo(state);
                return state;
            },
            [&](const io::CheckpointState& c) { c.unpackScalars("ringMonitor", running()); },
            addMonitors, whole_ ? &*whole_ : nullptr);
    }

    void postProcess()
    {
        if (!writes_) return;  // -parallel: rank 0 sums up
        // The final state is always sampled (the bodies files' final rows are the same state);
        // a restart at endTime takes no step: its final state is the checkpoint's, sampled
        // afresh (as step -2, which no sample holds).
        const BodySample& final = sampler_->at(lastStep_ >= 0 ? lastStep_ : -2);
        last_ = final.bodies;
        worst();
        const std::vector<std::pair<const char*, double>> figures{
            {"energyBalanceError", balanceErr_},
            {"energyLoss", 1.0 - Eend_ / E0_},
            {"viscousLoss", Wend_ / E0_},
            {"momentumError", momentumErr_},
            {"angularMomentumError", angularErr_},
            {"maxClusters0", maxClusters_[0]},
            {"maxClusters1", maxClusters_[1]},
            {"minLargest0", minLargest_[0]},
            {"minLargest1", minLargest_[1]},
            {"contactStart", contactStart_},
            {"contactEnd", contactEnd_},
            {"finalUx0", last_[0].velocity[0]},
            {"finalUx1", last_[1].velocity[0]},
            {"finalGap", final.minGap},
            {"initialSpeed", speed_},
            {"kernelSupport", contact_}};
        std::printf("\nRing collision summary (postProcessing/ringSummary.csv):\n");
        for (const auto& [name, value] : figures) std::printf("    %-26s %.6g\n", name, value);
        // quantity,value lines (CsvWriter writes numbers only).
        std::string text = "quantity,value\n";
        for (const auto& [name, value] : figures)
        {
            char line[96];
            std::snprintf(line, sizeof line, "%s,%.9g\n", name, value);
            text += line;
        }
        io::VtpWriter::writeFileAtomically(files_.dir() / "postProcessing" / "ringSummary.csv",
                                           text);
    }

private:
    // The summary's running figures go into every checkpoint, so that a restarted run sums up
    // the whole run.
    std::vector<Real*> running()
    {
        return {&E0_, &balanceErr_, &Wend_, &momentumErr_, &angularErr_, &Eend_, &contactStart_,
                &contactEnd_,
                &maxClusters_[0], &maxClusters_[1], &minLargest_[0], &minLargest_[1]};
    }

    // The worst integrity of each ring so far, from the last sample.
    void worst()
    {
        for (int b = 0; b < 2; ++b)
        {
            maxClusters_[b] = std::max(maxClusters_[b], Real(last_[b].clusters));
            minLargest_[b] = std::min(minLargest_[b], last_[b].largestShare);
        }
    }

    io::CaseFiles& files_;
    setups::SolidRunSettings settings_;
    RingsParameters rings_;
    Real dx_ = 0, h_ = 0;
    Real speed_ = 0;     // each ring's speed towards the other
    Real ringMass_ = 0;
    Real contact_ = 0;   // the kernel support: closer, the rings interact
    std::optional<SolidScene<Model>> scene_;
    TimeStepLimits limits_;
    std::optional<parallel::Decomposition> decomposition_;  // -parallel only
    std::optional<typename SolidScene<Model>::Distribution> distribution_;
    std::optional<SolidScene<Model>> whole_;  // -parallel, rank 0: what the monitors see
    bool writes_ = true;                      // this process sums up (rank 0 or serial)

    std::optional<BodySampler> sampler_;
    std::vector<BodyState> last_;
    long lastStep_ = -1;  // of the run's last state (this run's; the final sample's step)
    Real E0_ = 0, balanceErr_ = 0, Wend_ = 0, momentumErr_ = 0, angularErr_ = 0, Eend_ = 0;
    Real contactStart_ = -1, contactEnd_ = -1;  // contactStart >= 0: contact seen
    Real maxClusters_[2] = {0, 0}, minLargest_[2] = {1, 1};
};

} // namespace sph::modules
