// GeometryDict: the particles of a case described in constant/geometryDict (OpenFOAM syntax), as
// blockMeshDict / snappyHexMeshDict describe a mesh: named regions, each a fluid, a wall or a
// solid, built from shapes (Shapes.hpp, StlSurface.hpp). Every key is in
// lib/sph/geometry/README.md; in short:
//   dimensions 2;  dx 1e-3;
//   regions
//   {
//       water { type fluid; rectangle { min (0 0); max (0.1 0.2); } velocity (0 0);
//               hydrostatic { gravity (0 -9.81); freeSurface 0.2; } }
//       tank  { type wall; subtract { outer { rectangle { min (-0.003 -0.003); max (1 0.3); } }
//                                     inner { rectangle { min (0 0); max (0.997 1); } } } }
//   }
// Lattices: volumes (fluid, solid) are filled at the cell centres (i + 1/2) dx of a grid of
// spacing dx anchored at the origin, so a box whose sides are whole multiples of dx holds exactly
// its volume / dx^D particles, each dx/2 inside its faces (as the seed's scenes place them);
// walls at the grid's nodes i dx, so a wall face on a multiple of dx carries particles on the
// surface itself (the interface layer of the seed's boundary particles, §4.2) and the fluid's
// first layer is dx/2 from it. A wall particle less than dx/2 from the wetted surface is an
// interface particle (keeps rho0), the others are wall-layer particles.
// A solid region with 'fixed yes;' is a clamp (SolidFixed particles); an annulus region with
// 'lattice concentric;' (2D) is filled in concentric rings of particles instead, each particle
// its share of its ring's area (the rings of ringCollisionSPH).
// Optional top-level keys: 'origin (x y z);' anchors both lattices there (default 0);
// 'periodic { x (lower upper); }' makes an axis periodic: particles only in [lower, upper), the
// period a whole multiple of dx, a region cut by a periodic face or a wall ending at one refused.
// A wall region with 'staggered yes;' is filled at the cell centres (no interface layer).
// Errors (each naming file, line and key): unknown keys or shapes, a 2D shape in a 3D dict or
// the reverse, a region with no particle, a fluid or solid particle inside a wall or closer than
// dx/2 to its surface, two regions placing a particle on the same lattice point, particles above
// a hydrostatic free surface, open or inverted STL surfaces.
#pragma once

#include "sph/eos/Tait.hpp"
#include "sph/geometry/Shapes.hpp"
#include "sph/io/Dictionary.hpp"
#include "sph/particles/ParticleSet.hpp"

#include <array>
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

namespace sph::geometry
{

// What a geometryDict generates, before any equation of state: per particle its position,
// velocity, ParticleType, region (index into regionNames) and hydrostatic depth below the free
// surface with the gravity |g| of its region (both 0 without 'hydrostatic').
template <int Dim>
struct GeneratedParticles
{
    Real dx = 0;
    std::vector<std::string> regionNames;
    std::vector<std::string> regionTypes;  // fluid, wall, solid
    std::vector<std::size_t> regionCounts;
    std::vector<Vec<Dim>> x, v;
    std::vector<ParticleType> type;
    std::vector<int> region;
    std::vector<Real> depth, gravity;
    std::vector<Real> volume;  // a particle's own volume ('lattice concentric'); 0: dx^Dim
    // Wall particles: the distance behind the wetted surface (what the layers are counted
    // from); 0 for fluid and solid particles (GeometryDict::wallDistance gives theirs).
    std::vector<Real> wallDepth;

    std::size_t size() const { return x.size(); }
};

// An axis along which the case is periodic (geometryDict 'periodic'): the flow repeats with the
// period upper - lower, a whole multiple of dx; particles are generated in [lower, upper).
struct PeriodicAxis
{
    int axis = 0;
    Real lower = 0, upper = 0;
    Real length() const { return upper - lower; }
};

class GeometryDict
{
public:
    // <caseDir>/constant/geometryDict; STL file names are relative to caseDir.
    static GeometryDict read(const std::filesystem::path& caseDir);
    GeometryDict(io::Dictionary dict, std::filesystem::path caseDir);

    int dimensions() const { return dimensions_; }
    Real dx() const { return dx_; }
    const io::Dictionary& dict() const { return dict_; }
    // 'origin': where the lattices are anchored (default 0): volumes at origin + (i + 1/2) dx,
    // walls at origin + i dx (the first Dim components).
    template <int Dim>
    Vec<Dim> origin() const
    {
        return Vec<Dim>(Eigen::Map<const Vec<Dim>>(origin_.data()));
    }
    const std::vector<PeriodicAxis>& periodicAxes() const { return periodic_; }

    // The particles of every region (Dim must be dimensions()).
    template <int Dim>
    GeneratedParticles<Dim> generate() const;

    // Whether a point lies inside a wall region's shape deeper than 'depth' (signed distance
    // < -depth): the test a blow-up guard asks whether a particle crossed a wall (Dim must be
    // dimensions()). Walls built with an STL surface are left out (their inside test visits
    // every triangle: too slow for every particle and step); their names go to 'skipped' (if
    // given). Empty when no wall is tested.
    template <int Dim>
    std::function<bool(const Vec<Dim>&)> insideWalls(std::vector<std::string>* skipped = nullptr,
                                                     Real depth = 0) const;

    // The distance of a point from the nearest wall region's surface (its signed distance,
    // clamped at 0), for a point in the fluid: the wall distance the extrapolated no-slip of
    // MorrisViscosity needs for every fluid particle at every step. As insideWalls, walls built
    // with an STL surface are left out and named in 'skipped'. Empty when no wall is tested.
    template <int Dim>
    std::function<Real(const Vec<Dim>&)> wallDistance(std::vector<std::string>* skipped) const;

private:
    io::Dictionary dict_;
    std::filesystem::path caseDir_;
    int dimensions_ = 0;
    Real dx_ = 0;
    std::array<Real, 3> origin_{};
    std::vector<PeriodicAxis> periodic_;
};

// The particle set of a scene: fluid density from the Tait law in hydrostatic balance,
// rho = eos.density(p0 + rho0 |g| depth) (rho0 without 'hydrostatic'), walls and solids at rho0;
// mass rho dx^Dim (rho times its own volume off the lattice); pressure p0 + rho0 |g| depth.
template <int Dim>
ParticleSet<Dim> toParticleSet(const GeneratedParticles<Dim>& g, const eos::Tait& eos);

// One line per region: name, type, particle count (what sphParticles and -dryRun print).
template <int Dim>
std::string regionSummary(const GeneratedParticles<Dim>& g);

// <caseDir>/sphParticles/VTK/<caseName>_000000.vtp (and <caseName>.pvd beside it) with the
// writer's arrays (U, p, rho, m, type, id) and 'region'; returns the .vtp's path.
template <int Dim>
std::filesystem::path writeParticles(const std::filesystem::path& caseDir,
                                     const std::string& caseName,
                                     const GeneratedParticles<Dim>& g, const ParticleSet<Dim>& ps);

} // namespace sph::geometry
