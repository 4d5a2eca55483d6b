// modules::OscillatingPlate<Model>: the solver module of oscillatingPlateSPH. Its stages
// (setups/SolverModule):
//   read the case   system/controlDict, system/sphSchemes, constant/solidProperties (rho0 E nu),
//                   constant/plateProperties (OscillatingPlateParameters);
//   setUp           the clamped plate with its first-mode velocity, the terms, the log;
//   run             the time loop with .vtp/.pvd output (U, p, rho, stress components, von
//                   Mises), the function objects: postProcessing/solidEnergy.csv every step and
//                   postProcessing/plateTip.csv (the type plateTip, PlateTipMonitor: time, tip
//                   displacement and velocity, the mean over the particles of the last column,
//                   x > L - dx) every step; the period measured from the tip every step
//                   (whatever plateTip's schedule): the tip starts at y = 0 moving up; its first
//                   downward zero crossing is at T/2 and the following upward one at T (linear
//                   interpolation between steps). The run stops one tenth of a theoretical period after that upward
//                   crossing, or at endTime;
//   postProcess     the summary logged and written to postProcessing/plateSummary.csv:
//                   periodTheory, periodSPH (full cycle), periodFromHalf (2 x the first
//                   crossing), relativeError = periodSPH / periodTheory - 1, tipAmplitude
//                   (largest |tip displacement|), energyLoss (1 - E(end) / E0); a run that
//                   reached 1.1 T_theory without a measured period fails (exit 1), one that
//                   ended earlier (short endTime, 'stopAt writeNow') notes it.
// system/sphSchemes chooses the solid's formulation:
//   solidFormulation updatedLagrangian;  // (the default) the seed's solid, SolidScene<Model>
//   solidFormulation totalLagrangian;    // solid/TotalLagrangianScene: reference-configuration
//                                        // kernel-corrected SPH, St Venant-Kirchhoff (plane
//                                        // strain), no artificial stress; 'timeIntegration
//                                        // leapfrog;' (solid/TotalLagrangianCase.hpp)
// Both run through setups::runSolidScene: function objects, checkpoints and restarts, stopAt,
// signals, the blow-up guard. With totalLagrangian the summary adds viscousWork (the artificial
// viscosity's work over the run, over E0, <= 0) and energyRise (the largest rise of the total
// energy above its lowest value so far, over E0: 0 for an energy that never rises).
#pragma once

