// runRingCollision<Model>: the whole of ringCollisionSPH once its Model is fixed: read the case,
// build the two rings, the terms, and run with .vtp/.pvd output (U, p, rho, stress components,
// von Mises, ringId), postProcessing/solidEnergy.csv every step and postProcessing/bodies.csv
// (ring centres, velocities, clusters per ring at 1.5 dx, smallest gap) every 10 steps, then
// log and write postProcessing/ringSummary.csv:
//   energyDriftBeforeContact   max |E - E0| / E0 while no pair of particles of different rings
//                              is within 2h (sampled every 10 steps)
//   energyLoss                 1 - E(end) / E0 (artificial viscosity's dissipation)
//   momentumError              max |sum m v| / (M_ring v0) over the run (initially 0)
//   angularMomentumError       max |sum m x x v| / (M_ring v0 R_outer)
//   maxClusters0/1, minLargest0/1   worst integrity of each ring over the run
//   contactStart, contactEnd   first and last sampled time the rings interact (gap < 2h)
//   finalUx0, finalUx1         ring velocities at the end (rebound: signs reversed)
//   finalGap                   smallest distance between the rings at the end (capped at 2h)
//
// Case files: system/controlDict, system/sphSchemes, constant/solidProperties (rho0 E nu),
// constant/ringProperties (RingsParameters).
#pragma once

