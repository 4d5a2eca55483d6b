// channelStabSPH: couetteSPH / poiseuilleSPH for the stability study (benchmarks/stability),
// built twice (couetteStabSPH, poiseuilleStabSPH). The same module (modules::ChannelFlow) and
// the same terms as the tutorial applications, plus two optional library terms the tutorial
// Models do not list, so that their effect on the high-Reynolds channel instability (seed paper
// §5.1) can be measured:  artificialViscosity { zeta1 ..; zeta2 ..; }  (seed eqs. 16-17),
// densityDiffusion delta  (Molteni & Colagrossi 2009), artificialStress { xi ..; n ..; }
// (seed eqs. 18-21), xsph epsilon (seed eq. 22) and transportVelocity { backgroundPressure ..; }
// (Adami, Hu & Adams 2013). With all absent (or off / 0) the program
// computes what the tutorial application computes.
#include "modules/channelFlow/ChannelFlow.hpp"
#include "sph/boundary/GhostWalls.hpp"
#include "sph/eos/Tait.hpp"
#include "sph/integrators/IntegratorChoice.hpp"
#include "sph/integrators/Leapfrog.hpp"
#include "sph/integrators/PredictorCorrector.hpp"
#include "sph/kernels/CubicSpline.hpp"
#include "sph/setups/SolverModule.hpp"
#include "sph/terms/ArtificialStress.hpp"
#include "sph/terms/ArtificialViscosity.hpp"
#include "sph/terms/BodyForce.hpp"
#include "sph/terms/ContinuityEquation.hpp"
#include "sph/terms/DensityDiffusion.hpp"
#include "sph/terms/MorrisViscosity.hpp"
#include "sph/terms/PressureGradient.hpp"
#include "sph/terms/TermList.hpp"
#include "sph/terms/TransportVelocity.hpp"
#include "sph/terms/XsphCorrection.hpp"

struct ChannelStabModel
{
    static constexpr int dim = 2;
    using Kernel = sph::kernels::CubicSpline<dim>;
    using Eos = sph::eos::Tait;
#ifdef STAB_POISEUILLE
    using Terms = sph::terms::TermList<sph::terms::ContinuityEquation,
                                       sph::terms::DensityDiffusion,
                                       sph::terms::PressureGradient,
                                       sph::terms::MorrisViscosity,
                                       sph::terms::ArtificialViscosity,
                                       sph::terms::ArtificialStress,
                                       sph::terms::XsphCorrection,
                                       sph::terms::TransportVelocity,
                                       sph::terms::BodyForce<dim>>;
#else
    using Terms = sph::terms::TermList<sph::terms::ContinuityEquation,
                                       sph::terms::DensityDiffusion,
                                       sph::terms::PressureGradient,
                                       sph::terms::MorrisViscosity,
                                       sph::terms::ArtificialViscosity,
                                       sph::terms::ArtificialStress,
                                       sph::terms::XsphCorrection,
                                       sph::terms::TransportVelocity>;
#endif
    using Boundary = sph::boundary::GhostWalls<dim>;
    using Integrator = sph::integrators::IntegratorChoice<sph::integrators::PredictorCorrector<dim>,
                                                          sph::integrators::Leapfrog<dim>>;
};

int main(int argc, char** argv)
{
#ifdef STAB_POISEUILLE
    return sph::setups::runModule<sph::modules::ChannelFlow<ChannelStabModel>>(
        argc, argv, "poiseuilleSPH",
        "poiseuilleSPH plus optional artificialViscosity and densityDiffusion (stability study).",
        sph::modules::ChannelDrive::BodyForce);
#else
    return sph::setups::runModule<sph::modules::ChannelFlow<ChannelStabModel>>(
        argc, argv, "couetteSPH",
        "couetteSPH plus optional artificialViscosity and densityDiffusion (stability study).",
        sph::modules::ChannelDrive::MovingPlate);
#endif
}
