// Example of a new application (lib/sph/README.md): plane Poiseuille flow through a porous
// medium: poiseuilleSPH's physics plus the LinearDrag term, run by the channel-flow module.
#include "LinearDrag.hpp"
#include "poiseuilleSPH/PoiseuilleModel.hpp"

#include "modules/channelFlow/ChannelFlow.hpp"
#include "sph/setups/SolverModule.hpp"

struct DragChannelModel : PoiseuilleModel
{
    using Terms = sph::terms::TermList<sph::terms::ContinuityEquation, sph::terms::PressureGradient,
                                       sph::terms::MorrisViscosity, LinearDrag,
                                       sph::terms::BodyForce<dim>>;
};

int main(int argc, char** argv)
{
    return sph::setups::runModule<sph::modules::ChannelFlow<DragChannelModel>>(
        argc, argv, "dragChannelSPH", "Poiseuille flow with a linear drag (an example application).",
        sph::modules::ChannelDrive::BodyForce);
}
