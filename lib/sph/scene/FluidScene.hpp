// FluidScene<Model>: the weakly-compressible fluid of the seed paper §2.1, the Scene of a Model
// with the fluid material (scene/Scene.hpp, materials/WeaklyCompressibleFluid.hpp).
#pragma once

#include "sph/materials/WeaklyCompressibleFluid.hpp"
#include "sph/scene/Scene.hpp"

namespace sph
{

template <class Model>
using FluidScene = Scene<Model, materials::WeaklyCompressibleFluid<Model>>;

} // namespace sph
