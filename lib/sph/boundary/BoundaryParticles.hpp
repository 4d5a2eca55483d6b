// BoundaryParticles: rigid walls made of fixed particles, seed paper §4.2 (Monaghan & Kajtar
// style dummy layers as the seed describes them, ref. [11]). Interface particles sit on the
// wall surface and keep rho0; wall particles fill the kernel support behind it and evolve their
// density (and so pressure) by the continuity equation and the equation of state, which is what
// pushes the fluid back. All have zero velocity (static walls): the viscous term sees a no-slip
// wall. They take part in every sum as ordinary neighbours; nothing is regenerated per step.
// The particles themselves are made by the scene's generator (e.g. setups/DamBreak); this class
// only knows where the wall surfaces are, to tell when a fluid particle has crossed one.
//
// Usage (system/sphSchemes):  wallModel boundaryParticles;
#pragma once

#include "sph/boundary/GhostWalls.hpp"
#include "sph/particles/ParticleSet.hpp"

#include <vector>

namespace sph::boundary
{

template <int Dim>
class BoundaryParticles
{
public:
    static constexpr const char* name = "boundaryParticles";

    BoundaryParticles() = default;
    // 'surfaces': the wall surfaces as planes with the fluid on their 'fluidSide'.
    explicit BoundaryParticles(std::vector<PlaneWall<Dim>> surfaces) : surfaces_(std::move(surfaces)) {}

    // Nothing to rebuild: boundary particles are ordinary (fixed) particles of the set.
    void update(ParticleSet<Dim>&, Real) const {}

    // True if x lies behind any wall surface.
    bool crossed(const Vec<Dim>& x) const { return behindAnyWall(surfaces_, x); }

    const std::vector<PlaneWall<Dim>>& surfaces() const { return surfaces_; }

private:
    std::vector<PlaneWall<Dim>> surfaces_;
};

} // namespace sph::boundary
