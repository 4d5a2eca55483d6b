// BodyMonitor: the motion and integrity of each body of a solid scene (the two rings), the
// function object ringBodies (below), one row per write in <case>/postProcessing/bodies.csv:
//   per body b:  xb, yb          centre of mass (in 3D also zb)
//                Uxb, Uyb        velocity of the centre of mass (in 3D also Uzb)
//                clustersb       connected clusters of the body's particles, two particles being
//                                connected when closer than 'linkDistance' (1.5 dx): 1 while the
//                                body is intact; fracture or tensile clumping splits it (issue 5)
//                largestb        share of the body's particles in its largest cluster
//   minGap       smallest distance between particles of different bodies, capped at
//                'contactRange' (the kernel support 2h: a value of 2h means the bodies do not
//                interact; below it they are in contact)
// Clusters by union-find over a cell list of cell size linkDistance (O(N)). Written for 2 and 3
// dimensions (the ...Of<Dim> templates; BodyState, BodyMonitor, ... are the 2D ones of the rings).
#pragma once

#include "sph/functionObjects/FunctionObject.hpp"
#include "sph/io/CsvWriter.hpp"
#include "sph/neighbour/CellList.hpp"
#include "sph/neighbour/PairLoop.hpp"
#include "sph/neighbour/Domain.hpp"
#include "sph/particles/ParticleSet.hpp"
#include "sph/setups/RunSettings.hpp"

#include <algorithm>
#include <limits>
#include <memory>
#include <numeric>
#include <string>
#include <utility>
#include <vector>

namespace sph::modules
{

template <int Dim>
struct BodyStateOf
{
    Vec<Dim> centre = Vec<Dim>::Zero(), velocity = Vec<Dim>::Zero();
    int clusters = 0;
    Real largestShare = 0;
};
using BodyState = BodyStateOf<2>;

template <int Dim>
class BodyClustersOf
{
public:
    // Clusters per body (bodies 0 .. nBodies-1) and the smallest distance between bodies.
    static std::vector<BodyStateOf<Dim>> measure(const ParticleSet<Dim>& ps,
                                                 const std::vector<int>& body, int nBodies,
                                                 Real linkDistance, Real contactRange,
                                                 Real& minGap)
    {
        const std::size_t n = ps.realCount();
        std::vector<BodyStateOf<Dim>> out(nBodies);
        std::vector<Real> mass(nBodies, 0.0);
        for (std::size_t i = 0; i < n; ++i)
        {
            const int b = body[i];
            mass[b] += ps.m[i];
            out[b].centre += ps.m[i] * ps.x[i];
            out[b].velocity += ps.m[i] * ps.v[i];
        }
        for (int b = 0; b < nBodies; ++b)
            if (mass[b] > 0)
            {
                out[b].centre /= mass[b];
                out[b].velocity /= mass[b];
            }

        std::vector<std::size_t> parent(n);
        std::iota(parent.begin(), parent.end(), 0);
        const auto find = [&](std::size_t a) {
            while (parent[a] != a) a = parent[a] = parent[parent[a]];
            return a;
        };
        Domain<Dim> free;  // no periodic axes
        CellList<Dim> cells;
        const Real range = std::max(linkDistance, contactRange);
        cells.build(ps.x, n, free, range);
        const Real link2 = linkDistance * linkDistance, range2 = range * range;
        Real gap2 = contactRange * contactRange;
        // Each pair once (j > i), on one thread: the union-find is not independent per particle.
        forEachNeighbourhood(cells, n, [&](std::size_t i, const auto& near) {
            near.forEachCandidate([&](std::size_t j) {
                if (j <= i) return;
                const Real r2 = (ps.x[i] - ps.x[j]).squaredNorm();
                if (r2 >= range2) return;
                if (body[i] != body[j])
                {
                    gap2 = std::min(gap2, r2);
                    return;
                }
                if (r2 >= link2) return;
                const std::size_t a = find(i), b = find(j);
                if (a != b) parent[std::max(a, b)] = std::min(a, b);
            });
        }, /*parallel=*/false);
        minGap = std::sqrt(gap2);

        std::vector<std::size_t> size(n, 0);
        std::vector<std::size_t> count(nBodies, 0);
        for (std::size_t i = 0; i < n; ++i)
        {
            ++size[find(i)];
            ++count[body[i]];
        }
        for (std::size_t i = 0; i < n; ++i)
            if (find(i) == i)
            {
                auto& s = out[body[i]];
                ++s.clusters;
                s.largestShare = std::max(s.largestShare, Real(size[i]) / Real(count[body[i]]));
            }
        return out;
    }
};

using BodyClusters = BodyClustersOf<2>;

// The bodies' state at one step, measured at most once a step (BodySampler) for the module's
// summary and for every bodies file.
template <int Dim>
struct BodySampleOf
{
    std::vector<BodyStateOf<Dim>> bodies;
    Real minGap = 0;
};
using BodySample = BodySampleOf<2>;

template <int Dim>
class BodySamplerOf
{
public:
    BodySamplerOf(const ParticleSet<Dim>& ps, const std::vector<int>& body, int nBodies,
                  Real linkDistance, Real contactRange)
        : ps_(ps), body_(body), nBodies_(nBodies), link_(linkDistance), contact_(contactRange)
    {
    }
    int bodies() const { return nBodies_; }

