// CouetteModel: the physics couetteSPH is compiled with (seed paper §2.1, §4, §5.1): cubic
// B-spline kernel, Tait equation of state, continuity (3), pressure (5) and Morris viscosity (6)
// in one fused loop, periodic in x, predictor-corrector (§4) or leapfrog time integration, and
// one of two wall treatments per case (wallModel), the upper wall sliding:
//  - ghostParticles (§4.1, the tutorial): mirror images of the fluid;
//  - boundaryParticles (§4.2): fixed staggered rows behind each plate, the upper rows moving
//    with it. With the transport velocity and density diffusion (the periodic hill's settings)
//    these walls cure the seed's high-Reynolds-number instability of the channels
//    (benchmarks/stability/README.md, tutorials/poiseuilleRe50).
// Optional terms, off unless system/sphSchemes switches them on: the transport velocity of
// Adami, Hu & Adams (2013), the density diffusion of Molteni & Colagrossi (2009) and XSPH (seed
// eq. 22; listed also because the transport velocity's rates extend XSPH's). Switched off, they
// cost a well-predicted branch per pair each: +5% on the ghost-wall tutorial against the Model
// without them (median of 5 paired runs, 4-12%; benchmarks/modelCost/results/modelCost.md).
// No body force: it is not in this binary.
#pragma once

#include "sph/boundary/BoundaryParticles.hpp"
#include "sph/boundary/GhostWalls.hpp"
#include "sph/boundary/WallChoice.hpp"
#include "sph/eos/Tait.hpp"
#include "sph/integrators/IntegratorChoice.hpp"
#include "sph/integrators/Leapfrog.hpp"
#include "sph/integrators/PredictorCorrector.hpp"
#include "sph/kernels/CubicSpline.hpp"
#include "sph/terms/ContinuityEquation.hpp"
#include "sph/terms/DensityDiffusion.hpp"
#include "sph/terms/MorrisViscosity.hpp"
#include "sph/terms/PressureGradient.hpp"
#include "sph/terms/TermList.hpp"
#include "sph/terms/TransportVelocity.hpp"
#include "sph/terms/XsphCorrection.hpp"

struct CouetteModel
{
    static constexpr int dim = 2;
    using Kernel = sph::kernels::CubicSpline<dim>;
    using Eos = sph::eos::Tait;
    using Terms = sph::terms::TermList<sph::terms::ContinuityEquation,
                                       sph::terms::DensityDiffusion,
                                       sph::terms::PressureGradient,
                                       sph::terms::MorrisViscosity,
                                       sph::terms::XsphCorrection,
                                       sph::terms::TransportVelocity>;
    // wallModel ghostParticles (seed §4.1, the default) or boundaryParticles (§4.2)
    using Boundary = sph::boundary::WallChoice<sph::boundary::GhostWalls<dim>,
                                               sph::boundary::BoundaryParticles<dim>>;
    // timeIntegration predictorCorrector (seed §4, the default) or leapfrog (one evaluation a step)
    using Integrator = sph::integrators::IntegratorChoice<sph::integrators::PredictorCorrector<dim>,
                                                          sph::integrators::Leapfrog<dim>>;
};
