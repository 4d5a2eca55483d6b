// Oscillator: a one-particle 'scene' with the time integrators' interface, for their unit tests:
// x'' = -omega^2 x (omega^2 = 4; x(0) = 1, v(0) = 0, exact x = cos 2t) and rho' = -rho (exact
// rho0 e^{-t}), so the density update is checked too. Counts its force evaluations.
#pragma once

#include "sph/particles/ParticleSet.hpp"
#include "sph/terms/PairGeometry.hpp"

#include <vector>

namespace sph::testing
{

struct Oscillator
{
    static constexpr int Dim = 1;
    static constexpr bool hasXsph = false;
    static constexpr bool hasTransport = false;
    static constexpr bool hasStress = false;
    double omega2 = 4.0;
    int evaluations = 0;
    ParticleSet<1> ps;
    std::vector<terms::Rates<1>> r;

    Oscillator()
    {
        Vec<1> x0, v0;
        x0 << 1.0;
        v0 << 0.0;
        ps.addReal(x0, v0, 1.0, 1.0, ParticleType::Fluid);
    }
    ParticleSet<1>& particles() { return ps; }
    const std::vector<terms::Rates<1>>& rates() const { return r; }
    std::vector<terms::Rates<1>>& mutableRates() { return r; }
    Vec<1> positionRate(std::size_t i) const { return ps.v[i]; }
    bool movesParticle(std::size_t) const { return true; }
    bool evolvesDensity(std::size_t) const { return true; }
    bool slidesParticle(std::size_t) const { return false; }
    void beginStep(double) {}
    void wrap(Vec<1>&) const {}
    void computeRates(double)
    {
        ++evaluations;
        r.resize(1);
        r[0].dvdt = -omega2 * ps.x[0];
        r[0].drhodt = -ps.rho[0];
    }
    double energy() const
    {
        return 0.5 * ps.v[0][0] * ps.v[0][0] + 0.5 * omega2 * ps.x[0][0] * ps.x[0][0];
    }
};

} // namespace sph::testing
