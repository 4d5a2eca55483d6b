// DamBreakMonitor: the dam-break measurements of Martin & Moyce (1952), the function object
// 'damBreakFront' of damBreakSPH (its default entry 'damBreak': every step and the initial
// state, in <case>/postProcessing/<name>.csv, so damBreak.csv):
//   front z     leading edge on the floor: the largest x of a fluid particle less than 3 dx
//               above the floor, plus dx/2 (particle centres sit dx/2 inside the fluid);
//   column h    residual column height on the left wall: the largest y of a fluid particle less
//               than 3 dx from the wall, plus dx/2;
// both dimensional and as Z = z/a, H = h/a, T = t sqrt(2 g / a) (a = column width), and the total
// mass, kinetic, potential (about y = 0) and total energy, and the number of fluid particles
// behind a wall surface at any depth (0 in a sound run; the blow-up guard stops the run once one
// is more than dx/2 behind). A case's entry may thin it out or switch it off:
//   functions { damBreak { type damBreakFront; writeInterval 10; } }   // or: enabled no;
#pragma once

#include "sph/functionObjects/FunctionObject.hpp"
#include "sph/io/CsvWriter.hpp"
#include "sph/particles/ParticleSet.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <limits>

namespace sph::modules
{

// Walls: the scene's boundary, asked walls.behindSurface(x) whether a position lies behind a wall
// surface, at any depth (a
// template parameter, not a std::function: it is asked once per particle each step).
template <class Walls>
class DamBreakMonitor : public functionObjects::FunctionObject
{
public:
    static std::vector<std::string> keys() { return {}; }

    // A restart (c.resumeAfter >= 0) keeps the file's rows up to that time (see CsvWriter).
    DamBreakMonitor(const functionObjects::FunctionObjectContext& c, const ParticleSet<2>& ps,
                    const Walls& walls, Real columnWidth, Real dx, Real g)
        : FunctionObject(c),
          csv_(c.caseDir / "postProcessing" / (c.name + ".csv"),
               {"time", "T", "front", "Z", "columnHeight", "H", "mass", "kineticEnergy",
                "potentialEnergy", "totalEnergy", "particlesBehindWalls"},
               c.resumeAfter),
          ps_(ps), walls_(walls), a_(columnWidth), dx_(dx), g_(g)
    {
    }

    std::string summary() const override
    {
        return name() + " (damBreakFront): front and column height, energies, " +
               schedule().describe() + " -> " + csv_.path().string();
    }

protected:
    void write(const functionObjects::RunState& now) override
    {
        const ParticleSet<2>& ps = ps_;
        Real front = 0, height = 0, mass = 0, ke = 0, pe = 0;
        long behind = 0;
        for (std::size_t i = 0; i < ps.realCount(); ++i)
        {
            if (ps.type[i] != static_cast<int>(ParticleType::Fluid)) continue;
            const auto& x = ps.x[i];
            if (x[1] < 3 * dx_) front = std::max(front, x[0] + 0.5 * dx_);
            if (x[0] < 3 * dx_) height = std::max(height, x[1] + 0.5 * dx_);
            mass += ps.m[i];
            ke += 0.5 * ps.m[i] * ps.v[i].squaredNorm();
            pe += ps.m[i] * g_ * x[1];
            behind += walls_.behindSurface(x) ? 1 : 0;
        }
        const Real T = now.time * std::sqrt(2 * g_ / a_);
        csv_.row({now.time, T, front, front / a_, height, height / a_, mass, ke, pe, ke + pe,
                  double(behind)});
    }

private:
    io::CsvWriter csv_;
    const ParticleSet<2>& ps_;
    const Walls& walls_;
    Real a_, dx_, g_;
};

} // namespace sph::modules
