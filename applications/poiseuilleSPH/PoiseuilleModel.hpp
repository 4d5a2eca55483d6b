// PoiseuilleModel: the physics poiseuilleSPH is compiled with (seed paper §2.1, §4, §5.1): as
// CouetteModel (the same optional terms and the same two wall treatments, both walls at rest)
// plus a uniform body force, the pressure-gradient surrogate driving the flow.
#pragma once

#include "modules/channelFlow/ChannelPhysics.hpp"
#include "sph/scene/FluidScene.hpp"
#include "sph/terms/BodyForce.hpp"

struct PoiseuilleModel
    : sph::FluidModel<2, sph::modules::ChannelTerms<sph::terms::BodyForce<2>>,
                      sph::modules::ChannelWalls>
{
};
