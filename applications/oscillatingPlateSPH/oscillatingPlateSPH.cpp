// oscillatingPlateSPH: a clamped plate vibrating in its first bending mode, the analytic check
// of the elastic solid model (Gray, Monaghan & Swift 2001 §6.1): the period of the tip's
// motion against thin-plate theory.
#include "OscillatingPlateModel.hpp"

#include "modules/oscillatingPlate/OscillatingPlate.hpp"
#include "sph/setups/SolverModule.hpp"

int main(int argc, char** argv)
{
    return sph::setups::runModule<sph::modules::OscillatingPlate<OscillatingPlateModel>>(
        argc, argv, "oscillatingPlateSPH",
        "Cantilever plate in its first bending mode (SPH elastic solid), period against thin-plate\n"
        "theory. Reads system/controlDict, system/sphSchemes, constant/solidProperties,\n"
        "constant/plateProperties.");
}
