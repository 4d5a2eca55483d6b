// parallel::GatheredOutput<Scene>: what a run tail (setups/FluidRunSettings' runFluidScene)
// needs to run a decomposed scene as it runs a serial one. Rank 0 holds the whole particle set
// gathered in the serial run's array order (ParticleDistribution::gather), refreshed after
// every step and before every write; the function objects (monitors, probes) see that set, so
// the monitors' CSVs are the serial run's, byte for byte. The particles are written as one
// piece per process (each its own particles, in the order it holds them) with rank 0's .pvtp
// naming them, or, with 'parallelOutput gathered;', as the whole set by rank 0: then the .vtp
// and .pvd are the serial run's, byte for byte.
// The time loop's hooks (ProcessHooks, scene/Checkpointer.hpp): dt from the fastest particle of
// all processes, a blow-up seen by any process stops all of them (rank 0 reports it and writes
// the blow-up dumps of the gathered sets),
// checkpoints hold the gathered set (written by rank 0)
// and a restart hands each process its own part of the checkpoint's set, a stop signal caught
// by any process stops all, and rank 0's reading of stopAt is every process's. In a serial run
// (no distribution) everything here is the identity: particles() is the scene's own set and no
// hook is set.
#pragma once

#include "sph/core/FatalError.hpp"
#include "sph/io/Checkpoint.hpp"
#include "sph/io/VtpWriter.hpp"
#include "sph/parallel/Communicator.hpp"
#include "sph/particles/ParticleSet.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <functional>
#include <limits>
#include <map>
#include <optional>
#include <set>
#include <string>
#include <utility>
#include <vector>

namespace sph::parallel
{

// Thrown on the processes other than rank 0 when rank 0 reports the error (a bad case, a
// blow-up): they exit 1 without a message of their own.
struct ReportedByMaster : FatalError
{
    ReportedByMaster() : FatalError("(reported by process 0)") {}
};

template <class Scene>
class GatheredOutput
{
public:
    static constexpr int Dim = Scene::Dim;

    explicit GatheredOutput(Scene& scene) : scene_(scene), distribution_(scene.distribution())
    {
        gather();
    }

    bool decomposed() const { return distribution_ != nullptr; }
    // This process writes the output and runs the function objects: rank 0, or a serial run.
    bool writes() const { return !distribution_ || distribution_->communicator().master(); }
    // The particles output sees: the scene's own (serial), the whole gathered set (rank 0).
    const ParticleSet<Dim>& particles() const
    {
        return distribution_ ? whole_ : scene_.particles();
    }
    // Refresh the gathered set (a collective call: every process makes it), and the scene's
    // per-particle state of gatherStateWith.
    void gather()
    {
        if (!distribution_) return;
        whole_ = distribution_->gather(scene_.particles());
        if (!ownState_) return;
        const io::StateMap whole = wholeStateOf(ownState_());
        if (writes()) gathered_(whole_, whole);
    }
    // Also gather the per-particle state 'own' gives (each entry the same number of values per
    // own particle: an elastic solid's stress and body labels) at every gather(); 'gathered'
    // receives the whole set and that state, in the serial run's order, on rank 0.
    void gatherStateWith(std::function<io::StateMap()> own,
                         std::function<void(const ParticleSet<Dim>&, const io::StateMap&)>
                             gathered)
    {
        ownState_ = std::move(own);
        gathered_ = std::move(gathered);
    }
    // Each write's point arrays besides the particles' fields: of the own particles (a piece)
    // and of the whole set (rank 0, 'parallelOutput gathered'; after gather()).
    std::function<std::vector<io::PointArray>()> ownArrays, wholeArrays;
    // The per-particle 'own' state of every process in the serial run's order (a collective
    // call; rank 0 gets the whole, the others empty entries).
    io::StateMap wholeStateOf(const io::StateMap& own) const
    {
        io::StateMap whole;
        for (const std::string& key : unionOfKeys(distribution_->communicator(), own))
        {
            const auto entry = own.find(key);
            whole[key] = distribution_->gatherValues(entry == own.end() ? std::vector<double>{}
                                                                        : entry->second);
        }
        return whole;
    }

    // make() on rank 0 only (it may open files or refuse the case); its error is every
    // process's, reported by rank 0.
    template <class Make>
    auto onMaster(Make&& make) -> decltype(make())
    {
        if (!distribution_) return make();
        const Communicator& comm = distribution_->communicator();
        decltype(make()) made{};
        std::string error;
        if (comm.master())
        {
            try
            {
                made = make();
            }
            catch (const FatalError& e)
            {
                error = e.what();
            }
        }
        if (!comm.broadcast(error).empty())
        {
            if (comm.master()) throw FatalError(error);
            throw ReportedByMaster();
        }
        return made;
    }

