// solidSPH: the general elastic-solid solver, 2D or 3D as the case's constant/geometryDict says
// (`dimensions 2;` or `3;`): elastic bodies from its solid regions (each with its own initial
// velocity; `fixed yes;` regions are a clamp), the material from constant/solidProperties (as
// ringCollisionSPH's), the stabilising terms and the walls (none or fixedParticles) chosen in
// system/sphSchemes (SolidSPHModel). -dryRun builds and writes the particles and stops.
#include "SolidSPHModel.hpp"

#include "modules/solid/Solid.hpp"
#include "sph/io/ArgList.hpp"
#include "sph/setups/DecomposableModule.hpp"

int main(int argc, char** argv)
{
    sph::io::ArgList::allowDryRun();
    return sph::setups::runDecomposableModule<sph::modules::SolidInDimension<SolidSPHModel>>(
        argc, argv, "solidSPH",
        "Elastic solids in 2D or 3D with their particles from constant/geometryDict (solid\n"
        "regions, each with its initial velocity; fixed regions as a clamp): collisions,\n"
        "vibrations. Reads system/controlDict, system/sphSchemes, constant/geometryDict,\n"
        "constant/solidProperties.");
}
