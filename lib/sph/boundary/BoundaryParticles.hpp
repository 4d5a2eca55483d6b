// BoundaryParticles: rigid walls made of fixed particles, seed paper §4.2 (Monaghan & Kajtar
// style dummy layers as the seed describes them, ref. [11]). Interface particles sit on the
// wall surface and keep rho0; wall particles fill the kernel support behind it and evolve their
// density (and so pressure) by the continuity equation and the equation of state, which is what
// pushes the fluid back. All have zero velocity (static walls): the viscous term sees a no-slip
// wall. They take part in every sum as ordinary neighbours; nothing is regenerated per step.
// The particles themselves are made by the scene's generator (e.g. modules/damBreak); this class
// only knows where the wall surfaces are, to tell when a fluid particle has crossed one: planes,
// and for curved walls (the periodic hill) a test 'behindCurve' given by the scene.
//
// Usage (system/sphSchemes):  wallModel boundaryParticles;
#pragma once

#include "sph/boundary/GhostWalls.hpp"
#include "sph/particles/ParticleSet.hpp"

#include <functional>
#include <vector>

namespace sph::boundary
{

template <int Dim>
class BoundaryParticles
{
public:
    static constexpr const char* name = "boundaryParticles";
    // The system/sphSchemes entries this wall treatment reads (besides wallModel).
    static std::vector<std::string> keywords() { return {"interfaceDensity", "wallDensityFloor"}; }

    BoundaryParticles() = default;
    // 'surfaces': the wall surfaces as planes with the fluid on their 'fluidSide'.
    explicit BoundaryParticles(std::vector<PlaneWall<Dim>> surfaces,
                               std::function<bool(const Vec<Dim>&)> behindCurve = {})
        : surfaces_(std::move(surfaces)), behindCurve_(std::move(behindCurve))
    {
    }

    // Nothing to rebuild: boundary particles are ordinary (fixed) particles of the set. Where the
    // scene gave a wall-distance function (and the set stores wall distances), the fluid
    // particles' distances from the walls are refreshed (MorrisViscosity's extrapolated no-slip).
    void update(ParticleSet<Dim>& ps, Real) const
    {
        if (!distance_ || ps.wallDistance.empty()) return;
        const std::size_t n = ps.realCount();
#pragma omp parallel for schedule(static)
        for (std::size_t i = 0; i < n; ++i)
            if (ps.type[i] == static_cast<int>(ParticleType::Fluid)) ps.wallDistance[i] = distance_(ps.x[i]);
    }
    // The distance of a point in the fluid from the nearest wall surface.
    void setWallDistance(std::function<Real(const Vec<Dim>&)> distance) { distance_ = std::move(distance); }
    bool providesWallDistance() const { return static_cast<bool>(distance_); }

    // True if x lies behind a wall surface by more than the tolerated depth (0 unless
    // tolerateDepth): the blow-up guard's test.
    bool crossed(const Vec<Dim>& x) const
    {
        return behindAnyWall(surfaces_, x, depth_) || (behindCurve_ && behindCurve_(x));
    }
    // True if x lies behind a plane wall surface at all (a monitor's count).
    bool behindSurface(const Vec<Dim>& x) const
    {
        return behindAnyWall(surfaces_, x) || (behindCurve_ && behindCurve_(x));
    }
    // A fluid particle counts as through a plane wall only once it is more than 'depth' behind
    // the surface. The interface particles stand on the surface dx apart, and a fluid particle
    // pressed into a corner can come to rest on the surface between two of them, a round-off
    // behind it (the cubic spline's gradient vanishes as two particles meet, so the surface
    // does not push it back there); with depth dx/2 it counts once it is deeper than the
    // interface particles' own half spacing.
    void tolerateDepth(Real depth) { depth_ = depth; }
    Real toleratedDepth() const { return depth_; }

    const std::vector<PlaneWall<Dim>>& surfaces() const { return surfaces_; }

private:
    std::vector<PlaneWall<Dim>> surfaces_;
    std::function<bool(const Vec<Dim>&)> behindCurve_;
    std::function<Real(const Vec<Dim>&)> distance_;
    Real depth_ = 0;
};

} // namespace sph::boundary
