// runOscillatingPlate<Model>: the whole of oscillatingPlateSPH once its Model is fixed: read the
// case, build the clamped plate with its first-mode velocity, run with .vtp/.pvd output (U, p,
// rho, stress components, von Mises), postProcessing/solidEnergy.csv every step and
// postProcessing/plateTip.csv (time, tip displacement and velocity: the mean over the particles
// of the last column, x > L - dx) every step, and measure the period:
//   the tip starts at y = 0 moving up; its first downward zero crossing is at T/2 and the
//   following upward one at T (linear interpolation between steps). The run stops one tenth of
//   a theoretical period after that upward crossing, or at endTime; with endTime >= 1.1 T_theory
//   and no period measured the run fails (exit 1).
// Then it logs and writes postProcessing/plateSummary.csv: periodTheory, periodSPH (full cycle),
// periodFromHalf (2 x the first crossing), relativeError = periodSPH / periodTheory - 1,
// tipAmplitude (largest |tip displacement|), energyLoss (1 - E(end) / E0).
//
// Case files: system/controlDict, system/sphSchemes, constant/solidProperties (rho0 E nu),
// constant/plateProperties (OscillatingPlateParameters).
#pragma once

#include "sph/io/CsvWriter.hpp"
#include "sph/scene/Application.hpp"
#include "sph/scene/SolidScene.hpp"
#include "sph/setups/OscillatingPlate.hpp"
#include "sph/setups/SolidRunSettings.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace sph::setups
{

template <class Model>
int runOscillatingPlate(int argc, char** argv, const std::string& program,
                        const std::string& description)
{
    return runApplication(argc, argv, program, description, [&](const io::ArgList& args) {
        io::CaseFiles files(args.caseDir());
        const auto settings = SolidRunSettings::read<Model>(files, program, &args);
        const auto& mat = settings.material;
        const Real dxCase = files.dict("constant/plateProperties").getPositive("dx");
        const Real h = settings.hOverDx * dxCase;
        const auto plate = OscillatingPlateParameters::read(files.dict("constant/plateProperties"), h);
        const Real dx = plate.dx;
        const typename Model::Kernel kernel(h);

        std::vector<int> body;
        auto particles = plate.particles(mat.rho0, mat.c0(), body);
        SolidScene<Model> scene(std::move(particles), std::move(body), plate.domain(), kernel,
                                mat.eos(), Model::Terms::fromCase(settings.termContext(dx, kernel)),
                                typename Model::Boundary());
        const auto limits = settings.limits(h, scene.terms());
        const Real omega = plate.omega(mat.E, mat.nu, mat.rho0);
        const Real Ttheory = 2.0 * M_PI / omega;
        const Real tipSpeed = plate.Vf * mat.c0();

        std::printf("Model   : kernel %s, terms (%s), walls %s, integrator %s\n",
                    Model::Kernel::name, Model::Terms::names().c_str(), Model::Boundary::name,
                    Model::Integrator::name);
        std::printf("Plate   : L %g m x H %g m, clamp %g m, dx %g m (H / dx = %d), h = %g dx; "
                    "%zu particles\n",
                    plate.length, plate.thickness, plate.clampLength, dx, plate.ny,
                    settings.hOverDx, scene.particles().realCount());
        std::printf("Material: rho0 %g, E %g, nu %g: K %g, mu %g, c0 %g m/s, longitudinal %g m/s\n",
                    mat.rho0, mat.E, mat.nu, mat.bulkModulus(), mat.shearModulus(), mat.c0(),
                    mat.longitudinalSpeed());
        std::printf("Theory  : k L = %g, omega = %g rad/s, period %g s; tip speed %g m/s, "
                    "amplitude ~ %g m\n",
                    plate.kL, omega, Ttheory, tipSpeed, tipSpeed / omega);
        std::printf("deltaT  : acoustic %g s, artificial viscosity %g s; safety factor %g\n",
                    limits.acoustic(tipSpeed), limits.artificialViscosity(tipSpeed),
                    settings.control.safetyFactor);
        if (settings.control.endTime < 1.1 * Ttheory)
            std::printf("Note    : endTime %g s is shorter than 1.1 theoretical periods: the period "
                        "may not be measured\n", settings.control.endTime);

        io::CsvWriter tipCsv(files.dir() / "postProcessing" / "plateTip.csv",
                             {"time", "tipDisplacement", "tipVelocity", "tipX"},
                             settings.resumeAfter());
        const auto tip = [&]() {
            const auto& ps = scene.particles();
            Real y = 0, vy = 0, x = 0;
            int count = 0;
            for (std::size_t i = 0; i < ps.realCount(); ++i)
                if (ps.id[i] % (plate.nx + plate.nClamp) == plate.nx + plate.nClamp - 1)
                {
                    y += ps.x[i][1];
                    vy += ps.v[i][1];
                    x += ps.x[i][0];
                    ++count;
                }
            return Vec<3>(y / count, vy / count, x / count);
        };
        Real lastT = 0, lastY = 0, tHalf = -1, tFull = -1, amplitude = 0, E0 = 0, Eend = 0;
        auto monitor = [&](Real t, long step, const functionObjects::SolidEnergy& e) {
            if (step == 0) E0 = e.total();
            Eend = e.total();
            const Vec<3> s = tip();
            tipCsv.row({t, s[0], s[1], s[2]});
            amplitude = std::max(amplitude, std::abs(s[0]));
            if (step > 0)
            {
                const auto crossing = [&]() { return lastT + (t - lastT) * lastY / (lastY - s[0]); };
                if (tHalf < 0 && lastY > 0 && s[0] <= 0) tHalf = crossing();
                else if (tHalf > 0 && tFull < 0 && lastY < 0 && s[0] >= 0) tFull = crossing();
            }
            lastT = t;
            lastY = s[0];
        };
        // The crossings found so far and the running figures go into every checkpoint.
        const auto running = [&] {
            return std::vector<Real*>{&lastT, &lastY, &tHalf, &tFull, &amplitude, &E0, &Eend};
        };
        runSolidScene<Model>(
            scene, settings, files, limits, "body", monitor,
            [&]() -> std::string {
                if (tFull > 0 && lastT >= tFull + 0.1 * Ttheory)
                    return "one full period measured (tip back through y = 0 upwards)";
                return {};
            },
            [&] { return io::StateMap{{"plateMonitor", io::packScalars(running())}}; },
            [&](const io::CheckpointState& c) { c.unpackScalars("plateMonitor", running()); });

        const Real err = tFull > 0 ? tFull / Ttheory - 1.0 : NAN;
        std::printf("\nPlate summary (postProcessing/plateSummary.csv):\n"
                    "    periodTheory     %.6g s\n    periodSPH        %.6g s\n"
                    "    periodFromHalf   %.6g s\n    relativeError    %.6g\n"
                    "    tipAmplitude     %.6g m\n    energyLoss       %.6g\n",
                    Ttheory, tFull, 2 * tHalf, err, amplitude, 1.0 - Eend / E0);
        char text[512];
        std::snprintf(text, sizeof text,
                      "quantity,value\nperiodTheory,%.9g\nperiodSPH,%.9g\nperiodFromHalf,%.9g\n"
                      "relativeError,%.9g\ntipAmplitude,%.9g\nenergyLoss,%.9g\nHoverDx,%d\n",
                      Ttheory, tFull, 2 * tHalf, err, amplitude, 1.0 - Eend / E0, plate.ny);
        io::VtpWriter::writeFileAtomically(files.dir() / "postProcessing" / "plateSummary.csv", text);
        // A run long enough to measure the period must have measured it (a shortened run, e.g.
        // the smoke test, only notes it).
        if (tFull < 0 && settings.control.endTime >= 1.1 * Ttheory)
            throw FatalError("the tip did not complete a period before endTime = " +
                             str(settings.control.endTime) + " s (theory: " + str(Ttheory) +
                             " s); raise endTime in system/controlDict");
    });
}

} // namespace sph::setups
