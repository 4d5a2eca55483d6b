// RingCollisionModel: the physics ringCollisionSPH is compiled with (seed paper §2.2, §3, §5):
// the seed's elastic solid (sph::SolidModel, scene/SolidScene.hpp: continuity, the solid's
// momentum equation, the Jaumann rate of Hooke's law, artificial viscosity and stress, XSPH,
// predictor-corrector) and no walls: two rings in free space.
#pragma once

#include "sph/boundary/FixedParticles.hpp"
#include "sph/scene/SolidScene.hpp"

struct RingCollisionModel : sph::SolidModel<2, sph::boundary::NoWalls<2>>
{
};
