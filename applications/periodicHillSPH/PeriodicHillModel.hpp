// PeriodicHillModel: the physics periodicHillSPH is compiled with (seed paper §2.1, §3, §4.2, §5):
// cubic B-spline kernel, Tait equation of state with a background pressure (internal flow),
// continuity (3), pressure (5), Morris viscosity (6), artificial viscosity (16-17), XSPH (22)
// and the density diffusion of Molteni & Colagrossi (2009) as optional stabilisers (on or off
// per case in system/sphSchemes; density diffusion, not in the seed, damps the acoustic noise
// of the start without the shear viscosity artificial viscosity adds), the controlled body force
// that drives the flow, fixed boundary particles on the curved hill wall and the flat top
// (§4.2), predictor-corrector time integration, and the fluid artificial stress (18, 19, 21)
// for the tension over the crest where the pressure dips below zero without a background
// pressure (a background pressure keeps the fluid out of tension but, measured, makes the
// particle lattice resist shear: validation/periodicHill/README.md).
#pragma once

#include "sph/boundary/BoundaryParticles.hpp"
#include "sph/eos/Tait.hpp"
#include "sph/integrators/IntegratorChoice.hpp"
#include "sph/integrators/Leapfrog.hpp"
#include "sph/integrators/PredictorCorrector.hpp"
#include "sph/kernels/CubicSpline.hpp"
#include "sph/terms/ArtificialStress.hpp"
#include "sph/terms/ArtificialViscosity.hpp"
#include "sph/terms/BodyForce.hpp"
#include "sph/terms/ContinuityEquation.hpp"
#include "sph/terms/DensityDiffusion.hpp"
#include "sph/terms/MorrisViscosity.hpp"
#include "sph/terms/PressureGradient.hpp"
#include "sph/terms/TermList.hpp"
#include "sph/terms/XsphCorrection.hpp"

struct PeriodicHillModel
{
    static constexpr int dim = 2;
    using Kernel = sph::kernels::CubicSpline<dim>;
    using Eos = sph::eos::Tait;
    using Terms = sph::terms::TermList<sph::terms::ContinuityEquation,
                                       sph::terms::DensityDiffusion,
                                       sph::terms::PressureGradient,
                                       sph::terms::MorrisViscosity,
                                       sph::terms::ArtificialViscosity,
                                       sph::terms::ArtificialStress,
                                       sph::terms::XsphCorrection,
                                       sph::terms::BodyForce<dim>>;
    using Boundary = sph::boundary::BoundaryParticles<dim>;
    // timeIntegration predictorCorrector (seed §4, the default) or leapfrog (one evaluation a step)
    using Integrator = sph::integrators::IntegratorChoice<sph::integrators::PredictorCorrector<dim>,
                                                          sph::integrators::Leapfrog<dim>>;
};
