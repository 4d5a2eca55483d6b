// PoiseuilleModel: the physics poiseuilleSPH is compiled with (seed paper §2.1, §4.1, §5.1):
// as CouetteModel plus a uniform body force (the pressure-gradient surrogate driving the flow);
// both ghost-particle walls at rest.
#pragma once

#include "sph/boundary/GhostWalls.hpp"
#include "sph/eos/Tait.hpp"
#include "sph/integrators/IntegratorChoice.hpp"
#include "sph/integrators/Leapfrog.hpp"
#include "sph/integrators/PredictorCorrector.hpp"
#include "sph/kernels/CubicSpline.hpp"
#include "sph/terms/BodyForce.hpp"
#include "sph/terms/ContinuityEquation.hpp"
#include "sph/terms/MorrisViscosity.hpp"
#include "sph/terms/PressureGradient.hpp"
#include "sph/terms/TermList.hpp"

struct PoiseuilleModel
{
    static constexpr int dim = 2;
    using Kernel = sph::kernels::CubicSpline<dim>;
    using Eos = sph::eos::Tait;
    using Terms = sph::terms::TermList<sph::terms::ContinuityEquation,
                                       sph::terms::PressureGradient,
                                       sph::terms::MorrisViscosity,
                                       sph::terms::BodyForce<dim>>;
    using Boundary = sph::boundary::GhostWalls<dim>;
    // timeIntegration predictorCorrector (seed §4, the default) or leapfrog (one evaluation a step)
    using Integrator = sph::integrators::IntegratorChoice<sph::integrators::PredictorCorrector<dim>,
                                                          sph::integrators::Leapfrog<dim>>;
};
