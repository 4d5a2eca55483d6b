// OscillatingPlateModel: the physics oscillatingPlateSPH is compiled with: the seed's elastic
// solid of ringCollisionSPH (sph::SolidModel, scene/SolidScene.hpp), held by fixed particles
// (the clamp), and, chosen per case by 'solidFormulation totalLagrangian;' in
// system/sphSchemes, the total-Lagrangian solid (solid/TotalLagrangianScene.hpp), which is
// stepped by kick-drift-kick: 'timeIntegration leapfrog;'.
// The updated-Lagrangian scene always integrates with the predictor-corrector; the word
// leapfrog is offered for the total-Lagrangian solid only (the module refuses it otherwise).
#pragma once

#include "sph/boundary/FixedParticles.hpp"
#include "sph/scene/SolidScene.hpp"

#include <string>
#include <vector>

struct OscillatingPlateModel : sph::SolidModel<2, sph::boundary::FixedParticles<2>>
{
    struct Integrator : sph::integrators::PredictorCorrector<2>
    {
        static std::vector<std::string> names() { return {"predictorCorrector", "leapfrog"}; }
    };
    // system/sphSchemes entries of the model itself (scene/ModelCheck.hpp)
    static std::vector<std::string> keywords() { return {"solidFormulation"}; }
};
