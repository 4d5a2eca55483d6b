// ParticleCheckpoint: a ParticleSet's real particles to and from a checkpoint (io::Checkpoint),
// in the set's current order, every bit kept (x, v as count x Dim doubles; rho, p, m; type, id;
// wallDistance when the set has it).
// Ghosts are not stored: the boundary regenerates them before every force evaluation.
#pragma once

#include "sph/core/FatalError.hpp"
#include "sph/io/Checkpoint.hpp"
#include "sph/particles/ParticleSet.hpp"

#include <map>
#include <string>

namespace sph
{

template <int Dim>
void saveParticles(const ParticleSet<Dim>& ps, io::CheckpointData& d)
{
    const std::size_t n = ps.realCount();
    d.dim = Dim;
    d.particleCount = n;
    auto vectors = [&](const std::vector<Vec<Dim>>& field) {
        std::vector<double> flat(n * Dim);
        for (std::size_t i = 0; i < n; ++i)
            for (int a = 0; a < Dim; ++a) flat[i * Dim + a] = field[i][a];
        return flat;
    };
    d.doubles["x"] = vectors(ps.x);
    d.doubles["v"] = vectors(ps.v);
    d.doubles["rho"].assign(ps.rho.begin(), ps.rho.begin() + n);
    d.doubles["p"].assign(ps.p.begin(), ps.p.begin() + n);
    d.doubles["m"].assign(ps.m.begin(), ps.m.begin() + n);
    d.integers["type"].assign(ps.type.begin(), ps.type.begin() + n);
    d.integers["id"].assign(ps.id.begin(), ps.id.begin() + n);
    if (!ps.wallDistance.empty()) d.doubles["wallDistance"] = ps.wallDistance;
}

// How many real particles of each type a set has (the check of a checkpoint against the case).
template <int Dim>
std::map<std::int64_t, std::size_t> particlesPerType(const ParticleSet<Dim>& ps)
{
    std::map<std::int64_t, std::size_t> count;
    for (std::size_t i = 0; i < ps.realCount(); ++i) ++count[ps.type[i]];
    return count;
}

// The particles of a checkpoint. 'expected' is how many particles of each type the case
// generates: the checkpoint must hold as many (else the geometry changed since it was written);
// 'wallDistances': whether the case's walls give each particle its wall distance.
// 'fluidMayLeave': the case has open sides (fluid leaving through them is removed), so the
// checkpoint may hold fewer fluid particles than the case generates, never more.
template <int Dim>
ParticleSet<Dim> restoreParticles(const io::CheckpointData& d,
                                  std::map<std::int64_t, std::size_t> countHere,
                                  bool wallDistances, bool fluidMayLeave = false)
{
    if (d.dim != Dim)
        throw FatalError(d.source, 0, "", "the checkpoint is " + std::to_string(d.dim) +
                                              "-dimensional, this application " +
                                              std::to_string(Dim) + "-dimensional");
    const std::size_t n = d.particleCount;
    const auto& type = d.integerField("type");
    // As many particles of each type as the case generates (any type but ghosts, which are
    // never stored).
    std::map<std::int64_t, std::size_t> countThere;
    for (auto t : type)
    {
        if (t < 0 || t > 1000 || t == static_cast<int>(ParticleType::Ghost))
            throw FatalError(d.source, 0, "type", "particle type " + std::to_string(t) +
                                                      " cannot be in a checkpoint");
        ++countThere[t];
    }
    const auto fluid = static_cast<std::int64_t>(ParticleType::Fluid);
    if (fluidMayLeave && countThere[fluid] <= countHere[fluid])
        countHere[fluid] = countThere[fluid];
    if (countThere[fluid] == 0) countThere.erase(fluid);
    if (countHere[fluid] == 0) countHere.erase(fluid);
    std::size_t expectedCount = 0;
    for (const auto& [t, k] : countHere) expectedCount += k;
    if (n != expectedCount || countHere != countThere)
        throw FatalError(d.source, 0, "",
                         "the checkpoint holds " + std::to_string(n) +
                             " particles, the case generates " +
                             std::to_string(expectedCount) +
                             " (or of other types): the geometry or dx changed since it was "
                             "written. Restore the case, or start afresh (startFrom startTime;)");
    const auto& x = d.doubleField("x", Dim);
    const auto& v = d.doubleField("v", Dim);
    std::vector<Vec<Dim>> xs(n), vs(n);
    for (std::size_t i = 0; i < n; ++i)
        for (int a = 0; a < Dim; ++a)
        {
            xs[i][a] = x[i * Dim + a];
            vs[i][a] = v[i * Dim + a];
        }
    ParticleSet<Dim> ps;
    const auto& ids = d.integerField("id");
    ps.assignReal(std::move(xs), std::move(vs), d.doubleField("rho", 1), d.doubleField("p", 1),
                  d.doubleField("m", 1), std::vector<int>(type.begin(), type.end()),
                  std::vector<std::int64_t>(ids.begin(), ids.end()));
    if (wallDistances == (d.doubles.count("wallDistance") == 0))
        throw FatalError(d.source, 0, "wallDistance",
                         "the case's walls and the checkpoint disagree on particle wall distances "
                         "(written with another wall treatment?)");
    if (wallDistances) ps.wallDistance = d.doubleField("wallDistance", 1);
    return ps;
}

// The particles of a checkpoint, checked against 'expected', the set the case generates.
template <int Dim>
ParticleSet<Dim> restoreParticles(const io::CheckpointData& d, const ParticleSet<Dim>& expected,
                                  bool fluidMayLeave = false)
{
    return restoreParticles<Dim>(d, particlesPerType(expected), !expected.wallDistance.empty(),
                                 fluidMayLeave);
}

} // namespace sph