#include "modules/oscillatingPlate/OscillatingPlateParameters.hpp"
#include "modules/oscillatingPlate/PlateTipMonitor.hpp"
#include "sph/io/ArgList.hpp"
#include "sph/io/CaseFiles.hpp"
#include "sph/io/VtpWriter.hpp"
#include "sph/scene/SolidScene.hpp"
#include "sph/setups/SceneSetUp.hpp"
#include "sph/setups/SolidRunSettings.hpp"
#include "sph/solid/TotalLagrangianCase.hpp"
#include "sph/solid/TotalLagrangianScene.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace sph::modules
{

template <class Model>
class OscillatingPlate
{
public:
    OscillatingPlate(io::CaseFiles& files, const std::string& program, const io::ArgList& args)
        : files_(files), settings_(setups::SolidRunSettings::read<Model>(files, program, &args))
    {
        const Real dxCase = files.dict("constant/plateProperties").getPositive("dx");
        h_ = settings_.hOverDx * dxCase;
        plate_ = OscillatingPlateParameters::read(files.dict("constant/plateProperties"), h_);
        dx_ = plate_.dx;
        const auto& schemes = files.dict("system/sphSchemes");
        totalLagrangian_ = solid::totalLagrangianChosen(schemes);
        if (totalLagrangian_) solid::checkTotalLagrangianSchemes(schemes);
        else if (schemes.get<std::string>("timeIntegration") == "leapfrog")
            schemes.fatal("timeIntegration", "leapfrog steps the total-Lagrangian solid "
                                             "(solidFormulation totalLagrangian); the "
                                             "updated-Lagrangian solid integrates its stress with "
                                             "predictorCorrector");
    }

    void setUp()
    {
        const auto& mat = settings_.material;
        const typename Model::Kernel kernel(h_);
        std::vector<int> body;
        auto particles = plate_.particles(mat.rho0, mat.c0(), body);
        auto terms = Model::Terms::fromCase(settings_.termContext(dx_, kernel));
        limits_ = settings_.limits(h_, terms);
        if (totalLagrangian_)
        {
            const auto& av = terms.template get<terms::ArtificialViscosity>();
            tl_.emplace(std::move(particles), std::move(body), plate_.domain(), kernel, mat,
                        av.zeta1(), av.zeta2());
            std::printf("Solid   : total-Lagrangian (reference neighbours and kernel-corrected "
                        "gradient, St Venant-Kirchhoff), %zu pairs; artificial viscosity zeta1 "
                        "%g zeta2 %g; kick-drift-kick\n",
                        tl_->solid().pairCount(), av.zeta1(), av.zeta2());
        }
        else
        {
            scene_.emplace(std::move(particles), std::move(body), plate_.domain(), kernel,
                           mat.eos(), std::move(terms), typename Model::Boundary());
            setups::logModel<Model>(scene_->terms(), "predictorCorrector");
        }
        const std::size_t count = tl_ ? tl_->solid().size() : scene_->particles().realCount();
        const Real omega = plate_.omega(mat.E, mat.nu, mat.rho0);
        periodTheory_ = 2.0 * M_PI / omega;
        const Real tipSpeed = plate_.Vf * mat.c0();

        std::printf("Plate   : L %g m x H %g m, clamp %g m, dx %g m (H / dx = %d), h = %g dx; "
                    "%zu particles\n",
                    plate_.length, plate_.thickness, plate_.clampLength, dx_, plate_.ny,
                    settings_.hOverDx, count);
        std::printf("Material: rho0 %g, E %g, nu %g: K %g, mu %g, c0 %g m/s, longitudinal %g m/s\n",
                    mat.rho0, mat.E, mat.nu, mat.bulkModulus(), mat.shearModulus(), mat.c0(),
                    mat.longitudinalSpeed());
        std::printf("Theory  : k L = %g, omega = %g rad/s, period %g s; tip speed %g m/s, "
                    "amplitude ~ %g m\n",
                    plate_.kL, omega, periodTheory_, tipSpeed, tipSpeed / omega);
        std::printf("deltaT  : acoustic %g s, artificial viscosity %g s; safety factor %g\n",
                    limits_.acoustic(tipSpeed), limits_.artificialViscosity(tipSpeed),
                    settings_.control.safetyFactor);
        if (settings_.control.endTime < 1.1 * periodTheory_)
            std::printf("Note    : endTime %g s is shorter than 1.1 theoretical periods: the period "
                        "may not be measured\n", settings_.control.endTime);
    }

    void run()
    {
        if (tl_) runScene<solid::TotalLagrangianModel>(*tl_);
        else runScene<Model>(*scene_);
    }

    void postProcess()
    {
        const Real Ttheory = periodTheory_;
        const Real err = tFull_ > 0 ? tFull_ / Ttheory - 1.0 : NAN;
        std::printf("\nPlate summary (postProcessing/plateSummary.csv):\n"
                    "    periodTheory     %.6g s\n    periodSPH        %.6g s\n"
                    "    periodFromHalf   %.6g s\n    relativeError    %.6g\n"
                    "    tipAmplitude     %.6g m\n    energyLoss       %.6g\n",
                    Ttheory, tFull_, 2 * tHalf_, err, amplitude_, 1.0 - Eend_ / E0_);
        char text[512];
        std::snprintf(text, sizeof text,
                      "quantity,value\nperiodTheory,%.9g\nperiodSPH,%.9g\nperiodFromHalf,%.9g\n"
                      "relativeError,%.9g\ntipAmplitude,%.9g\nenergyLoss,%.9g\nHoverDx,%d\n",
                      Ttheory, tFull_, 2 * tHalf_, err, amplitude_, 1.0 - Eend_ / E0_, plate_.ny);
        std::string summary = text;
        if (tl_)
        {
            const Real work = viscousWork_ / E0_, rise = largestRise_ / E0_;
            std::printf("    viscousWork      %.6g\n    energyRise       %.6g\n", work, rise);
            std::snprintf(text, sizeof text, "viscousWork,%.9g\nenergyRise,%.9g\n", work, rise);
            summary += text;
        }
        io::VtpWriter::writeFileAtomically(files_.dir() / "postProcessing" / "plateSummary.csv",
                                           summary);
        // A run that reached 1.1 theoretical periods must have measured the period. A run that
        // ended earlier (a short endTime as in the smoke test, or 'stopAt writeNow' edited into
        // the running case) only notes it: the user stopped it, the physics did not fail.
        if (tFull_ < 0 && lastT_ >= 1.1 * Ttheory)
            throw FatalError("the tip did not complete a period by t = " + str(lastT_) +
                             " s (theory: " + str(Ttheory) + " s); raise endTime in "
                             "system/controlDict");
        if (tFull_ < 0)
            std::printf("Note    : the run ended at t = %g s, before the tip completed a period "
                        "(theory %g s): periodSPH is not measured\n", lastT_, Ttheory);
    }

private:
    // The run tail (setups::runSolidScene) with the plate's monitors, for either formulation.
    template <class RunModel, class Scene>
    void runScene(Scene& scene)
    {
        // The tip, measured once a step for the period and for the plateTip files.
        long tipStep = -1;
        Vec<3> tipNow = Vec<3>::Zero();
        const auto tipAt = [&](long step) {
            if (step != tipStep) tipNow = tip(scene.particles());
            tipStep = step;
            return tipNow;
        };
        const auto addMonitors = [&](functionObjects::FunctionObjectTableOf<Scene>& table) {
            table.add("plateTip", PlateTipMonitor::keys(),
                      [&](const functionObjects::FunctionObjectContext& c,
                          const functionObjects::SceneViewOf<Scene>&) {
                          return std::make_unique<PlateTipMonitor>(c, tipAt);
                      });
            table.addDefault("plateTip", "plateTip");
        };
        auto monitor = [&](Real t, long step, const functionObjects::SolidEnergy& e) {
            record(t, step, e.total(), tipAt(step));
            viscousWork_ = -e.viscousWork;
        };
        setups::runSolidScene<RunModel>(
            scene, settings_, files_, limits_, "body", monitor,
            [&] { return periodMeasured(); },
            [&] { return io::StateMap{{"plateMonitor", io::packScalars(running())}}; },
            [&](const io::CheckpointState& c) { c.unpackScalars("plateMonitor", running()); },
            addMonitors);
    }

    // One step's figures (and the initial state's at step 0): the energies and the tip's
    // crossings of y = 0: the first downward one is at T/2, the following upward one at T.
    void record(Real t, long step, Real energy, const Vec<3>& s)
    {
        if (step == 0) E0_ = Emin_ = energy;
        Eend_ = energy;
        Emin_ = std::min(Emin_, energy);
        largestRise_ = std::max(largestRise_, energy - Emin_);
        amplitude_ = std::max(amplitude_, std::abs(s[0]));
        if (step > 0)
        {
            const auto crossing = [&]() {
                return lastT_ + (t - lastT_) * lastY_ / (lastY_ - s[0]);
            };
            if (tHalf_ < 0 && lastY_ > 0 && s[0] <= 0) tHalf_ = crossing();
            else if (tHalf_ > 0 && tFull_ < 0 && lastY_ < 0 && s[0] >= 0) tFull_ = crossing();
        }
        lastT_ = t;
        lastY_ = s[0];
    }

    std::string periodMeasured() const
    {
        if (tFull_ > 0 && lastT_ >= tFull_ + 0.1 * periodTheory_)
            return "one full period measured (tip back through y = 0 upwards)";
        return {};
    }

    // The tip: mean position y, velocity v_y and position x of the last column's particles.
    Vec<3> tip(const ParticleSet<2>& ps) const
    {
        Real y = 0, vy = 0, x = 0;
        int count = 0;
        for (std::size_t i = 0; i < ps.realCount(); ++i)
            if (ps.id[i] % (plate_.nx + plate_.nClamp) == plate_.nx + plate_.nClamp - 1)
            {
                y += ps.x[i][1];
                vy += ps.v[i][1];
                x += ps.x[i][0];
                ++count;
            }
        return Vec<3>(y / count, vy / count, x / count);
    }

    // The crossings found so far and the running figures go into every checkpoint (the
    // total-Lagrangian run's also its energy extremes).
    std::vector<Real*> running()
    {
        std::vector<Real*> r{&lastT_, &lastY_, &tHalf_, &tFull_, &amplitude_, &E0_, &Eend_};
        if (tl_) r.insert(r.end(), {&Emin_, &largestRise_});
        return r;
    }

    io::CaseFiles& files_;
    setups::SolidRunSettings settings_;
    Real h_ = 0, dx_ = 0;
    OscillatingPlateParameters plate_;
    Real periodTheory_ = 0;  // thin-plate theory's period 2 pi / omega
    bool totalLagrangian_ = false;
    std::optional<SolidScene<Model>> scene_;
    std::optional<solid::TotalLagrangianScene<typename Model::Kernel>> tl_;
    TimeStepLimits limits_;

    Real lastT_ = 0, lastY_ = 0, tHalf_ = -1, tFull_ = -1, amplitude_ = 0, E0_ = 0, Eend_ = 0;
    // the lowest total energy so far and the largest rise above it (total-Lagrangian summary)
    Real Emin_ = 0, largestRise_ = 0;
    Real viscousWork_ = 0;  // the artificial viscosity's work so far (<= 0)
};

} // namespace sph::modules
