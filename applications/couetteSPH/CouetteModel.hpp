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

#include "modules/channelFlow/ChannelPhysics.hpp"
#include "sph/scene/FluidScene.hpp"

struct CouetteModel
    : sph::FluidModel<2, sph::modules::ChannelTerms<>, sph::modules::ChannelWalls>
{
};