    // The state after 'step' (measured on the first call for that step).
    const BodySampleOf<Dim>& at(long step)
    {
        if (step != step_)
            sample_.bodies = BodyClustersOf<Dim>::measure(ps_, body_, nBodies_, link_, contact_,
                                                          sample_.minGap);
        step_ = step;
        return sample_;
    }

private:
    const ParticleSet<Dim>& ps_;
    const std::vector<int>& body_;
    int nBodies_;
    Real link_, contact_;
    long step_ = -1;
    BodySampleOf<Dim> sample_;
};
using BodySampler = BodySamplerOf<2>;

// The function object 'ringBodies' of ringCollisionSPH (its default entry 'bodies': every 10
// steps, the initial and the final state, in <case>/postProcessing/<name>.csv, so bodies.csv).
// The ring summary samples the bodies every 10 steps whatever this file's schedule, so a case
// may change it or switch it off:
//   functions { bodies { type ringBodies; writeInterval 1; } }   // or: enabled no;
template <int Dim>
class BodyMonitorOf : public functionObjects::FunctionObject
{
public:
    static std::vector<std::string> keys() { return {}; }

    // keepRowsUpTo >= 0: a restart after the row of that time (later rows are dropped, see
    // CsvWriter; the module passes the last scheduled row's time from the checkpoint, so an
    // interrupted run's final row goes).
    BodyMonitorOf(const functionObjects::FunctionObjectContext& c, BodySamplerOf<Dim>& sampler,
                  double keepRowsUpTo)
        : FunctionObject(c, "timeStep", 10),
          csv_(c.caseDir / "postProcessing" / (c.name + ".csv"), columns(sampler.bodies()),
               keepRowsUpTo),
          sampler_(sampler)
    {
    }

    std::string summary() const override
    {
        return name() + " (ringBodies): body centres, velocities, clusters, smallest gap, " +
               schedule().describe() + " -> " + csv_.path().string();
    }
    // The time of the last row written so far (-1: none), for the checkpoints.
    double lastRowTime() const { return lastRowTime_; }

protected:
    void write(const functionObjects::RunState& now) override
    {
        const BodySampleOf<Dim>& s = sampler_.at(now.step);
        std::vector<double> row{now.time};
        for (const auto& b : s.bodies)
        {
            for (int k = 0; k < Dim; ++k) row.push_back(b.centre[k]);
            for (int k = 0; k < Dim; ++k) row.push_back(b.velocity[k]);
            row.insert(row.end(), {double(b.clusters), b.largestShare});
        }
        row.push_back(s.minGap);
        csv_.row(row);
        lastRowTime_ = now.time;
    }

private:
    static std::vector<std::string> columns(int nBodies)
    {
        std::vector<std::string> c{"time"};
        const std::vector<const char*> quantities =
            Dim == 2 ? std::vector<const char*>{"x", "y", "Ux", "Uy", "clusters", "largest"}
                     : std::vector<const char*>{"x", "y", "z", "Ux", "Uy", "Uz", "clusters",
                                                "largest"};
        for (int b = 0; b < nBodies; ++b)
            for (const char* q : quantities) c.push_back(q + std::to_string(b));
        c.push_back("minGap");
        return c;
    }

    io::CsvWriter csv_;
    BodySamplerOf<Dim>& sampler_;
    double lastRowTime_ = -1;
};
using BodyMonitor = BodyMonitorOf<2>;

// The bodies files of a run: the function-object type 'type' (ringBodies, solidBodies) and its
// default entry 'bodies' added to the run's table, and the last row time of each file built, which
// every checkpoint keeps (saveTo) so that a restart continues each file after its last scheduled
// row (an interrupted run's final row is dropped).
template <int Dim>
class BodyFiles
{
public:
    BodyFiles(std::string type, BodySamplerOf<Dim>& sampler, const setups::RunSettings& settings)
        : type_(std::move(type)), sampler_(sampler), settings_(settings)
    {
    }

    template <class Table>
    void addTo(Table& table)
    {
        table.add(type_, BodyMonitorOf<Dim>::keys(),
                  [this](const functionObjects::FunctionObjectContext& c, const auto&) {
                      double keepRowsUpTo = c.resumeAfter;
                      if (settings_.start && settings_.startState().has(key(c.name)))
                          keepRowsUpTo = settings_.startState().get(key(c.name), 1)[0];
                      auto monitor = std::make_unique<BodyMonitorOf<Dim>>(c, sampler_,
                                                                          keepRowsUpTo);
                      files_.push_back(monitor.get());
                      return monitor;
                  });
        table.addDefault("bodies", type_);
    }

    void saveTo(io::StateMap& state) const
    {
        for (const BodyMonitorOf<Dim>* f : files_) state[key(f->name())] = {f->lastRowTime()};
    }

private:
    static std::string key(const std::string& name) { return "bodiesLastRow_" + name; }

    std::string type_;
    BodySamplerOf<Dim>& sampler_;
    const setups::RunSettings& settings_;
    std::vector<const BodyMonitorOf<Dim>*> files_;
};

} // namespace sph::modules
