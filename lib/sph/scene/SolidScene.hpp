// SolidScene<Model>: the elastic solid of the seed paper §2.2 with the stabilising terms of §3,
// the Scene of a Model with the elastic-solid material (scene/Scene.hpp,
// materials/ElasticSolid.hpp).
// SolidModel<Dim, Walls>: a solid application's Model, the seed's elastic solid: cubic B-spline
// kernel (eq. 1), the linear equation of state (12)-(13), continuity (3), the momentum equation
// (9) with sigma = -p I + S (10), the SPH velocity gradient and the Jaumann rate of Hooke's law
// (11), artificial viscosity (16-17, entering (15) as -Pi delta), the artificial stress in
// principal axes (18, 20, 21) and XSPH (22), the stabilising terms switched per case in
// system/sphSchemes; predictor-corrector time integration of x, v, rho and S (§4).
#pragma once

#include "sph/eos/LinearSolid.hpp"
#include "sph/integrators/PredictorCorrector.hpp"
#include "sph/kernels/CubicSpline.hpp"
#include "sph/materials/ElasticSolid.hpp"
#include "sph/scene/Scene.hpp"
#include "sph/terms/ArtificialViscosity.hpp"
#include "sph/terms/ContinuityEquation.hpp"
#include "sph/terms/HookeJaumannRate.hpp"
#include "sph/terms/SolidArtificialStress.hpp"
#include "sph/terms/SolidMomentum.hpp"
#include "sph/terms/TermList.hpp"
#include "sph/terms/VelocityGradient.hpp"
#include "sph/terms/XsphCorrection.hpp"

namespace sph
{

template <class Model>
using SolidScene = Scene<Model, materials::ElasticSolid<Model>>;

template <int Dim, class Walls>
struct SolidModel
{
    static constexpr int dim = Dim;
    using Kernel = kernels::CubicSpline<Dim>;
    using Eos = eos::LinearSolid;
    using Terms = terms::TermList<terms::ContinuityEquation, terms::SolidMomentum,
                                  terms::VelocityGradient, terms::ArtificialViscosity,
                                  terms::SolidArtificialStress, terms::XsphCorrection,
                                  terms::HookeJaumannRate>;
    using Boundary = Walls;
    using Integrator = integrators::PredictorCorrector<Dim>;
};

} // namespace sph
