// OscillatingPlateModel: the physics oscillatingPlateSPH is compiled with: the elastic solid of
// ringCollisionSPH (seed paper §2.2, §3: continuity (3), momentum (9), Jaumann-rate Hooke (11),
// linear equation of state (12)-(13), artificial viscosity (16-17), artificial stress (18, 20,
// 21), XSPH (22)), held by fixed particles (the clamp); predictor-corrector time integration.
#pragma once

#include "sph/boundary/FixedParticles.hpp"
#include "sph/eos/LinearSolid.hpp"
#include "sph/integrators/PredictorCorrector.hpp"
#include "sph/kernels/CubicSpline.hpp"
#include "sph/terms/ArtificialViscosity.hpp"
#include "sph/terms/ContinuityEquation.hpp"
#include "sph/terms/HookeJaumannRate.hpp"
#include "sph/terms/SolidArtificialStress.hpp"
#include "sph/terms/SolidMomentum.hpp"
#include "sph/terms/TermList.hpp"
#include "sph/terms/VelocityGradient.hpp"
#include "sph/terms/XsphCorrection.hpp"

struct OscillatingPlateModel
{
    static constexpr int dim = 2;
    using Kernel = sph::kernels::CubicSpline<dim>;
    using Eos = sph::eos::LinearSolid;
    using Terms = sph::terms::TermList<sph::terms::ContinuityEquation,
                                       sph::terms::SolidMomentum,
                                       sph::terms::VelocityGradient,
                                       sph::terms::ArtificialViscosity,
                                       sph::terms::SolidArtificialStress,
                                       sph::terms::XsphCorrection,
                                       sph::terms::HookeJaumannRate>;
    using Boundary = sph::boundary::FixedParticles<dim>;
    using Integrator = sph::integrators::PredictorCorrector<dim>;
};
