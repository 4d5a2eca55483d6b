// DamBreak: the collapse of a water column in a tank (seed paper §5; Martin & Moyce 1952;
// Koshizuka & Oka 1996). A column columnWidth x columnHeight rests against the left wall of a
// tank tankLength long and tankHeight high (open at the top), on a square lattice of spacing dx,
// the first fluid layers dx/2 from the wall surfaces. Walls are boundary particles (seed §4.2):
// one interface layer on the surface and enough wall layers behind it to fill the kernel
// support; corners are filled. The column starts in hydrostatic balance, p = rho0 |g| (H - y),
// rho from the inverse Tait law, and so do the wall particles beside and below it.
//
// Usage (constant/damBreakProperties):
//   columnWidth   0.05715;   // [m] a, > 0
//   columnHeight  0.1143;    // [m] > 0, <= tankHeight
//   tankLength    0.4572;    // [m] > columnWidth
//   tankHeight    0.1429;    // [m] > 0
//   dx            1.143e-3;  // [m] particle spacing; every size above a whole number of dx
// Usage (constant/g):   value (0 -9.81);   // [m/s^2] gravity, as OpenFOAM's constant/g
#pragma once

#include "sph/boundary/BoundaryParticles.hpp"
#include "sph/core/Format.hpp"
#include "sph/eos/Tait.hpp"
#include "sph/io/Dictionary.hpp"
#include "sph/neighbour/Domain.hpp"
#include "sph/particles/ParticleSet.hpp"
#include "sph/setups/WholeMultiple.hpp"

#include <cmath>
#include <string>

namespace sph::modules
{

struct DamBreakParameters
{
    Real columnWidth = 0, columnHeight = 0, tankLength = 0, tankHeight = 0, dx = 0;
    Vec<2> gravity = Vec<2>::Zero();
    int wallLayers = 0;  // boundary layers behind the interface layer

    static DamBreakParameters read(const io::Dictionary& d, const io::Dictionary& g, Real h)
    {
        DamBreakParameters p;
        d.allowKeys({"columnWidth", "columnHeight", "tankLength", "tankHeight", "dx"});
        p.columnWidth = d.getPositive("columnWidth");
        p.columnHeight = d.getPositive("columnHeight");
        p.tankLength = d.getPositive("tankLength");
        p.tankHeight = d.getPositive("tankHeight");
        p.dx = d.getPositive("dx");
        if (p.columnWidth >= p.tankLength)
            d.fatal("columnWidth", "the column (" + str(p.columnWidth) +
                                       " wide) does not fit in the tank (" + str(p.tankLength) +
                                       " long): nothing would flow");
        if (p.columnHeight > p.tankHeight)
            d.fatal("columnHeight", "the column (" + str(p.columnHeight) +
                                        " high) is higher than the tank (" + str(p.tankHeight) + ")");
        if (p.dx > p.columnWidth / 4 || p.dx > p.columnHeight / 4)
            d.fatal("dx", "dx = " + str(p.dx) + " leaves fewer than 4 particles across the column (" +
                              str(p.columnWidth) + " x " + str(p.columnHeight) + ")");
        for (const char* key : {"columnWidth", "columnHeight", "tankLength", "tankHeight"})
            setups::wholeMultiple(d, key, key, d.get<double>(key), p.dx);
        g.allowKeys({"value", "dimensions"});
        p.gravity = g.get<Vec<2>>("value");
        if (!p.gravity.allFinite() || p.gravity[1] >= 0.0 || p.gravity[0] != 0.0)
            g.fatal("value", "gravity must point down the y axis: (0 -g) with g > 0");
        p.wallLayers = static_cast<int>(std::ceil(2.0 * h / p.dx - 1e-9));
        return p;
    }

    int cells(Real length) const { return static_cast<int>(std::lround(length / dx)); }

    // Fluid column and tank walls, with hydrostatic density.
    ParticleSet<2> particles(const eos::Tait& eos) const
    {
        ParticleSet<2> ps;
        const Real rho0 = eos.rho0(), g = -gravity[1], H = columnHeight;
        const auto hydrostatic = [&](Real depth) { return eos.density(eos.p0() + rho0 * g * depth); };
        for (int j = 0; j < cells(columnHeight); ++j)
            for (int i = 0; i < cells(columnWidth); ++i)
            {
                const Vec<2> x((i + 0.5) * dx, (j + 0.5) * dx);
                const Real rho = hydrostatic(H - x[1]);
                ps.addReal(x, Vec<2>::Zero(), rho, rho * dx * dx, ParticleType::Fluid);
            }
        const int nL = cells(tankLength), nH = cells(tankHeight), k = wallLayers;
        auto addWall = [&](int ix, int iy) {
            const Vec<2> x(ix * dx, iy * dx);
            const bool surface = (iy == 0 && ix >= 0 && ix <= nL) ||
                                 ((ix == 0 || ix == nL) && iy >= 0);
            // Wall particles beside or below the column carry its hydrostatic pressure.
            const bool wet = x[0] <= columnWidth + 0.5 * dx && x[1] < H;
            const Real rho = (!surface && wet) ? hydrostatic(H - x[1]) : rho0;
            ps.addReal(x, Vec<2>::Zero(), rho, rho0 * dx * dx,
                       surface ? ParticleType::WallInterface : ParticleType::Wall);
        };
        for (int iy = -k; iy <= 0; ++iy)            // floor, corners included
            for (int ix = -k; ix <= nL + k; ++ix) addWall(ix, iy);
        for (int iy = 1; iy <= nH; ++iy)             // side walls
            for (int layer = 0; layer <= k; ++layer)
            {
                addWall(-layer, iy);
                addWall(nL + layer, iy);
            }
        return ps;
    }

    Domain<2> domain() const
    {
        return Domain<2>::box(Vec<2>(0, 0), Vec<2>(tankLength, tankHeight), {false, false});
    }

    boundary::BoundaryParticles<2> walls() const
    {
        return boundary::BoundaryParticles<2>({{0, 0.0, +1, Vec<2>::Zero()},
                                               {0, tankLength, -1, Vec<2>::Zero()},
                                               {1, 0.0, +1, Vec<2>::Zero()}});
    }

};

} // namespace sph::modules
