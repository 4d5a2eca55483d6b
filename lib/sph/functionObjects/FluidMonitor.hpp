// FluidMonitor: global diagnostics of a fluid run, every step by default, as
// <case>/postProcessing/fluidMonitor.csv: time, step, dt, total mass, kinetic energy,
// mean velocity, largest speed, density and pressure range over the real fluid particles.
#pragma once

#include "sph/functionObjects/FunctionObject.hpp"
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

// The function object 'fluidMonitor' (on by default in every fluid application: an entry
// 'fluidMonitor { type fluidMonitor; enabled no; }' switches it off, writeControl and
// writeInterval thin it out). It writes postProcessing/<name>.csv, one file for the whole run:
// a restart keeps the rows up to the restart time and appends (CsvWriter's resumeAfter).
template <class View>
class FluidMonitor : public FunctionObject
{
public:
    static constexpr int Dim = View::dim;

    static std::vector<std::string> keys() { return {}; }

    FluidMonitor(const FunctionObjectContext& c, const View& scene)
        : FunctionObject(c), ps_(scene.particles),
          csv_(c.caseDir / "postProcessing" / (c.name + ".csv"), columns(), c.resumeAfter)
    {
    }

    std::string summary() const override
    {
        return name() + " (fluidMonitor): mass, kinetic energy, velocity, density and pressure "
                        "range, " + schedule().describe() + " -> " + csv_.path().string();
    }

protected:
    void write(const RunState& now) override
    {
        const auto s = FluidSummary<Dim>::of(ps_);
        std::vector<double> row{now.time, double(now.step), now.deltaT, s.mass, s.kineticEnergy};
        for (int a = 0; a < Dim; ++a) row.push_back(s.meanVelocity[a]);
        row.insert(row.end(), {s.maxSpeed, s.rhoMin, s.rhoMax, s.pMin, s.pMax});
        csv_.row(row);
    }
    // Its rows are the states after each step (the initial state is the .vtp at time 0).
    bool writesInitialState() const override { return false; }

private:
    static std::vector<std::string> columns()
    {
        std::vector<std::string> c{"time", "step", "deltaT", "mass", "kineticEnergy"};
        const char* axes[] = {"meanUx", "meanUy", "meanUz"};
        for (int a = 0; a < Dim; ++a) c.push_back(axes[a]);
        c.insert(c.end(), {"maxSpeed", "rhoMin", "rhoMax", "pMin", "pMax"});
        return c;
    }

    const ParticleSet<Dim>& ps_;
    io::CsvWriter csv_;
};

} // namespace sph::functionObjects
