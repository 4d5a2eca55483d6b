// CouetteModel: the physics couetteSPH is compiled with (seed paper §2.1, §4.1, §5.1):
// cubic B-spline kernel, Tait equation of state, continuity (3), pressure (5) and Morris
// viscosity (6) in one fused loop, ghost-particle walls (the upper one sliding), periodic in x,
// predictor-corrector time integration. No body force: it is not in this binary.
#pragma once

#include "sph/boundary/GhostWalls.hpp"
#include "sph/eos/Tait.hpp"
#include "sph/integrators/IntegratorChoice.hpp"
#include "sph/integrators/Leapfrog.hpp"
#include "sph/integrators/PredictorCorrector.hpp"
#include "sph/kernels/CubicSpline.hpp"
#include "sph/terms/ContinuityEquation.hpp"
#include "sph/terms/MorrisViscosity.hpp"
#include "sph/terms/PressureGradient.hpp"
#include "sph/terms/TermList.hpp"

struct CouetteModel
{
    static constexpr int dim = 2;
    using Kernel = sph::kernels::CubicSpline<dim>;
    using Eos = sph::eos::Tait;
    using Terms = sph::terms::TermList<sph::terms::ContinuityEquation,
                                       sph::terms::PressureGradient,
                                       sph::terms::MorrisViscosity>;
    using Boundary = sph::boundary::GhostWalls<dim>;
    // timeIntegration predictorCorrector (seed §4, the default) or leapfrog (one evaluation a step)
    using Integrator = sph::integrators::IntegratorChoice<sph::integrators::PredictorCorrector<dim>,
                                                          sph::integrators::Leapfrog<dim>>;
};
