// ChannelWalls: the wall treatments of the channel applications (couetteSPH, poiseuilleSPH), one
// chosen per case by wallModel: ghostParticles (seed §4.1, the default), mirror images of the
// fluid, or boundaryParticles (§4.2), fixed staggered rows behind each plate.
#pragma once

#include "sph/boundary/BoundaryParticles.hpp"
#include "sph/boundary/GhostWalls.hpp"
#include "sph/boundary/WallChoice.hpp"

namespace sph::modules
{

using ChannelWalls =
    boundary::WallChoice<boundary::GhostWalls<2>, boundary::BoundaryParticles<2>>;

} // namespace sph::modules
