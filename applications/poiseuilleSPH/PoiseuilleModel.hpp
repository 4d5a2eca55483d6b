// PoiseuilleModel: the physics poiseuilleSPH is compiled with (seed paper §2.1, §4, §5.1): as
// CouetteModel (the same optional terms and the same two wall treatments, both walls at rest)
// plus a uniform body force, the pressure-gradient surrogate driving the flow.
#pragma once

#include "sph/boundary/BoundaryParticles.hpp"
#include "sph/boundary/GhostWalls.hpp"
#include "sph/boundary/WallChoice.hpp"
#include "sph/eos/Tait.hpp"
#include "sph/integrators/IntegratorChoice.hpp"
#include "sph/integrators/Leapfrog.hpp"
#include "sph/integrators/PredictorCorrector.hpp"
#include "sph/kernels/CubicSpline.hpp"
#include "sph/terms/BodyForce.hpp"
#include "sph/terms/ContinuityEquation.hpp"
#include "sph/terms/DensityDiffusion.hpp"
#include "sph/terms/MorrisViscosity.hpp"
#include "sph/terms/PressureGradient.hpp"
#include "sph/terms/TermList.hpp"
#include "sph/terms/TransportVelocity.hpp"
#include "sph/terms/XsphCorrection.hpp"

struct PoiseuilleModel
{
    static constexpr int dim = 2;
    using Kernel = sph::kernels::CubicSpline<dim>;
    using Eos = sph::eos::Tait;
    using Terms = sph::terms::TermList<sph::terms::ContinuityEquation,
                                       sph::terms::DensityDiffusion,
                                       sph::terms::PressureGradient,
                                       sph::terms::MorrisViscosity,
                                       sph::terms::XsphCorrection,
                                       sph::terms::TransportVelocity,
                                       sph::terms::BodyForce<dim>>;
    // wallModel ghostParticles (seed §4.1, the default) or boundaryParticles (§4.2)
    using Boundary = sph::boundary::WallChoice<sph::boundary::GhostWalls<dim>,
                                               sph::boundary::BoundaryParticles<dim>>;
    // timeIntegration predictorCorrector (seed §4, the default) or leapfrog (one evaluation a step)
    using Integrator = sph::integrators::IntegratorChoice<sph::integrators::PredictorCorrector<dim>,
                                                          sph::integrators::Leapfrog<dim>>;
};
