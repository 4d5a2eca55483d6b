// ChannelFlow: the seed paper's channel (§5.1): fluid between plates at y = 0 and y = width,
// periodic in x over 'length', on a square lattice of spacing dx with the first and last
// layers dx/2 from the walls (so mirror ghosts sit exactly on the lattice continued through
// the wall). The upper wall may slide (Couette). Two wall treatments (system/sphSchemes
// wallModel):
//   ghostParticles     seed §4.1: mirror images of the fluid, rebuilt every evaluation;
//   boundaryParticles  seed §4.2: fixed rows behind each plate, staggered at (l + 1/2) dx so
//                      that they continue the fluid lattice through the wall and each particle's
//                      cell dx^2 tiles the wall exactly (as the periodic hill's staggered walls,
//                      modules/periodicHill/PeriodicHillParameters); enough rows to fill the
//                      kernel support (2h).
//                      The upper rows carry and move with the plate's velocity. These walls do
//                      not develop the high-Reynolds-number instability of the mirror ghosts
//                      (benchmarks/stability/README.md).
//
// Usage (constant/channelProperties):
//   width        4e-3;          // [m] channel width, > 0
//   length       2e-3;          // [m] periodic length, > 0
//   dx           1e-4;          // [m] particle spacing: width/dx and length/dx whole numbers
//   wallVelocity (1.25e-4 0);   // [m/s] upper plate velocity (Couette only)
//   bodyForce    (6.25e-5 0);   // [m/s^2] driving force per unit mass (Poiseuille only)
#pragma once

#include "sph/boundary/BoundaryParticles.hpp"
#include "sph/boundary/GhostWalls.hpp"
#include "sph/core/Format.hpp"
#include "sph/io/Dictionary.hpp"
#include "sph/neighbour/Domain.hpp"
#include "sph/particles/ParticleSet.hpp"
#include "sph/setups/WholeMultiple.hpp"

#include <algorithm>
#include <cmath>
#include <functional>
#include <string>

namespace sph::modules
{

enum class ChannelDrive
{
    MovingPlate,  // Couette: the upper wall slides at wallVelocity
    BodyForce     // Poiseuille: a uniform body force, both walls at rest
};

struct ChannelParameters
{
    Real width = 0, length = 0, dx = 0;
    Vec<2> wallVelocity = Vec<2>::Zero();
    Vec<2> bodyForce = Vec<2>::Zero();
    int layersAcross = 0, layersAlong = 0;

    // 'h' is the smoothing length the scheme will use (for the periodic-length check).
    static ChannelParameters read(const io::Dictionary& d, ChannelDrive drive, Real hOverDx)
    {
        ChannelParameters c;
        const bool plate = drive == ChannelDrive::MovingPlate;
        d.allowKeys({"width", "length", "dx", plate ? "wallVelocity" : "bodyForce"});
        c.width = d.getPositive("width");
        c.length = d.getPositive("length");
        c.dx = d.getPositive("dx");
        if (c.dx >= c.width)
            d.fatal("dx", "dx = " + str(c.dx) + " is not smaller than the channel width = " +
                              str(c.width));
        c.layersAcross = setups::wholeMultiple(d, "dx", "width", c.width, c.dx);
        c.layersAlong = setups::wholeMultiple(d, "dx", "length", c.length, c.dx);
        if (c.layersAcross < 4)
            d.fatal("dx", "only " + std::to_string(c.layersAcross) +
                              " particle layers across the channel; at least 4 are needed");
        // The minimum image needs the periodic length to hold two kernel supports (4 h).
        if (c.length < 4.0 * hOverDx * c.dx * (1 - 1e-12))
            d.fatal("length", "periodic length " + str(c.length) +
                                  " is shorter than two kernel supports (4 h = " +
                                  str(4 * hOverDx * c.dx) + "); make it longer or dx smaller");
        if (plate)
        {
            c.wallVelocity = d.get<Vec<2>>("wallVelocity");
            if (c.wallVelocity[1] != 0.0)
                d.fatal("wallVelocity", "the plate can only slide along x: the y component "
                                        "must be 0");
            if (!c.wallVelocity.allFinite() || c.wallVelocity.norm() == 0.0)
                d.fatal("wallVelocity", "the plate velocity must be finite and not zero");
        }
        else
        {
            c.bodyForce = d.get<Vec<2>>("bodyForce");
            if (c.bodyForce[1] != 0.0)
                d.fatal("bodyForce", "the driving force must act along the channel (x): its y "
                                     "component must be 0");
            if (!c.bodyForce.allFinite() || c.bodyForce.norm() == 0.0)
                d.fatal("bodyForce", "the body force must be finite and not zero");
        }
        return c;
    }

    ParticleSet<2> particles(Real rho0) const
    {
        ParticleSet<2> ps;
        const Real mass = rho0 * dx * dx;  // per unit depth
        for (int j = 0; j < layersAcross; ++j)
            for (int i = 0; i < layersAlong; ++i)
                ps.addReal(Vec<2>((i + 0.5) * dx, (j + 0.5) * dx), Vec<2>::Zero(), rho0, mass,
                           ParticleType::Fluid);
        return ps;
    }

    Domain<2> domain() const { return Domain<2>::box(Vec<2>(0, 0), Vec<2>(length, width), {true, false}); }

    std::vector<boundary::PlaneWall<2>> plates() const
    {
        return {{1, 0.0, +1, Vec<2>::Zero()}, {1, width, -1, wallVelocity}};
    }

    boundary::GhostWalls<2> walls(boundary::GhostWalls<2>::GhostVelocity kind) const
    {
        return boundary::GhostWalls<2>(plates(), kind);
    }

    // The boundary-particle walls: 'rows' rows behind each plate (ceil(2 h / dx) fill the
    // support), added to ps, and every particle's distance from the nearer wall surface (the
    // fluid's, then the rows' depths) for MorrisViscosity's 'noSlip extrapolated'.
    void addBoundaryParticles(ParticleSet<2>& ps, Real rho0, int rows) const
    {
        const auto distance = wallDistance();
        ps.wallDistance.clear();
        for (std::size_t i = 0; i < ps.realCount(); ++i) ps.wallDistance.push_back(distance(ps.x[i]));
        const Real mass = rho0 * dx * dx;
        for (int layer = 0; layer < rows; ++layer)
        {
            const Real depth = (layer + 0.5) * dx;
            for (int i = 0; i < layersAlong; ++i)
            {
                const Real x = (i + 0.5) * dx;
                ps.addReal(Vec<2>(x, -depth), Vec<2>::Zero(), rho0, mass, ParticleType::Wall);
                ps.wallDistance.push_back(depth);
                ps.addReal(Vec<2>(x, width + depth), wallVelocity, rho0, mass, ParticleType::Wall);
                ps.wallDistance.push_back(depth);
            }
        }
    }

    std::function<Real(const Vec<2>&)> wallDistance() const
    {
        const Real W = width;
        return [W](const Vec<2>& x) { return std::min(x[1], W - x[1]); };
    }

    boundary::BoundaryParticles<2> boundaryParticleWalls() const
    {
        boundary::BoundaryParticles<2> walls(plates());
        walls.setWallDistance(wallDistance());
        return walls;
    }

};

} // namespace sph::modules
