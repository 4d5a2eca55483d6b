// PeriodicHill: laminar flow over the ERCOFTAC periodic hills (seed paper §5;
// ../shared/reference/periodic-hill-geometry.md). A channel 9h long, periodic in x, between the
// hill-shaped lower wall y_w(x) and a flat top wall at 3.035h, driven to a bulk velocity U_b
// (Re_h = U_b h / nu).
//
// Particles:
//   fluid  body-fitted columns: column i at x = (i + 1/2) dx holds n_i = round(gap / dx)
//          particles evenly spread between the walls (gap = 3.035h - y_w), the first and last
//          half a spacing from the walls, each with the mass rho0 dx dy_i of its cell; so no
//          particle starts closer to a wall than the lattice would put it and the mass is exact.
//   walls  boundary particles, rows evenly spaced by arc length on curves parallel to the hill
//          and to the top wall, one dx apart, enough to fill the kernel support (2h), their
//          density evolving by continuity, in one of two arrangements (wallParticles):
//          surface    seed §4.2: an interface row ON the wall (density rho0, or evolving with
//                     system/sphSchemes interfaceDensity evolving) and wall rows behind it;
//          staggered  rows at dx/2, 3dx/2, 5dx/2 behind the wall (as Morris, Fox & Zhu 1997 and
//                     Adami, Hu & Adams 2012 lay them), so that each boundary particle's cell
//                     dx^2 tiles the wall exactly as the fluid's cells tile the fluid. With
//                     'surface' the interface row's cells and the first fluid row's overlap by
//                     dx/2: every wall sum counts that strip twice, and a plane channel of these
//                     walls (lowerWall flat) needed 12-18% too much driving force; staggered,
//                     2% at 10 particles per h (validation/periodicHill/README.md).
// Initial velocity: at rest, or the flow of the stream function psi = Q F(s), F = 3 s^2 - 2 s^3,
// s = (y - y_w) / (3.035h - y_w) the fraction of the local gap: u = 6 Q s (1 - s) / gap (the
// plane-Poiseuille profile of the gap), v = u y_w'(x) (1 - s). It is divergence-free, carries
// the flow rate Q = 2.035 h U_b through every section and is tangent to both walls, so the start
// sends no fluid into the hill flanks (a purely horizontal start did, and particles were pushed
// through the windward flank within the first flow time).
//
// Usage (constant/periodicHillProperties):
//   hillHeight    1;          // [m] h, > 0
//   bulkVelocity  1;          // [m/s] U_b through the crest section (y from h to 3.035h), > 0
//   Re            100;        // optional: U_b h / nu; then constant/transportProperties has no nu
//   resolution    20;         // particles per hill height (dx = h / resolution), whole, >= 5
//   initialFlow   poiseuille; // poiseuille | rest
//   lowerWall     hills;      // hills | flat (a plane channel 2.035h wide: the analytic check of
//                             // the wall model, force 12 nu U_b / (2.035h)^2 and a parabola)
//   wallParticles staggered;  // staggered | surface (seed §4.2), see above
#pragma once

#include "sph/boundary/BoundaryParticles.hpp"
#include "sph/core/Format.hpp"
#include "modules/periodicHill/HillProfile.hpp"
#include "modules/periodicHill/PeriodicCurve.hpp"
#include "sph/io/Dictionary.hpp"
#include "sph/neighbour/Domain.hpp"
#include "sph/particles/ParticleSet.hpp"

#include <algorithm>
#include <cmath>
#include <functional>
#include <optional>
#include <string>

namespace sph::modules
{

struct PeriodicHillParameters
{
    Real hillHeight = 0, bulkVelocity = 0, dx = 0;
    std::optional<Real> reynolds;  // when the case gives Re instead of nu
    int resolution = 0;
    int wallLayers = 0;            // layers behind the interface layer
    bool startFromPoiseuille = true;
    bool staggered = true;         // wall rows staggered by dx/2 (else: on the surface, seed §4.2)
    HillProfile hill;

