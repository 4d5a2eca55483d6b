// SolidSPHModel<Dim>: the physics solidSPH is compiled with, in 2D and 3D: the seed paper's
// elastic solid (sph::SolidModel, scene/SolidScene.hpp: cubic B-spline, the linear equation of
// state (12)-(13), continuity (3), the solid's momentum equation (9), the velocity gradient
// (standard or kernelCorrected) and the Jaumann rate of Hooke's law (11), artificial viscosity
// (16)-(17), the artificial stress in principal axes (18, 20, 21), XSPH (22),
// predictor-corrector), each stabilising term off unless system/sphSchemes switches it on; the
// walls of the rings (none: bodies in free space) and of the plate (fixedParticles: a clamp
// made of the solid's own particles), one chosen per case by 'wallModel'; 'solidFormulation
// totalLagrangian;' with 'timeIntegration leapfrog;' runs the total-Lagrangian solid instead
// (modules/solid/Solid.hpp).
#pragma once

#include "sph/boundary/FixedParticles.hpp"
#include "sph/boundary/WallChoice.hpp"
#include "sph/scene/SolidScene.hpp"

#include <string>
#include <vector>

template <int Dim>
struct SolidSPHModel
    : sph::SolidModel<Dim, sph::boundary::WallChoice<sph::boundary::NoWalls<Dim>,
                                                     sph::boundary::FixedParticles<Dim>>>
{
    // 'leapfrog' is the total-Lagrangian solid's kick-drift-kick (modules/solid refuses it for
    // the updated-Lagrangian scene, which always integrates with the predictor-corrector).
    struct Integrator : sph::integrators::PredictorCorrector<Dim>
    {
        static std::vector<std::string> names() { return {"predictorCorrector", "leapfrog"}; }
    };
    // system/sphSchemes entries of the model itself (scene/ModelCheck.hpp)
    static std::vector<std::string> keywords() { return {"solidFormulation"}; }
};