    // 'gathered' (controlDict parallelOutput gathered): rank 0 writes the whole set as one
    // .vtp; otherwise each process writes its piece and rank 0 the .pvtp.
    template <class Loop>
    void attach(Loop& loop, io::VtpWriter& writer, bool gathered)
    {
        if (!distribution_) return;
        const Communicator& comm = distribution_->communicator();
        loop.processes.decomposed = true;
        loop.processes.maxOverProcesses = [&comm](Real speed) {
            return comm.maximum(std::isfinite(speed) ? speed : std::numeric_limits<Real>::max());
        };
        loop.processes.firstFailure = [&comm](const std::optional<std::string>& failure) {
            if (!comm.any(failure.has_value())) return failure;
            // Rank 0's diagnosis if it has one, else the lowest failing rank's.
            const std::vector<long> failed = comm.allGather(failure ? 1L : 0L);
            int first = 0;
            while (failed[static_cast<std::size_t>(first)] == 0) ++first;
            std::vector<double> text;
            if (comm.rank() == first)
                for (char c : *failure) text.push_back(static_cast<double>(c));
            const auto all = comm.gatherToMaster(text);
            // The others stop after the blow-up dumps (TimeLoop::fail), quietly.
            if (!comm.master()) return std::optional<std::string>("(reported by process 0)");
            std::string diagnosis;
            for (double c : all[static_cast<std::size_t>(first)])
                diagnosis += static_cast<char>(c);
            if (first != 0) diagnosis = "on process " + std::to_string(first) + ": " + diagnosis;
            return std::optional<std::string>(diagnosis);
        };
        loop.processes.write = [this, &writer, &comm, gathered](Real time) {
            gather();  // the function objects that sample at writes read it
            if (gathered)
            {
                if (writes())
                    writer.write(whole_, time,
                                 wholeArrays ? wholeArrays() : std::vector<io::PointArray>{});
                return;
            }
            // The write's number is rank 0's (the others' writers list nothing); the .pvtp
            // names the pieces once every process has written its own.
            std::vector<double> number{static_cast<double>(writer.nextNumber())};
            comm.broadcast(number);
            std::string failed;
            try
            {
                writer.writePiece(scene_.particles(), time,
                                  static_cast<std::size_t>(number[0]), comm.rank(),
                                  ownArrays ? ownArrays() : std::vector<io::PointArray>{});
            }
            catch (const FatalError& e)
            {
                failed = e.what();
            }
            if (comm.any(!failed.empty()))
            {
                if (!comm.master()) throw ReportedByMaster();
                throw FatalError(!failed.empty() ? failed
                                                 : "a process could not write its piece of the "
                                                   "output at time " + std::to_string(time) +
                                                   " (disk full?); the files written before are "
                                                   "complete and listed in the .pvd");
            }
            if (writes()) writer.writePieces(time, comm.size());
        };
        loop.processes.writes = writes();
        loop.processes.whole = [this]() -> const ParticleSet<Dim>& {
            gather();
            return whole_;
        };
        loop.processes.wholeState = [this](const io::StateMap& own) {
            return wholeStateOf(own);
        };
        loop.processes.countsOverProcesses = [&comm](const TypeCounts& here) {
            return summed(comm, here);
        };
        loop.processes.keepOwn = [this] { scene_.keepOwnParticles(); };
        loop.processes.wholeOf = [this](const ParticleSet<Dim>& own) {
            return distribution_->gather(own);
        };
        loop.processes.maxLong = [&comm](long x) { return maxOf(comm, x); };
        loop.processes.fromMaster = [&comm](long x) {
            return std::stol(comm.broadcast(std::to_string(x)));
        };
        loop.processes.quietStop = [] { throw ReportedByMaster(); };
    }

private:
    using TypeCounts = std::map<std::int64_t, std::size_t>;

    // Particles per type summed over all processes (types are small non-negative integers,
    // ParticleType: one slot each).
    static TypeCounts summed(const Communicator& comm, const TypeCounts& here)
    {
        long slots = 0;
        for (const auto& entry : here) slots = std::max(slots, static_cast<long>(entry.first) + 1);
        std::vector<long> counts(static_cast<std::size_t>(maxOf(comm, slots)), 0);
        for (const auto& [type, n] : here)
            counts[static_cast<std::size_t>(type)] = static_cast<long>(n);
        comm.sum(counts);
        TypeCounts total;
        for (std::size_t t = 0; t < counts.size(); ++t)
            if (counts[t] > 0)
                total[static_cast<std::int64_t>(t)] = static_cast<std::size_t>(counts[t]);
        return total;
    }

    // The keys of every process's 'state', in order, on every process (a process that owns no
    // particle may have no entry for a per-particle field).
    static std::vector<std::string> unionOfKeys(const Communicator& comm, const io::StateMap& state)
    {
        std::vector<double> names;
        for (const auto& entry : state)
        {
            for (char c : entry.first) names.push_back(static_cast<double>(c));
            names.push_back('\n');
        }
        std::string all;
        for (const auto& buffer : comm.gatherToMaster(names))
            for (double c : buffer) all += static_cast<char>(c);
        std::set<std::string> keys;
        std::string key;
        for (char c : comm.broadcast(all))
        {
            if (c != '\n') key += c;
            else keys.insert(std::exchange(key, std::string()));
        }
        return {keys.begin(), keys.end()};
    }

    static long maxOf(const Communicator& comm, long x)
    {
        const std::vector<long> all = comm.allGather(x);
        return *std::max_element(all.begin(), all.end());
    }

    Scene& scene_;
    const typename Scene::Distribution* distribution_;
    ParticleSet<Dim> whole_;
    std::function<io::StateMap()> ownState_;
    std::function<void(const ParticleSet<Dim>&, const io::StateMap&)> gathered_;
};

} // namespace sph::parallel
