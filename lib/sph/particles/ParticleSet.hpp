// ParticleSet: structure-of-arrays storage of all particles of a scene, one contiguous array
// per field (no particle class), so hot loops stream through memory.
//
// Layout: real particles [0, realCount()) -- fluid, then fixed wall/boundary particles --
// followed by ghost particles [realCount(), size()), which boundary conditions regenerate
// before every force evaluation and which are never integrated.
//
// Optional fields (XSPH velocity, deviatoric stress, ...) live in the terms/scenes that need
// them, so a scene that does not list such a term never allocates them.
#pragma once

#include "sph/core/MemoryUse.hpp"
#include "sph/core/Types.hpp"

#include <cstdint>
#include <vector>

namespace sph
{

enum class ParticleType : int
{
    Fluid = 0,
    Wall = 1,           // fixed boundary particle of a wall layer: density evolves (seed §4.2)
    Ghost = 2,          // mirror image of a fluid particle across a wall (seed §4.1)
    WallInterface = 3,  // fixed boundary particle on the wall surface: density stays rho0
    Solid = 4,          // elastic solid particle (SolidScene): moves, density and stress evolve
    SolidFixed = 5      // solid particle held in place (a clamp): density and stress evolve
};

template <int Dim>
class ParticleSet
{
public:
    std::vector<Vec<Dim>> x;     // position
    std::vector<Vec<Dim>> v;     // velocity
    std::vector<Real> rho;       // density
    std::vector<Real> p;         // pressure
    std::vector<Real> m;         // mass
    std::vector<int> type;       // ParticleType
    std::vector<std::int64_t> id;  // stable identity, survives reordering; ghosts: -1 - source
    // Ghosts only (index k = ghost realCount() + k): the velocity viscous terms see, which for a
    // no-slip mirror differs from the ghost's kinematic velocity v (see GhostWalls).
    std::vector<Vec<Dim>> ghostViscousVelocity;
    // Optional (empty unless the scene's walls provide it), real particles only: the distance
    // from the nearest wall surface, of a fluid particle in front of it and of a boundary
    // particle behind it; for the extrapolated no-slip of MorrisViscosity.
    std::vector<Real> wallDistance;

    std::size_t size() const { return x.size(); }
    std::size_t realCount() const { return realCount_; }
    std::size_t ghostCount() const { return size() - realCount_; }

    // Append a real particle (only before any ghost exists).
    void addReal(const Vec<Dim>& pos, const Vec<Dim>& vel, Real density, Real mass,
                 ParticleType t)
    {
        push(pos, vel, density, 0.0, mass, t, static_cast<std::int64_t>(realCount_));
        ++realCount_;
    }

    // Append a ghost; 'source' is the index of the real particle it mirrors. 'vel' is how the
    // ghost moves (continuity, artificial viscosity), 'viscousVel' what viscous terms see.
    void addGhost(const Vec<Dim>& pos, const Vec<Dim>& vel, const Vec<Dim>& viscousVel,
                  std::size_t source)
    {
        push(pos, vel, rho[source], p[source], m[source], ParticleType::Ghost,
             -1 - static_cast<std::int64_t>(source));
        ghostViscousVelocity.push_back(viscousVel);
    }

    // Replace the whole set by these real particles (a restart from a checkpoint); no ghosts.
    void assignReal(std::vector<Vec<Dim>> pos, std::vector<Vec<Dim>> vel, std::vector<Real> density,
                    std::vector<Real> pressure, std::vector<Real> mass, std::vector<int> types,
                    std::vector<std::int64_t> ids)
    {
        x = std::move(pos);
        v = std::move(vel);
        rho = std::move(density);
        p = std::move(pressure);
        m = std::move(mass);
        type = std::move(types);
        id = std::move(ids);
        ghostViscousVelocity.clear();
        wallDistance.clear();
        realCount_ = x.size();
    }

    // The fields as allocated (ghost slots included), for the "Memory" line of the log.
    MemoryGroup memoryUse(const std::string& group = "particles") const
    {
        MemoryGroup g{group, {}};
        g.add("x", x);
        g.add("v", v);
        g.add("rho", rho);
        g.add("p", p);
        g.add("m", m);
        g.add("type", type);
        g.add("id", id);
        g.add("ghostViscousVelocity", ghostViscousVelocity);
        g.add("wallDistance", wallDistance);
        return g;
    }

