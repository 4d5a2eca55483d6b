// FluidMonitor: global diagnostics of a fluid run written every step it is called, as
// <case>/postProcessing/fluidMonitor.csv: time, step, dt, total mass, kinetic energy,
// mean velocity, largest speed, density and pressure range over the real fluid particles.
#pragma once

#include "sph/io/CsvWriter.hpp"
#include "sph/particles/ParticleSet.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <limits>

namespace sph::functionObjects
{

template <int Dim>
struct FluidSummary
{
    Real mass = 0, kineticEnergy = 0, maxSpeed = 0;
    Vec<Dim> meanVelocity = Vec<Dim>::Zero();
    Real rhoMin = std::numeric_limits<Real>::max(), rhoMax = std::numeric_limits<Real>::lowest();
    Real pMin = std::numeric_limits<Real>::max(), pMax = std::numeric_limits<Real>::lowest();
    std::size_t fluidCount = 0;

    static FluidSummary of(const ParticleSet<Dim>& ps)
    {
        FluidSummary s;
        for (std::size_t i = 0; i < ps.realCount(); ++i)
        {
            if (ps.type[i] != static_cast<int>(ParticleType::Fluid)) continue;
            ++s.fluidCount;
            s.mass += ps.m[i];
            s.kineticEnergy += 0.5 * ps.m[i] * ps.v[i].squaredNorm();
            s.meanVelocity += ps.m[i] * ps.v[i];
            s.maxSpeed = std::max(s.maxSpeed, ps.v[i].norm());
            s.rhoMin = std::min(s.rhoMin, ps.rho[i]);
            s.rhoMax = std::max(s.rhoMax, ps.rho[i]);
            s.pMin = std::min(s.pMin, ps.p[i]);
            s.pMax = std::max(s.pMax, ps.p[i]);
        }
        if (s.mass > 0) s.meanVelocity /= s.mass;
        return s;
    }
};

template <int Dim>
class FluidMonitor
{
public:
    // resumeAfter >= 0: a restart at that time (the file's later rows are dropped, see CsvWriter).
    explicit FluidMonitor(const std::filesystem::path& caseDir, double resumeAfter = -1.0)
        : csv_(caseDir / "postProcessing" / "fluidMonitor.csv", columns(), resumeAfter)
    {
    }

    void write(const ParticleSet<Dim>& ps, Real time, long step, Real dt)
    {
        const auto s = FluidSummary<Dim>::of(ps);
        std::vector<double> row{time, double(step), dt, s.mass, s.kineticEnergy};
        for (int a = 0; a < Dim; ++a) row.push_back(s.meanVelocity[a]);
        row.insert(row.end(), {s.maxSpeed, s.rhoMin, s.rhoMax, s.pMin, s.pMax});
        csv_.row(row);
    }

private:
    static std::vector<std::string> columns()
    {
        std::vector<std::string> c{"time", "step", "deltaT", "mass", "kineticEnergy"};
        const char* axes[] = {"meanUx", "meanUy", "meanUz"};
        for (int a = 0; a < Dim; ++a) c.push_back(axes[a]);
        c.insert(c.end(), {"maxSpeed", "rhoMin", "rhoMax", "pMin", "pMax"});
        return c;
    }

    io::CsvWriter csv_;
};

} // namespace sph::functionObjects
