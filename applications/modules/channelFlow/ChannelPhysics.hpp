// The physics the channel applications (couetteSPH, poiseuilleSPH) share:
//  - ChannelTerms<Extra...>: continuity (seed eq. 3), pressure (5) and Morris viscosity (6), and
//    as optional terms, off unless system/sphSchemes switches them on, the density diffusion of
//    Molteni & Colagrossi (2009), XSPH (22) and the transport velocity of Adami, Hu & Adams
//    (2013); then Extra (poiseuilleSPH's body force);
//  - ChannelWalls: one wall treatment per case (wallModel): ghostParticles (seed §4.1, the
//    default), mirror images of the fluid, or boundaryParticles (§4.2), fixed staggered rows
//    behind each plate.
#pragma once

#include "sph/boundary/BoundaryParticles.hpp"
#include "sph/boundary/GhostWalls.hpp"
#include "sph/boundary/WallChoice.hpp"
#include "sph/terms/ContinuityEquation.hpp"
#include "sph/terms/DensityDiffusion.hpp"
#include "sph/terms/MorrisViscosity.hpp"
#include "sph/terms/PressureGradient.hpp"
#include "sph/terms/TermList.hpp"
#include "sph/terms/TransportVelocity.hpp"
#include "sph/terms/XsphCorrection.hpp"

namespace sph::modules
{

template <class... Extra>
using ChannelTerms =
    terms::TermList<terms::ContinuityEquation, terms::DensityDiffusion, terms::PressureGradient,
                    terms::MorrisViscosity, terms::XsphCorrection, terms::TransportVelocity, Extra...>;

using ChannelWalls =
    boundary::WallChoice<boundary::GhostWalls<2>, boundary::BoundaryParticles<2>>;

} // namespace sph::modules
