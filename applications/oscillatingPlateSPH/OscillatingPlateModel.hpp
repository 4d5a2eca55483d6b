// OscillatingPlateModel: the physics oscillatingPlateSPH is compiled with: the seed's elastic
// solid of ringCollisionSPH (sph::SolidModel, scene/SolidScene.hpp), held by fixed particles
// (the clamp).
#pragma once

#include "sph/boundary/FixedParticles.hpp"
#include "sph/scene/SolidScene.hpp"

struct OscillatingPlateModel : sph::SolidModel<2, sph::boundary::FixedParticles<2>>
{
};
