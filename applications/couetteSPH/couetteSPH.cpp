// couetteSPH: start-up of plane Couette flow (seed paper §5.1, Fig. 1). Fluid at rest between
// two plates; at t = 0 the upper plate starts to slide at wallVelocity. Validated against the
// analytic series of Morris, Fox & Zhu (1997) in validation/couette.
#include "CouetteModel.hpp"

#include "sph/setups/RunChannelFlow.hpp"

int main(int argc, char** argv)
{
    return sph::setups::runChannelFlow<CouetteModel>(
        argc, argv, "couetteSPH", sph::setups::ChannelDrive::MovingPlate,
        "Start-up of plane Couette flow between a fixed and a sliding plate (weakly-compressible\n"
        "SPH, ghost-particle walls, periodic in x). Reads system/controlDict, system/sphSchemes,\n"
        "constant/transportProperties, constant/equationOfState, constant/channelProperties.");
}
