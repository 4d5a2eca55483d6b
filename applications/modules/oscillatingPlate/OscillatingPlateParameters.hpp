// OscillatingPlate: a cantilever plate in its first bending mode (Gray, Monaghan & Swift 2001,
// §6.1; PySPH oscillating_plate.py; SPHinXsys test_2d_oscillating_beam; set-up of
// ../shared/reference/elastic-solid-cases.md). The plate, length L along x from the clamp at
// x = 0 and thickness H centred on y = 0, continues into x < 0 over clampLength as fixed
// particles (ParticleType::SolidFixed) that hold it. Particles sit on a square lattice of
// spacing dx at cell centres ((i + 1/2) dx), so the clamp line x = 0 and the surfaces y = +-H/2
// are dx/2 beyond the outer particles. The free part starts with the transverse velocity of the
// first mode of a clamped-free beam, k L = 1.875:
//   v_y(x) = Vf c0 [M (cos kx - cosh kx) - N (sin kx - sinh kx)] / Q,
//   M = sin kL + sinh kL, N = cos kL + cosh kL, Q = 2 (cos kL sinh kL - sin kL cosh kL)
// (v_y(L) = Vf c0), unstressed at rho0. Thin-plate theory (plane strain):
//   omega^2 = E H^2 k^4 / (12 rho0 (1 - nu^2)),  period T = 2 pi / omega.
//
// Usage (constant/plateProperties):
//   length       0.2;     // [m] L, free length, > 0, a whole number of dx
//   thickness    0.02;    // [m] H, > 0, a whole number (>= 4) of dx, <= L / 4 (a plate)
//   clampLength  0.05;    // [m] fixed part, a whole number of dx, >= the kernel support 2h
//   dx           0.002;   // [m] particle spacing
//   Vf           0.05;    // tip speed / c0 of the initial mode, (0, 0.5]
#pragma once

#include "sph/core/Format.hpp"
#include "sph/geometry/CantileverMode.hpp"
#include "sph/io/Dictionary.hpp"
#include "sph/neighbour/Domain.hpp"
#include "sph/particles/ParticleSet.hpp"
#include "sph/setups/WholeMultiple.hpp"

#include <cmath>
#include <vector>

namespace sph::modules
{

struct OscillatingPlateParameters
{
    static constexpr Real kL = geometry::cantileverKL;  // first clamped-free bending mode
    Real length = 0, thickness = 0, clampLength = 0, dx = 0, Vf = 0;
    int nx = 0, ny = 0, nClamp = 0;

    static OscillatingPlateParameters read(const io::Dictionary& d, Real h)
    {
        d.allowKeys({"length", "thickness", "clampLength", "dx", "Vf"});
        OscillatingPlateParameters p;
        p.length = d.getPositive("length");
        p.thickness = d.getPositive("thickness");
        p.clampLength = d.getPositive("clampLength");
        p.dx = d.getPositive("dx");
        p.Vf = d.getPositive("Vf");
        if (p.Vf > 0.5) d.fatal("Vf", "Vf = " + str(p.Vf) + " (tip speed / c0) must be <= 0.5");
        if (p.thickness > 0.25 * p.length)
            d.fatal("thickness", "thickness = " + str(p.thickness) + " is more than a quarter of "
                                 "the length " + str(p.length) + ": not a thin plate, the "
                                 "theory compared with does not apply");
        p.nx = setups::wholeMultiple(d, "length", "length", p.length, p.dx);
        p.ny = setups::wholeMultiple(d, "thickness", "thickness", p.thickness, p.dx);
        p.nClamp = setups::wholeMultiple(d, "clampLength", "clampLength", p.clampLength, p.dx);
        if (p.ny < 4)
            d.fatal("dx", "dx = " + str(p.dx) + " leaves " + std::to_string(p.ny) +
                              " particles across the thickness; at least 4 are needed");
        if (p.clampLength < 2.0 * h - 1e-12)
            d.fatal("clampLength", "clampLength = " + str(p.clampLength) +
                                       " is shorter than the kernel support 2h = " + str(2 * h) +
                                       ": the clamp would not hold the plate");
        return p;
    }

    Real k() const { return kL / length; }

    // Initial transverse velocity of the first mode at x (0 <= x <= L).
    Real modeVelocity(Real x, Real c0) const
    {
        return geometry::cantileverModeVelocity(Vf * c0, x, length);
    }

    // Thin-plate (plane-strain) angular frequency of the first mode.
    Real omega(Real E, Real nu, Real rho0) const
    {
        const Real K = k();
        return std::sqrt(E * thickness * thickness * K * K * K * K / (12.0 * rho0 * (1.0 - nu * nu)));
    }

    ParticleSet<2> particles(Real rho0, Real c0, std::vector<int>& body) const
    {
        ParticleSet<2> ps;
        body.clear();
        const Real m = rho0 * dx * dx;
        for (int j = 0; j < ny; ++j)
        {
            // the lattice of geometryDict (origin 0): cell centres (n + 1/2) dx when ny is even
            const Real y = (j + 0.5 - 0.5 * ny) * dx;
            for (int i = -nClamp; i < nx; ++i)
            {
                const Real x = (i + 0.5) * dx;
                const bool fixed = i < 0;
                const Vec<2> v(0.0, fixed ? 0.0 : modeVelocity(x, c0));
                ps.addReal(Vec<2>(x, y), v, rho0, m,
                           fixed ? ParticleType::SolidFixed : ParticleType::Solid);
                body.push_back(0);
            }
        }
        return ps;
    }

    Domain<2> domain() const
    {
        return Domain<2>::box(Vec<2>(-clampLength, -length), Vec<2>(length, length),
                              {false, false});
    }
};

} // namespace sph::modules
