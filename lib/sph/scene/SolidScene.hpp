// SolidScene<Model>: the elastic solid of the seed paper §2.2 with the stabilising terms of §3,
// the Scene of a Model with the elastic-solid material (scene/Scene.hpp,
// materials/ElasticSolid.hpp).
#pragma once

#include "sph/materials/ElasticSolid.hpp"
#include "sph/scene/Scene.hpp"

namespace sph
{

template <class Model>
using SolidScene = Scene<Model, materials::ElasticSolid<Model>>;

} // namespace sph