    // Copy the real particles of 'other' into this set, reusing its storage (no ghosts).
    void copyRealFrom(const ParticleSet& other)
    {
        copyStepStateFrom(other);
        const std::size_t n = other.realCount_;
        m.assign(other.m.begin(), other.m.begin() + n);
        type.assign(other.type.begin(), other.type.begin() + n);
        id.assign(other.id.begin(), other.id.begin() + n);
    }

    // The fields a time step changes, of the real particles of 'other', into this set's storage
    // (no ghosts): x, v, rho, p and wallDistance (which the walls recompute from x). The mass,
    // type and id, which a step leaves as they are, stay empty: withConstantsOf completes the
    // set from the particles the step moved (BlowUpGuard's last good state, 20 bytes a particle
    // fewer in 2D than a whole copy).
    void copyStepStateFrom(const ParticleSet& other)
    {
        const std::size_t n = other.realCount_;
        x.assign(other.x.begin(), other.x.begin() + n);
        v.assign(other.v.begin(), other.v.begin() + n);
        rho.assign(other.rho.begin(), other.rho.begin() + n);
        p.assign(other.p.begin(), other.p.begin() + n);
        m.clear();
        type.clear();
        id.clear();
        ghostViscousVelocity.clear();
        wallDistance = other.wallDistance;
        realCount_ = n;
    }

    // This step state (copyStepStateFrom) with the mass, type and id of 'constants', which holds
    // the same real particles in the same order (the set after the step): a whole set again.
    ParticleSet withConstantsOf(const ParticleSet& constants) const
    {
        ParticleSet whole = *this;
        const std::size_t n = realCount_;
        whole.m.assign(constants.m.begin(), constants.m.begin() + n);
        whole.type.assign(constants.type.begin(), constants.type.begin() + n);
        whole.id.assign(constants.id.begin(), constants.id.begin() + n);
        return whole;
    }

    void clearGhosts()
    {
        resizeAll(realCount_);
        ghostViscousVelocity.clear();
    }

    // Reorder the real particles so that new index k holds old index order[k]
    // (order is a permutation of [0, realCount()), of any unsigned index type: a cell list's
    // sorted index is 32-bit). Ghosts must have been cleared.
    template <class Index>
    void permuteReal(const std::vector<Index>& order)
    {
        permuteField(x, order);
        permuteField(v, order);
        permuteField(rho, order);
        permuteField(p, order);
        permuteField(m, order);
        permuteField(type, order);
        permuteField(id, order);
        if (!wallDistance.empty()) permuteField(wallDistance, order);
    }

    // Keep the first n real particles only (after a permuteReal that put the ones to drop
    // last: Scene::removeReal). Ghosts must have been cleared.
    void truncateReal(std::size_t n)
    {
        resizeAll(n);
        if (wallDistance.size() > n) wallDistance.resize(n);
        realCount_ = n;
    }

    template <class T, class Index>
    static void permuteField(std::vector<T>& field, const std::vector<Index>& order)
    {
        std::vector<T> sorted(field.size());
        for (std::size_t k = 0; k < order.size(); ++k) sorted[k] = field[order[k]];
        for (std::size_t k = order.size(); k < field.size(); ++k) sorted[k] = field[k];
        field.swap(sorted);
    }

private:
    void push(const Vec<Dim>& pos, const Vec<Dim>& vel, Real density, Real pressure, Real mass,
              ParticleType t, std::int64_t identity)
    {
        x.push_back(pos);
        v.push_back(vel);
        rho.push_back(density);
        p.push_back(pressure);
        m.push_back(mass);
        type.push_back(static_cast<int>(t));
        id.push_back(identity);
    }

    void resizeAll(std::size_t n)
    {
        x.resize(n);
        v.resize(n);
        rho.resize(n);
        p.resize(n);
        m.resize(n);
        type.resize(n);
        id.resize(n);
    }

    std::size_t realCount_ = 0;
};

} // namespace sph