    static PeriodicHillParameters read(const io::Dictionary& d, Real hOverDx)
    {
        PeriodicHillParameters p;
        d.allowKeys({"hillHeight", "bulkVelocity", "Re", "resolution", "initialFlow", "lowerWall",
                     "wallParticles",
                     "controller", "steadyState", "sampling"});
        p.hillHeight = d.getPositive("hillHeight");
        p.bulkVelocity = d.getPositive("bulkVelocity");
        if (d.found("Re")) p.reynolds = d.getInRange("Re", 1e-3, 1e4);
        const Real n = d.getInRange("resolution", 5, 400);
        if (n != std::floor(n))
            d.fatal("resolution", "resolution (particles per hill height) must be a whole number, "
                                  "not " + str(n));
        p.resolution = static_cast<int>(n);
        p.dx = p.hillHeight / p.resolution;
        if (d.found("initialFlow"))
            p.startFromPoiseuille = d.getWord("initialFlow", {"poiseuille", "rest"}) == "poiseuille";
        const bool flat = d.found("lowerWall") && d.getWord("lowerWall", {"hills", "flat"}) == "flat";
        p.hill = HillProfile(p.hillHeight, flat);
        if (d.found("wallParticles"))
            p.staggered = d.getWord("wallParticles", {"staggered", "surface"}) == "staggered";
        p.wallLayers = static_cast<int>(std::ceil(2.0 * hOverDx - 1e-9));
        return p;
    }

    Real length() const { return hill.length(); }
    Real top() const { return hill.top(); }
    // Flow rate per unit depth through the crest section.
    Real flowRate() const { return (HillProfile::topWall - 1.0) * hillHeight * bulkVelocity; }
    int columns() const { return static_cast<int>(std::lround(length() / dx)); }

    ParticleSet<2> particles(Real rho0) const
    {
        ParticleSet<2> ps;
        const Real L = length(), H = top();
        for (int i = 0; i < columns(); ++i)
        {
            const Real x = (i + 0.5) * dx;
            const Real yw = hill.height(x), gap = H - yw;
            const int n = std::max(1, static_cast<int>(std::lround(gap / dx)));
            const Real dy = gap / n;
            // Midpoint sum of s (1 - s) over the column, so the particles carry exactly Q.
            Real shape = 0;
            for (int k = 0; k < n; ++k) shape += (k + 0.5) / n * (1 - (k + 0.5) / n) / n;
            for (int k = 0; k < n; ++k)
            {
                const Real s = (k + 0.5) / n;  // fraction of the gap
                const Real u = startFromPoiseuille ? flowRate() / gap * s * (1 - s) / shape : 0.0;
                const Real v = u * hill.slope(x) * (1 - s);
                ps.addReal(Vec<2>(x, yw + s * gap), Vec<2>(u, v), rho0, rho0 * dx * dy,
                           ParticleType::Fluid);
            }
        }
        const auto height = [this](Real x) { return hill.height(x); };
        const auto slope = [this](Real x) { return hill.slope(x); };
        const auto distance = wallDistance();
        for (std::size_t i = 0; i < ps.realCount(); ++i) ps.wallDistance.push_back(distance(ps.x[i]));
        // Rows behind each wall: 'surface' puts the first on the wall (interface particles) and
        // wallLayers more behind it; 'staggered' puts wallLayers rows at (l + 1/2) dx.
        const int rows = staggered ? wallLayers : wallLayers + 1;
        for (int layer = 0; layer < rows; ++layer)
        {
            const auto type = layer == 0 && !staggered ? ParticleType::WallInterface : ParticleType::Wall;
            const Real depth = staggered ? (layer + 0.5) * dx : layer * dx;
            const Real mass = rho0 * dx * dx;
            for (const auto& c : evenlySpacedAlong(height, slope, L, depth, dx))
            {
                ps.addReal(c.x, Vec<2>::Zero(), rho0, mass, type);
                ps.wallDistance.push_back(depth);  // depth behind the wall surface
            }
            for (int i = 0; i < columns(); ++i)
            {
                ps.addReal(Vec<2>((i + 0.5) * dx, H + depth), Vec<2>::Zero(), rho0, mass, type);
                ps.wallDistance.push_back(depth);
            }
        }
        return ps;
    }

    // Distance of a fluid point from the nearer wall: the top, or the hill along its normal
    // (the vertical gap times cos(slope): exact for a straight wall, O(d^2 curvature) here).
    std::function<Real(const Vec<2>&)> wallDistance() const
    {
        const HillProfile profile = hill;
        const Real H = top();
        return [profile, H](const Vec<2>& x) {
            const Real s = profile.slope(x[0]);
            return std::min(H - x[1], (x[1] - profile.height(x[0])) / std::sqrt(1 + s * s));
        };
    }

    Domain<2> domain() const
    {
        return Domain<2>::box(Vec<2>(0, 0), Vec<2>(length(), top()), {true, false});
    }

    boundary::BoundaryParticles<2> walls() const
    {
        const HillProfile profile = hill;
        boundary::BoundaryParticles<2> walls(
            {{1, top(), -1, Vec<2>::Zero()}},
            [profile](const Vec<2>& x) { return x[1] < profile.height(x[0]); });
        walls.setWallDistance(wallDistance());
        return walls;
    }
};

} // namespace sph::modules
