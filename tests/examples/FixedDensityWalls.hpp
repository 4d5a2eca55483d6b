// Example of a new material (lib/sph/README.md): the weakly-compressible fluid, but with every
// boundary particle at its initial density (no wall layer evolves by continuity), so the walls
// sum no pairs at all. A material says what its particles do; the scene asks it.
#pragma once

#include "sph/materials/WeaklyCompressibleFluid.hpp"

template <class Model>
struct FixedDensityWalls : sph::materials::WeaklyCompressibleFluid<Model>
{
    using Fluid = sph::materials::WeaklyCompressibleFluid<Model>;
    using Fluid::Fluid;
    bool evolvesDensity(const sph::ParticleSet<Model::dim>& ps, std::size_t i) const
    {
        return this->moves(ps, i);
    }
    sph::materials::PairSums pairSums(const sph::ParticleSet<Model::dim>& ps, std::size_t i) const
    {
        return this->moves(ps, i) ? sph::materials::PairSums::All : sph::materials::PairSums::None;
    }
};
