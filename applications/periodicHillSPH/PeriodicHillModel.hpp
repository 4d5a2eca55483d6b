// PeriodicHillModel: the physics periodicHillSPH is compiled with (seed paper §2.1, §3, §4.2, §5):
// cubic B-spline kernel, Tait equation of state, continuity (3), pressure (5), Morris viscosity
// (6), the controlled body force that drives the flow, fixed boundary particles on the curved
// hill wall and the flat top (§4.2), predictor-corrector (§4) or leapfrog time integration, and
// as optional terms (on or off per case in system/sphSchemes):
//  - the transport velocity of Adami, Hu & Adams (2013), on in the tutorial: a background
//    pressure that acts on the particles' motion only keeps them evenly spaced and off the walls
//    where the flow's pressure is negative (over the crest). A background pressure in the
//    equation of state did the same but made the particle lattice resist shear, which shortened
//    the recirculation bubble by a third (validation/periodicHill/README.md);
//  - the density diffusion of Molteni & Colagrossi (2009), not in the seed: it damps the
//    acoustic noise of the start without the shear viscosity artificial viscosity adds;
//  - artificial viscosity (16-17), the fluid artificial stress (18, 19, 21) and XSPH (22): off in
//    the tutorial (before the transport velocity, the artificial stress in wall pairs held the
//    fluid off the crest's wall).
#pragma once

#include "sph/boundary/BoundaryParticles.hpp"
#include "sph/scene/FluidScene.hpp"
#include "sph/terms/ArtificialStress.hpp"
#include "sph/terms/ArtificialViscosity.hpp"
#include "sph/terms/BodyForce.hpp"
#include "sph/terms/ContinuityEquation.hpp"
#include "sph/terms/DensityDiffusion.hpp"
#include "sph/terms/MorrisViscosity.hpp"
#include "sph/terms/PressureGradient.hpp"
#include "sph/terms/TermList.hpp"
#include "sph/terms/TransportVelocity.hpp"
#include "sph/terms/XsphCorrection.hpp"

struct PeriodicHillModel
    : sph::FluidModel<2,
                      sph::terms::TermList<sph::terms::ContinuityEquation,
                                           sph::terms::DensityDiffusion,
                                           sph::terms::PressureGradient,
                                           sph::terms::MorrisViscosity,
                                           sph::terms::ArtificialViscosity,
                                           sph::terms::ArtificialStress,
                                           sph::terms::XsphCorrection,
                                           sph::terms::TransportVelocity,
                                           sph::terms::BodyForce<2>>,
                      sph::boundary::BoundaryParticles<2>>
{
};
