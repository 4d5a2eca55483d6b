// ringCollisionSPH: two rubber rings collide and rebound (seed paper §5; Monaghan 2000; Gray,
// Monaghan & Swift 2001): the elastic solid model with artificial viscosity, the solid's
// artificial stress (principal axes) and XSPH.
#include "RingCollisionModel.hpp"

#include "modules/ringCollision/RingCollision.hpp"
#include "sph/setups/DecomposableModule.hpp"

int main(int argc, char** argv)
{
    return sph::setups::runDecomposableModule<sph::modules::RingCollision<RingCollisionModel>>(
        argc, argv, "ringCollisionSPH",
        "Collision of two elastic rings (SPH elastic solid: Jaumann-rate Hooke's law, artificial\n"
        "viscosity, artificial stress in principal axes, XSPH). Reads system/controlDict,\n"
        "system/sphSchemes, constant/solidProperties, constant/ringProperties.");
}
