// RingCollisionModel: the physics ringCollisionSPH is compiled with (seed paper §2.2, §3, §5):
// the seed's elastic solid (sph::SolidModel, scene/SolidScene.hpp: continuity, the solid's
// momentum equation, the Jaumann rate of Hooke's law, artificial viscosity and stress, XSPH,
// predictor-corrector) and no walls: two rings in free space. 'solidFormulation' may be given
// in system/sphSchemes, as for the plate, but only as updatedLagrangian (RingCollision refuses
// the total-Lagrangian solid, which has no contact between bodies).
#pragma once

#include "sph/boundary/FixedParticles.hpp"
#include "sph/scene/SolidScene.hpp"

#include <string>
#include <vector>

struct RingCollisionModel : sph::SolidModel<2, sph::boundary::NoWalls<2>>
{
    // system/sphSchemes entries of the model itself (scene/ModelCheck.hpp)
    static std::vector<std::string> keywords() { return {"solidFormulation"}; }
};
