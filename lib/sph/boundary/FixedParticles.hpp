// FixedParticles: a solid held by some of its own particles (ParticleType::SolidFixed): they
// stay where they are with zero velocity, while their density and stress evolve like any other
// solid particle's, so the clamp transmits force and moment to the free part (the clamped end of
// the oscillating plate; SPHinXsys' and PySPH's oscillating beams do the same). Nothing is
// generated before a force evaluation and no position counts as behind a wall.
// NoWalls: a scene without any boundary (the colliding rings in free space).
//
// Usage (system/sphSchemes):  wallModel fixedParticles;   // or: wallModel none;
#pragma once

#include <string>
#include <vector>

#include "sph/particles/ParticleSet.hpp"

namespace sph::boundary
{

template <int Dim>
class FixedParticles
{
public:
    static constexpr const char* name = "fixedParticles";
    // The system/sphSchemes entries this wall treatment reads (besides wallModel).
    static std::vector<std::string> keywords() { return {}; }
    void update(ParticleSet<Dim>&, Real) const {}
    bool crossed(const Vec<Dim>&) const { return false; }
};

template <int Dim>
class NoWalls
{
public:
    static constexpr const char* name = "none";
    // The system/sphSchemes entries this wall treatment reads (besides wallModel).
    static std::vector<std::string> keywords() { return {}; }
    void update(ParticleSet<Dim>&, Real) const {}
    bool crossed(const Vec<Dim>&) const { return false; }
};

} // namespace sph::boundary
