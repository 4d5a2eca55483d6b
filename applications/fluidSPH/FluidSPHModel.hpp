// FluidSPHModel<Dim>: the physics fluidSPH is compiled with, in 2D and 3D: the seed paper's
// weakly-compressible fluid (§2.1: cubic B-spline kernel, Tait equation of state, continuity (3),
// pressure (5), Morris viscosity (6), gravity as the body force, predictor-corrector or
// leapfrog) with boundary-particle walls (§4.2), and every optional fluid term of lib/sph/terms,
// each off unless the case's system/sphSchemes switches it on: density diffusion (Molteni &
// Colagrossi 2009), artificial viscosity (16-17), artificial stress (18, 19, 21), XSPH (22), the
// transport velocity (Adami et al. 2013). A term that is off returns before any arithmetic
// (density diffusion, transport velocity) or adds an exact zero (artificial viscosity), and the
// kernel value W(r) is skipped while XSPH and artificial stress are both off.
// The order is damBreakSPH's (DamBreakModel) with the two extra terms where, off, they change no
// sum: a geometryDict dam break runs bit for bit as damBreakSPH runs it.
#pragma once

#include "modules/fluid/GeometryWalls.hpp"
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

template <int Dim>
struct FluidSPHModel
    : sph::FluidModel<Dim,
                      sph::terms::TermList<sph::terms::ContinuityEquation,
                                           sph::terms::DensityDiffusion,
                                           sph::terms::PressureGradient,
                                           sph::terms::MorrisViscosity,
                                           sph::terms::ArtificialViscosity,
                                           sph::terms::ArtificialStress,
                                           sph::terms::XsphCorrection,
                                           sph::terms::TransportVelocity,
                                           sph::terms::BodyForce<Dim>>,
                      sph::modules::GeometryWalls<Dim>>
{
    // Besides the scene's, walls' and terms' entries of system/sphSchemes: open sides
    // (setups/FluidRunSettings.hpp), for a free surface that may leave the domain.
    static std::vector<std::string> keywords() { return {"openSides"}; }
};
