// PoiseuilleModel: the physics poiseuilleSPH is compiled with (seed paper §2.1, §4, §5.1): as
// CouetteModel (the same optional terms and the same two wall treatments, both walls at rest)
// plus a uniform body force, the pressure-gradient surrogate driving the flow.
#pragma once

#include "modules/channelFlow/ChannelWalls.hpp"
#include "sph/scene/FluidScene.hpp"
#include "sph/terms/BodyForce.hpp"
#include "sph/terms/ContinuityEquation.hpp"
#include "sph/terms/DensityDiffusion.hpp"
#include "sph/terms/MorrisViscosity.hpp"
#include "sph/terms/PressureGradient.hpp"
#include "sph/terms/TermList.hpp"
#include "sph/terms/TransportVelocity.hpp"
#include "sph/terms/XsphCorrection.hpp"

struct PoiseuilleModel
    : sph::FluidModel<2,
                      sph::terms::TermList<sph::terms::ContinuityEquation,
                                           sph::terms::DensityDiffusion,
                                           sph::terms::PressureGradient,
                                           sph::terms::MorrisViscosity,
                                           sph::terms::XsphCorrection,
                                           sph::terms::TransportVelocity,
                                           sph::terms::BodyForce<2>>,
                      sph::modules::ChannelWalls>
{
};
