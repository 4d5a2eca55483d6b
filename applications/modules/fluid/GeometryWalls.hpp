// GeometryWalls<Dim>: fluidSPH's walls, the boundary particles of seed §4.2
// (boundary/BoundaryParticles.hpp) with one more system/sphSchemes entry, which the scenes
// built in C++ decide for themselves (the channels and the periodic hill switch it on):
//   wallSuction  no;   // yes: wall-layer particles may pull as well as push (their pressure is
//                      // not floored at p0), for walls that are always wetted (a duct, a closed
//                      // channel), where the floor makes walls repulsive wherever the flow's
//                      // pressure dips below p0; no (default): floored, for free-surface flows
#pragma once

#include "sph/boundary/BoundaryParticles.hpp"

#include <string>
#include <vector>

namespace sph::modules
{

template <int Dim>
class GeometryWalls : public boundary::BoundaryParticles<Dim>
{
public:
    using boundary::BoundaryParticles<Dim>::BoundaryParticles;
    static std::vector<std::string> keywords()
    {
        auto keys = boundary::BoundaryParticles<Dim>::keywords();
        keys.push_back("wallSuction");
        return keys;
    }
};

} // namespace sph::modules
