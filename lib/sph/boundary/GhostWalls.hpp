// GhostWalls: planar rigid walls represented by ghost (mirror) particles, seed paper §4.1
// (Libersky et al. 1993, ref. [1]). Before every force evaluation each fluid particle within
// the kernel support of a wall is reflected across it; the ghost carries the particle's mass,
// density and pressure.
//
// A ghost has two velocities, as Adami, Hu & Adams (2012, J. Comput. Phys. 231, 7057) separate
// them for wall particles:
//  - its kinematic velocity v: the velocity at which the mirror image really moves (tangential
//    component as the source's, normal component reversed). The continuity equation and the
//    artificial viscosity use it, so the density rate stays the time derivative of the actual
//    particle configuration;
//  - its viscous velocity 2 v_wall - v_source (the seed's "opposite velocity"), which the
//    viscous term uses: it makes the wall no-slip against its own velocity, so the moving
//    Couette plate works the same way as a fixed wall.
// Giving the ghost the no-slip velocity in the continuity equation too (the seed's literal
// reading) makes near-wall density, and so pressure, oscillate as particle rows slide past
// their mirror rows, which do not move the way that velocity says: the "pressure waves from
// the boundary" the seed reports (§5.1). validation/poiseuille measures both.
// Near a corner of two walls the double reflection is added too, so corners are closed.
// Ghosts are never integrated; periodic directions need no extra copies because pair
// separations use the minimum image.
//
// Usage: the case's geometry dictionary places the walls; system/sphSchemes says
//   wallModel ghostParticles;
//   ghostVelocity kinematic;    // default; 'noSlip' gives ghosts 2 v_wall - v in every term
#pragma once

#include "sph/core/Types.hpp"
#include "sph/particles/ParticleSet.hpp"

#include <vector>

namespace sph::boundary
{

template <int Dim>
struct PlaneWall
{
    int axis;            // the wall is the plane x[axis] = position
    Real position;
    int fluidSide;       // +1: fluid where x[axis] > position; -1: where it is smaller
    Vec<Dim> velocity;   // rigid wall velocity (tangential for a sliding plate)
};

// True if x lies behind (outside) any of the planes, by more than 'depth': the wall-crossing
// test of every wall model.
template <int Dim>
bool behindAnyWall(const std::vector<PlaneWall<Dim>>& walls, const Vec<Dim>& x, Real depth = 0)
{
    for (const auto& wall : walls)
        if (wall.fluidSide * (x[wall.axis] - wall.position) < -depth) return true;
    return false;
}

template <int Dim>
class GhostWalls
{
public:
    static constexpr const char* name = "ghostParticles";
    // The system/sphSchemes entries this wall treatment reads (besides wallModel).
    static std::vector<std::string> keywords() { return {"ghostVelocity"}; }

    // Which velocity a ghost moves with in the continuity equation (see the header comment).
    enum class GhostVelocity
    {
        Kinematic,  // the mirror image's own motion (default)
        NoSlip      // 2 v_wall - v everywhere (the seed's literal reading)
    };

    GhostWalls() = default;
    explicit GhostWalls(std::vector<PlaneWall<Dim>> walls,
                        GhostVelocity kind = GhostVelocity::Kinematic)
        : walls_(std::move(walls)), kind_(kind)
    {
    }

    GhostVelocity ghostVelocity() const { return kind_; }

    const std::vector<PlaneWall<Dim>>& walls() const { return walls_; }
    std::vector<PlaneWall<Dim>>& walls() { return walls_; }

    // Rebuild all ghosts from the current fluid state; 'reach' is the kernel support.
    void update(ParticleSet<Dim>& ps, Real reach) const
    {
        ps.clearGhosts();
        const std::size_t n = ps.realCount();
        int near[8];
        for (std::size_t i = 0; i < n; ++i)
        {
            if (ps.type[i] != static_cast<int>(ParticleType::Fluid)) continue;
            int count = 0;
            for (int w = 0; w < static_cast<int>(walls_.size()) && count < 8; ++w)
            {
                const auto& wall = walls_[w];
                const Real d = wall.fluidSide * (ps.x[i][wall.axis] - wall.position);
                if (d < reach) near[count++] = w;
            }
            if (count == 0) continue;
            // Every non-empty subset of nearby walls on distinct axes gives one image: single
            // reflections for plane walls, the double one for a corner.
            for (int subset = 1; subset < (1 << count); ++subset)
            {
                Vec<Dim> pos = ps.x[i];
                Vec<Dim> vel = ps.v[i];        // kinematic: the mirror image's own motion
                Vec<Dim> viscous = ps.v[i];    // no-slip: 2 v_wall - v
                int axesUsed = 0;
                bool valid = true;
                for (int k = 0; k < count && valid; ++k)
                {
                    if (!(subset & (1 << k))) continue;
                    const auto& wall = walls_[near[k]];
                    if (axesUsed & (1 << wall.axis)) valid = false;
                    axesUsed |= 1 << wall.axis;
                    pos[wall.axis] = 2.0 * wall.position - pos[wall.axis];
                    vel[wall.axis] = 2.0 * wall.velocity[wall.axis] - vel[wall.axis];
                    viscous = 2.0 * wall.velocity - viscous;
                }
                if (!valid) continue;
                ps.addGhost(pos, kind_ == GhostVelocity::Kinematic ? vel : viscous, viscous, i);
            }
        }
    }

    // True if x lies behind (outside) any wall.
    bool crossed(const Vec<Dim>& x) const { return behindAnyWall(walls_, x); }

private:
    std::vector<PlaneWall<Dim>> walls_;
    GhostVelocity kind_ = GhostVelocity::Kinematic;
};

} // namespace sph::boundary
