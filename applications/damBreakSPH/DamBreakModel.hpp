// DamBreakModel: the physics damBreakSPH is compiled with (seed paper §2.1, §3, §4.2, §5):
// cubic B-spline kernel, Tait equation of state (p0 = 0: free surface), continuity (3),
// pressure (5), Morris viscosity (6), artificial viscosity (16-17), artificial stress for the
// fluid (18, 19, 21), XSPH (22), gravity as the body force, fixed boundary particles (§4.2),
// predictor-corrector time integration. The stabilising terms are switched on or off (and
// their coefficients set) per case in system/sphSchemes.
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
#include "sph/terms/XsphCorrection.hpp"

struct DamBreakModel
    : sph::FluidModel<2,
                      sph::terms::TermList<sph::terms::ContinuityEquation,
                                           sph::terms::DensityDiffusion,
                                           sph::terms::PressureGradient,
                                           sph::terms::MorrisViscosity,
                                           sph::terms::ArtificialViscosity,
                                           sph::terms::ArtificialStress,
                                           sph::terms::XsphCorrection, sph::terms::BodyForce<2>>,
                      sph::boundary::BoundaryParticles<2>>
{
    // Besides the scene's, walls' and terms' entries of system/sphSchemes: open sides
    // (setups/FluidRunSettings.hpp), for a free surface that may leave the domain.
    static std::vector<std::string> keywords() { return {"openSides"}; }
};
