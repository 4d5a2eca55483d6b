// oscillatingPlateSPH: a clamped plate vibrating in its first bending mode, the analytic check
// of the elastic solid model (Gray, Monaghan & Swift 2001 §6.1): the period of the tip's
// motion against thin-plate theory.
#include "OscillatingPlateModel.hpp"

#include "sph/setups/RunOscillatingPlate.hpp"

int main(int argc, char** argv)
{
    return sph::setups::runOscillatingPlate<OscillatingPlateModel>(
        argc, argv, "oscillatingPlateSPH",
        "Cantilever plate in its first bending mode (SPH elastic solid), period against thin-plate\n"
        "theory. Reads system/controlDict, system/sphSchemes, constant/solidProperties,\n"
        "constant/plateProperties.");
}