#include "sph/functionObjects/BodyMonitor.hpp"
#include "sph/scene/Application.hpp"
#include "sph/scene/SolidScene.hpp"
#include "sph/setups/Rings.hpp"
#include "sph/setups/SolidRunSettings.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace sph::setups
{

template <class Model>
int runRingCollision(int argc, char** argv, const std::string& program,
                     const std::string& description)
{
    return runApplication(argc, argv, program, description, [&](const io::ArgList& args) {
        io::CaseFiles files(args.caseDir());
        const auto settings = SolidRunSettings::read<Model>(files, program, &args);
        const auto& mat = settings.material;
        const auto rings = RingsParameters::read(files.dict("constant/ringProperties"));
        const Real dx = rings.dx, h = settings.hOverDx * dx;
        const Real speed = rings.machNumber * mat.c0();
        const typename Model::Kernel kernel(h);

        std::vector<int> body;
        auto particles = rings.particles(mat.rho0, speed, body);
        SolidScene<Model> scene(std::move(particles), std::move(body), rings.domain(), kernel,
                                mat.eos(), Model::Terms::fromCase(settings.termContext(dx, kernel)),
                                typename Model::Boundary());
        scene.sortByCell();
        const auto limits = settings.limits(h, scene.terms());
        const std::size_t n = scene.particles().realCount();
        Real ringMass = 0;
        for (std::size_t i = 0; i < n; ++i) ringMass += scene.body()[i] == 0 ? scene.particles().m[i] : 0;

        std::printf("Model   : kernel %s, terms (%s), walls %s, integrator %s\n",
                    Model::Kernel::name, Model::Terms::names().c_str(), Model::Boundary::name,
                    Model::Integrator::name);
        std::printf("Rings   : inner radius %g, outer %g m, gap %g m, dx %g m (%d layers), "
                    "h = %g dx; %zu particles, ring mass %g kg\n",
                    rings.innerRadius, rings.outerRadius, rings.gap, dx, rings.layers,
                    settings.hOverDx, n, ringMass);
        std::printf("Material: rho0 %g, E %g, nu %g: K %g, mu %g, c0 %g m/s, longitudinal %g m/s\n",
                    mat.rho0, mat.E, mat.nu, mat.bulkModulus(), mat.shearModulus(), mat.c0(),
                    mat.longitudinalSpeed());
        std::printf("Flight  : each ring at %g m/s (%g c0) towards the other\n", speed,
                    rings.machNumber);
        const auto& terms = scene.terms();
        if constexpr (Model::Terms::template has<terms::SolidArtificialStress>())
        {
            const auto& as = terms.template get<terms::SolidArtificialStress>();
            std::printf("Stabil. : artificial stress %s (xi %g, n %d)\n", as.active() ? "on" : "OFF",
                        as.xi(), as.n());
        }
        std::printf("deltaT  : acoustic %g s, artificial viscosity %g s; safety factor %g\n",
                    limits.acoustic(speed), limits.artificialViscosity(speed),
                    settings.control.safetyFactor);

        const Real contact = kernel.support();
        // The summary's running figures and the time of the last bodies.csv row go into every
        // checkpoint, so that a restarted run sums up the whole run. On a restart bodies.csv
        // continues after its last regular row (an interrupted run's final sample is dropped).
        Real E0 = 0, drift = 0, momentumErr = 0, angularErr = 0, Eend = 0;
        Real contactStart = -1, contactEnd = -1;  // contactStart >= 0: contact seen
        Real maxClusters[2] = {0, 0}, minLargest[2] = {1, 1}, lastSample = -1;
        const auto running = [&] {
            return std::vector<Real*>{&E0, &drift, &momentumErr, &angularErr, &Eend,
                                      &contactStart, &contactEnd, &maxClusters[0], &maxClusters[1],
                                      &minLargest[0], &minLargest[1], &lastSample};
        };
        functionObjects::BodyMonitor bodies(
            files.dir(), 2, 1.5 * dx, contact,
            settings.start ? settings.startState().get("ringMonitor", running().size()).back() : -1.0);
        std::vector<functionObjects::BodyState> last;
        const auto worst = [&] {
            for (int b = 0; b < 2; ++b)
            {
                maxClusters[b] = std::max(maxClusters[b], Real(last[b].clusters));
                minLargest[b] = std::min(minLargest[b], last[b].largestShare);
            }
        };
        const Real p0 = ringMass * speed, L0 = p0 * rings.outerRadius;
        auto monitor = [&](Real t, long step, const functionObjects::SolidEnergy& e) {
            if (step == 0) E0 = e.total();
            Eend = e.total();
            momentumErr = std::max(momentumErr, e.momentum.norm() / p0);
            angularErr = std::max(angularErr, std::abs(e.angularMomentum) / L0);
            if (step % 10 != 0) return;
            last = bodies.write(scene.particles(), scene.body(), t);
            lastSample = t;
            if (bodies.lastGap() < contact)
            {
                if (contactStart < 0) contactStart = t;
                contactEnd = t;
            }
            if (contactStart < 0) drift = std::max(drift, std::abs(e.total() - E0) / E0);
            worst();
        };
        runSolidScene<Model>(
            scene, settings, files, limits, "ringId", monitor, {},
            [&] { return io::StateMap{{"ringMonitor", io::packScalars(running())}}; },
            [&](const io::CheckpointState& c) { c.unpackScalars("ringMonitor", running()); });
        // The final state is always sampled (a row unless the last step was).
        const Real tEnd = settings.control.endTime;
        last = lastSample < tEnd ? bodies.write(scene.particles(), scene.body(), tEnd)
                                 : bodies.measure(scene.particles(), scene.body());
        worst();
        const std::vector<std::pair<const char*, double>> figures{
            {"energyDriftBeforeContact", drift},
            {"energyLoss", 1.0 - Eend / E0},
            {"momentumError", momentumErr},
            {"angularMomentumError", angularErr},
            {"maxClusters0", maxClusters[0]},
            {"maxClusters1", maxClusters[1]},
            {"minLargest0", minLargest[0]},
            {"minLargest1", minLargest[1]},
            {"contactStart", contactStart},
            {"contactEnd", contactEnd},
            {"finalUx0", last[0].velocity[0]},
            {"finalUx1", last[1].velocity[0]},
            {"finalGap", bodies.lastGap()},
            {"initialSpeed", speed},
            {"kernelSupport", contact}};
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
        io::VtpWriter::writeFileAtomically(files.dir() / "postProcessing" / "ringSummary.csv", text);
    });
}

} // namespace sph::setups
