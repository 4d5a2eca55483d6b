// Rings: two rubber rings flying at each other (seed paper §5; Monaghan 2000; Gray, Monaghan &
// Swift 2001; set-up of ../shared/reference/elastic-solid-cases.md). Ring 0 is centred at
// (-(R + gap/2), 0) and moves along +x, ring 1 at (+(R + gap/2), 0) moves along -x, each at
// machNumber c0, R the outer radius. Each ring is built of concentric layers of particles at
// radii innerRadius + (k + 1/2) dx, k = 0 .. nLayers - 1, each layer holding round(2 pi r / dx)
// equally spaced particles (alternate layers offset by half a spacing), so the outer surfaces
// are gap + dx apart at the start; a particle's mass is rho0 times its share of its layer's
// annulus, so the ring's mass is exact. The rings start unstressed at rho0.
//
// Usage (constant/ringProperties):
//   innerRadius  0.03;    // [m] > 0
//   outerRadius  0.04;    // [m] > innerRadius; (outer - inner) a whole number (>= 3) of dx
//   gap          0.002;   // [m] between the outer surfaces, > 0 (<= 0: the rings overlap)
//   dx           0.001;   // [m] particle spacing
//   machNumber   0.059;   // each ring's speed towards the other / c0, (0, 1)
#pragma once

#include "sph/core/Format.hpp"
#include "sph/io/Dictionary.hpp"
#include "sph/neighbour/Domain.hpp"
#include "sph/particles/ParticleSet.hpp"
#include "sph/setups/WholeMultiple.hpp"

#include <cmath>
#include <vector>

namespace sph::modules
{

struct RingsParameters
{
    Real innerRadius = 0, outerRadius = 0, gap = 0, dx = 0, machNumber = 0;
    int layers = 0;

    static RingsParameters read(const io::Dictionary& d)
    {
        d.allowKeys({"innerRadius", "outerRadius", "gap", "dx", "machNumber"});
        RingsParameters p;
        p.innerRadius = d.getPositive("innerRadius");
        p.outerRadius = d.getPositive("outerRadius");
        p.gap = d.get<double>("gap");
        p.dx = d.getPositive("dx");
        p.machNumber = d.getPositive("machNumber");
        if (p.outerRadius <= p.innerRadius)
            d.fatal("outerRadius", "outerRadius = " + str(p.outerRadius) +
                                       " must be larger than innerRadius = " + str(p.innerRadius));
        if (!(p.gap > 0))
            d.fatal("gap", "gap = " + str(p.gap) + ": the rings " +
                               (p.gap < 0 ? "overlap" : "touch") +
                               " at the start; the gap between their outer surfaces must be > 0");
        if (p.machNumber >= 1.0)
            d.fatal("machNumber", "machNumber = " + str(p.machNumber) +
                                      " (ring speed / c0) must be below 1 (the model is "
                                      "weakly compressible; the reference case uses 0.059)");
        p.layers = setups::wholeMultiple(d, "dx", "(outerRadius - innerRadius)",
                                 p.outerRadius - p.innerRadius, p.dx);
        if (p.layers < 3)
            d.fatal("dx", "dx = " + str(p.dx) + " leaves " + std::to_string(p.layers) +
                              " particle layers across the ring wall; at least 3 are needed");
        return p;
    }

    Real centreOffset() const { return outerRadius + 0.5 * gap; }

    // Both rings at rest in their own frames, moving at +-speed along x; body[i] = ring of i.
    ParticleSet<2> particles(Real rho0, Real speed, std::vector<int>& body) const
    {
        ParticleSet<2> ps;
        body.clear();
        for (int ring = 0; ring < 2; ++ring)
        {
            const Real sign = ring == 0 ? -1.0 : 1.0;
            const Vec<2> centre(sign * centreOffset(), 0.0);
            const Vec<2> velocity(-sign * speed, 0.0);
            for (int k = 0; k < layers; ++k)
            {
                const Real r = innerRadius + (k + 0.5) * dx;
                const int n = static_cast<int>(std::lround(2.0 * M_PI * r / dx));
                const Real mass = rho0 * 2.0 * M_PI * r * dx / n;
                for (int a = 0; a < n; ++a)
                {
                    const Real angle = 2.0 * M_PI * (a + 0.5 * (k % 2)) / n;
                    ps.addReal(centre + r * Vec<2>(std::cos(angle), std::sin(angle)), velocity,
                               rho0, mass, ParticleType::Solid);
                    body.push_back(ring);
                }
            }
        }
        return ps;
    }

    // Informative only (no walls, no periodic axes): a box around the rings' flight.
    Domain<2> domain() const
    {
        const Real L = 4.0 * centreOffset();
        return Domain<2>::box(Vec<2>(-L, -L), Vec<2>(L, L), {false, false});
    }
};

} // namespace sph::modules
