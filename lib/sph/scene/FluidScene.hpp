// FluidScene<Model>: the weakly-compressible fluid of the seed paper §2.1, the Scene of a Model
// with the fluid material (scene/Scene.hpp, materials/WeaklyCompressibleFluid.hpp).
// FluidModel<Dim, Terms, Walls>: a fluid application's Model with the seed's choices for what it
// does not name: the cubic B-spline kernel (eq. 1), the Tait equation of state (eq. 4) and the
// predictor-corrector (§4), or per case 'timeIntegration leapfrog;'. An application states only
// its terms and walls:
//   struct DamBreakModel : sph::FluidModel<2, TermList<...>, boundary::BoundaryParticles<2>> {};
#pragma once

#include "sph/eos/Tait.hpp"
#include "sph/integrators/IntegratorChoice.hpp"
#include "sph/integrators/Leapfrog.hpp"
#include "sph/integrators/PredictorCorrector.hpp"
#include "sph/kernels/CubicSpline.hpp"
#include "sph/materials/WeaklyCompressibleFluid.hpp"
#include "sph/scene/Scene.hpp"

namespace sph
{

template <class Model>
using FluidScene = Scene<Model, materials::WeaklyCompressibleFluid<Model>>;

template <int Dim, class TermList, class Walls>
struct FluidModel
{
    static constexpr int dim = Dim;
    using Kernel = kernels::CubicSpline<Dim>;
    using Eos = eos::Tait;
    using Terms = TermList;
    using Boundary = Walls;
    using Integrator = integrators::IntegratorChoice<integrators::PredictorCorrector<Dim>,
                                                     integrators::Leapfrog<Dim>>;
};

} // namespace sph
