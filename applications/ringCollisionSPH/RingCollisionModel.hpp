// RingCollisionModel: the physics ringCollisionSPH is compiled with (seed paper §2.2, §3, §5):
// cubic B-spline kernel, the solid's linear equation of state (12)-(13), continuity (3), the
// solid's momentum equation (9) with sigma = -p I + S (10), the SPH velocity gradient and the
// Jaumann rate of Hooke's law (11), artificial viscosity (16-17, entering (15) as -Pi delta),
// the solid's artificial stress in principal axes (18, 20, 21), XSPH (22); no walls;
// predictor-corrector time integration (x, v, rho and S). The stabilising terms are switched on
// or off (and their coefficients set) per case in system/sphSchemes.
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

struct RingCollisionModel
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
    using Boundary = sph::boundary::NoWalls<dim>;
    using Integrator = sph::integrators::PredictorCorrector<dim>;
};
