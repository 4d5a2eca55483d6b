// FieldView: raw pointers to the particle fields, taken once before a neighbour loop so the
// hot loop reads plain arrays (no vector bounds logic, no indirection through the set).
#pragma once

#include "sph/core/Types.hpp"
#include "sph/particles/ParticleSet.hpp"

namespace sph::terms
{

template <int Dim>
struct FieldView
{
    const Vec<Dim>* x;
    const Vec<Dim>* v;
    const Real* rho;
    const Real* p;
    const Real* m;
    const int* type;
    std::size_t realCount;
    const Vec<Dim>* ghostViscousVelocity;
    const Real* wallDistance;  // nullptr unless the scene's walls provide it
    // v~ - v of every particle (ghosts and walls: 0) where the scene moves its particles with a
    // transport velocity (TransportVelocity), else nullptr.
    const Vec<Dim>* transportOffset = nullptr;

    explicit FieldView(const ParticleSet<Dim>& ps)
        : x(ps.x.data()), v(ps.v.data()), rho(ps.rho.data()), p(ps.p.data()), m(ps.m.data()),
          type(ps.type.data()), realCount(ps.realCount()),
          ghostViscousVelocity(ps.ghostViscousVelocity.data()),
          wallDistance(ps.wallDistance.empty() ? nullptr : ps.wallDistance.data())
    {
    }

    // The velocity of j as viscous terms see it: its own for a real particle, the no-slip
    // mirror velocity for a ghost.
    const Vec<Dim>& viscousVelocity(std::size_t j) const
    {
        return j < realCount ? v[j] : ghostViscousVelocity[j - realCount];
    }
};

} // namespace sph::terms
