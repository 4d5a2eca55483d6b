// parallel::ParticleDistribution<Dim, Reach>: the particles of one scene spread over the
// processes of a job, each process holding the particles of its own cells (Decomposition) and,
// at each force evaluation, a halo of the other processes' particles within the kernel support
// of its own; in the same order of summation as the serial run, so the rates are bit-identical.
//
// Why the sums match the serial run's term by term (neighbour/CellList.hpp, PairLoop.hpp): a
// particle sums its neighbours over the stencil's cells in index order and, within a cell, in
// the order the cell list lists them, which is the order they entered the counting sort. Here
//   (a) every process bins on the grid of the whole set (the bounding box reduced over all
//       processes: GlobalCellOrder),
//   (b) particles enter the sort in the order of a global key, each particle's index in the
//       serial run's array, carried with the particle (keys()) and renumbered at each
//       sortByCell as the serial sort would place it: the cell's start in the whole set (the
//       counts reduced over processes, prefix-summed) plus its rank within the cell,
//   (c) the halo holds every particle within the support of a process's own (each process's
//       bounding box, gathered, grown by the support, across periodic edges by the minimum
//       image), so no neighbour is missing; extra candidates beyond the support are skipped by
//       the pair loop as in the serial run,
//   (d) ghost walls' images (GhostWalls) are made by each process from its own particles and
//       sent in the halo like them: a plane wall's image of j is no nearer to i than j is, so
//       the images of the halo's particles are all that can be missing. An image's key places
//       it as the serial run does, after every real particle, by its source's key and then in
//       the order its source's images are made; its id is the serial one (-1 - source index).
// Each cell has one owner at each sortByCell (ownership by the cells of that sort's grid), so a
// cell's rank order is local. Between sorts, particles that leave their owner's cells migrate
// (migrate()), ownership still read on the last sort's grid.
// What a scene keeps per particle outside the ParticleSet travels with it ('carried': the rates
// the leapfrog's next kick and the transport velocity's next offset read), and a field the
// terms read at neighbours goes into the halo with the particles ('alongside': the transport
// velocity's offsets); both are records of doubles (Vec, Tensor, a rate record), sent as bytes.
//
// Usage (Scene's hooks, parallel/README.md):
//   distribution.distributeReplicated(ps, domain, support);  // every process built the whole set
//   each step:  distribution.migrate(ps);   each sortByCell: distribution.sortByCell(ps, ...);
//   each evaluation, after the state update:  clearHalo(ps); the walls' images (boundary
//       update); exchangeHalo(ps, support, domain); buildCells(cells, ...);
//   output:  gather(ps) (rank 0 receives the whole set in the serial run's array order).
#pragma once

#include "sph/core/FatalError.hpp"
#include "sph/core/Types.hpp"
#include "sph/neighbour/CellList.hpp"
#include "sph/neighbour/Domain.hpp"
#include "sph/parallel/Communicator.hpp"
#include "sph/parallel/Decomposition.hpp"
#include "sph/particles/ParticleSet.hpp"

#include <algorithm>
#include <array>
#include <cstdint>
#include <cstring>
#include <limits>
#include <numeric>
#include <string>
#include <utility>
#include <vector>

namespace sph::parallel
{

template <int Dim, int Reach>
class ParticleDistribution
{
public:
    using Cells = CellList<Dim, Reach>;

    ParticleDistribution(const Communicator& comm, Decomposition decomposition)
        : comm_(comm), decomposition_(std::move(decomposition))
    {
    }

    const Communicator& communicator() const { return comm_; }
    const Decomposition& decomposition() const { return decomposition_; }
    // The global order key of each own particle (index < realCount()).
    const std::vector<std::int64_t>& keys() const { return keys_; }
    // The key of local particle i: own, own wall image or halo.
    std::int64_t keyOf(std::size_t i) const
    {
        return i < keys_.size() ? keys_[i] : haloKeys_[i - keys_.size()];
    }
    // The other processes' particles and images in the halo.
    std::size_t haloCount() const { return haloKeys_.size() - ownImages_; }
    long globalCount() const { return comm_.sum(static_cast<long>(keys_.size())); }
    // The owner of each cell of the last sort's grid.
    const std::vector<int>& owners() const { return owners_; }

    // Every process built the same whole set (the serial run's array, before any sort): each
    // keeps its own cells' particles (keys: the array index), ordered as the serial sort does;
    // 'sort' false (a restart: the set is a checkpoint's, in the serial run's order): in the
    // order they have, their keys the array index.
    // 'carried' (may be null): one value per particle of the whole set, kept with its particle.
    template <class T = double>
    void distributeReplicated(ParticleSet<Dim>& ps, const Domain<Dim>& domain, Real support,
                              bool sort = true, std::vector<T>* carried = nullptr)
    {
        clearHalo(ps);
        const bool carry = carries(ps, carried);
        keys_.resize(ps.realCount());
        std::iota(keys_.begin(), keys_.end(), std::int64_t{0});
        decompose(ps, domain, support, true);
        std::vector<std::size_t> mine;
        for (std::size_t i = 0; i < ps.realCount(); ++i)
            if (ownerOf(ps.x[i]) == comm_.rank()) mine.push_back(i);
        keep(ps, mine, carry ? carried : nullptr);
        if (sort) renumber(ps, carry ? carried : nullptr);
    }

    // Scene::sortByCell across processes: re-decompose on the grid of the whole set, move each
    // particle to its cell's owner and order and renumber as the serial sort does.
    template <class T = double>
    void sortByCell(ParticleSet<Dim>& ps, const Domain<Dim>& domain, Real support,
                    std::vector<T>* carried = nullptr)
    {
        clearHalo(ps);
        decompose(ps, domain, support);
        migrate(ps, carried);
        renumber(ps, carried && carried->size() == ps.realCount() ? carried : nullptr);
    }

    // Send every own particle whose cell (on the last sort's grid) another process owns there;
    // 'carried' (may be null): one value per own particle, sent with it. Unless every process
    // has one per own particle (they are a past evaluation's), it is emptied on every process.
    template <class T = double>
    void migrate(ParticleSet<Dim>& ps, std::vector<T>* carried = nullptr)
    {
        clearHalo(ps);
        const bool carry = carries(ps, carried);
        const std::size_t p = static_cast<std::size_t>(comm_.size());
        const std::size_t size = recordSize(ps) + (carry ? Bytes<T>::width : 0);
        std::vector<std::vector<double>> send(p);
        std::vector<std::size_t> stay;
        for (std::size_t i = 0; i < ps.realCount(); ++i)
        {
            const int owner = ownerOf(ps.x[i]);
            if (owner == comm_.rank()) stay.push_back(i);
            else
            {
                auto& buffer = send[static_cast<std::size_t>(owner)];
                pack(ps, i, keys_[i], buffer);
                if (carry) Bytes<T>::pack((*carried)[i], buffer);
            }
        }
        const auto received = comm_.exchange(send);
        keep(ps, stay, carry ? carried : nullptr);
        for (const auto& buffer : received)
            for (std::size_t k = 0; k < buffer.size(); k += size)
            {
                const Record r = unpack(buffer, k, ps);
                ps.addReal(r.x, r.v, r.rho, r.m, static_cast<ParticleType>(r.type));
                ps.p.back() = r.p;
                ps.id.back() = r.id;
                if (!ps.wallDistance.empty()) ps.wallDistance.push_back(r.wallDistance);
                keys_.push_back(r.key);
                if (carry) carried->push_back(Bytes<T>::unpack(buffer, k + recordSize(ps)));
            }
        // Own particles in key order (the order changes no sum; it keeps the arrays tidy).
        std::vector<std::size_t> order(keys_.size());
        std::iota(order.begin(), order.end(), std::size_t{0});
        std::sort(order.begin(), order.end(),
                  [&](std::size_t a, std::size_t b) { return keys_[a] < keys_[b]; });
        ps.permuteReal(order);
        ParticleSet<Dim>::permuteField(keys_, order);
        if (carry) ParticleSet<Dim>::permuteField(*carried, order);
    }

    // The other processes' particles within 'support' of this process's own, appended after the
    // real particles (in the ghost slots; they keep their type and id, and ghostViscousVelocity
    // is their own velocity, so terms see them as the real particles they are). The ghost slots
    // hold nothing but this process's wall images, made from its own particles after the last
    // halo was cleared (clearHalo, then GhostWalls::update): they stay, with their keys and
    // the serial run's ids, and go into the other processes' halos with the real particles.
    // 'alongside' (may be null; every process alike): one value per own particle and own image
    // (ps.size()), sent with them; the halo's are appended.
    template <class T = double>
    void exchangeHalo(ParticleSet<Dim>& ps, Real support, const Domain<Dim>& domain,
                      std::vector<T>* alongside = nullptr)
    {
        if (alongside && alongside->size() != ps.size())
            throw FatalError("parallel halo: " + std::to_string(alongside->size()) +
                             " values sent alongside " + std::to_string(ps.size()) +
                             " particles and images");
        const std::size_t size = recordSize(ps) + (alongside ? Bytes<T>::width : 0);
        haloKeys_.clear();
        const std::size_t n = ps.realCount(), p = static_cast<std::size_t>(comm_.size());
        keyImages(ps, n);
        std::vector<double> box(2 * Dim);
        for (int a = 0; a < Dim; ++a)
        {
            box[a] = std::numeric_limits<double>::max();
            box[Dim + a] = std::numeric_limits<double>::lowest();
        }
        for (std::size_t i = 0; i < n; ++i)
            for (int a = 0; a < Dim; ++a)
            {
                box[a] = std::min(box[a], ps.x[i][a]);
                box[Dim + a] = std::max(box[Dim + a], ps.x[i][a]);
            }
        const std::vector<double> boxes = comm_.allGather(box);
        std::vector<std::vector<double>> send(p);
        const Real support2 = support * support;
        const std::size_t mine = ps.size();  // own particles and own images
        haloSent_.assign(p, {});
        for (std::size_t q = 0; q < p; ++q)
        {
            if (static_cast<int>(q) == comm_.rank()) continue;
            const double* b = &boxes[q * 2 * Dim];
            if (b[0] > b[Dim]) continue;  // q owns nothing
            for (std::size_t i = 0; i < mine; ++i)
            {
                Real d2 = 0;
                for (int a = 0; a < Dim; ++a)
                {
                    const Real d = distanceToRange(ps.x[i][a], b[a], b[Dim + a], domain, a);
                    d2 += d * d;
                }
                if (d2 > support2) continue;
                haloSent_[q].push_back(i);
                pack(ps, i, keyOf(i), send[q]);
                if (alongside) Bytes<T>::pack((*alongside)[i], send[q]);
            }
        }
        const auto received = comm_.exchange(send);
        haloSources_ = mine;
        for (const auto& buffer : received)
            for (std::size_t k = 0; k < buffer.size(); k += size)
            {
                const Record r = unpack(buffer, k, ps);
                ps.x.push_back(r.x);
                ps.v.push_back(r.v);
                ps.rho.push_back(r.rho);
                ps.p.push_back(r.p);
                ps.m.push_back(r.m);
                ps.type.push_back(r.type);
                ps.id.push_back(r.id);
                ps.ghostViscousVelocity.push_back(r.viscous);
                if (!ps.wallDistance.empty()) ps.wallDistance.push_back(r.wallDistance);
                haloKeys_.push_back(r.key);
                if (alongside) alongside->push_back(Bytes<T>::unpack(buffer, k + recordSize(ps)));
            }
    }

    // A field of the last halo's particles from their owners: 'values' holds one per own
    // particle and own image (as exchangeHalo's 'alongside'); the halo's are appended, in the
    // halo's order. For a field computed in a pass over the own particles after the halo was
    // made that the terms read at neighbours (an elastic solid's kernel normalisation).
    template <class T>
    void exchangeHaloValues(std::vector<T>& values) const
    {
        if (values.size() != haloSources_)
            throw FatalError("parallel halo: " + std::to_string(values.size()) + " values for " +
                             std::to_string(haloSources_) + " particles and images");
        std::vector<std::vector<double>> send(haloSent_.size());
        for (std::size_t q = 0; q < haloSent_.size(); ++q)
            for (std::size_t i : haloSent_[q]) Bytes<T>::pack(values[i], send[q]);
        for (const auto& buffer : comm_.exchange(send))
            for (std::size_t k = 0; k < buffer.size(); k += Bytes<T>::width)
                values.push_back(Bytes<T>::unpack(buffer, k));
    }

    // Drop the halo and the wall images (the ghost slots and the wall distances past the real
    // particles).
    void clearHalo(ParticleSet<Dim>& ps)
    {
        ps.clearGhosts();
        if (ps.wallDistance.size() > ps.realCount()) ps.wallDistance.resize(ps.realCount());
        haloKeys_.clear();
        ownImages_ = 0;
    }

    // The cell list of the own and halo particles on the grid of the whole set, each cell
    // listing its particles in key order (the serial run's).
    void buildCells(Cells& cells, const ParticleSet<Dim>& ps, const Domain<Dim>& domain,
                    Real support)
    {
        const auto [lower, upper] = globalBox(ps, ps.size());  // images too, as serially
        order_.resize(ps.size());
        std::iota(order_.begin(), order_.end(), std::size_t{0});
        std::sort(order_.begin(), order_.end(),
                  [&](std::size_t a, std::size_t b) { return keyOf(a) < keyOf(b); });
        const GlobalCellOrder<Dim> global{lower, upper, &order_};
        cells.build(ps.x, ps.size(), domain, support, &global);
    }

    // Rank 0: the whole set, real particles in the serial run's array order (key order); the
    // other ranks: an empty set.
    ParticleSet<Dim> gather(const ParticleSet<Dim>& ps) const
    {
        if (ps.realCount() != keys_.size())
            throw FatalError("parallel gather: " + std::to_string(ps.realCount()) +
                             " particles, " + std::to_string(keys_.size()) + " keys");
        std::vector<double> mine;
        for (std::size_t i = 0; i < ps.realCount(); ++i) pack(ps, i, keys_[i], mine);
        const auto all = comm_.gatherToMaster(mine);
        ParticleSet<Dim> whole;
        if (!comm_.master()) return whole;
        std::vector<Record> records;
        for (const auto& buffer : all)
            for (std::size_t k = 0; k < buffer.size(); k += recordSize(ps))
                records.push_back(unpack(buffer, k, ps));
        const std::size_t n = records.size();
        std::vector<Record> byKey(n);
        std::vector<bool> seen(n, false);
        for (const Record& r : records)
        {
            if (r.key < 0 || static_cast<std::size_t>(r.key) >= n || seen[r.key])
                throw FatalError("parallel gather: particle key " + std::to_string(r.key) +
                                 " out of range or held twice (" + std::to_string(n) +
                                 " particles)");
            seen[r.key] = true;
            byKey[r.key] = r;
        }
        std::vector<Vec<Dim>> x(n), v(n);
        std::vector<Real> rho(n), p(n), m(n), wd;
        std::vector<int> type(n);
        std::vector<std::int64_t> id(n);
        for (std::size_t k = 0; k < n; ++k)
        {
            x[k] = byKey[k].x, v[k] = byKey[k].v, rho[k] = byKey[k].rho, p[k] = byKey[k].p;
            m[k] = byKey[k].m, type[k] = byKey[k].type, id[k] = byKey[k].id;
            if (!ps.wallDistance.empty()) wd.push_back(byKey[k].wallDistance);
        }
        whole.assignReal(x, v, rho, p, m, type, id);
        whole.wallDistance = wd;
        return whole;
    }

    // Rank 0: 'values' (the same number per own particle on every process, e.g. Dim components
    // of a rate) of the whole set, in the serial run's array order; the other ranks: empty.
    std::vector<double> gatherValues(const std::vector<double>& values) const
    {
        const long total = comm_.sum(static_cast<long>(values.size()));
        const long count = globalCount();
        if (count == 0) return {};
        const auto width = static_cast<std::size_t>(total / count);
        if (static_cast<long>(width) * count != total ||
            comm_.any(values.size() != width * keys_.size()))
            throw FatalError("parallel gather: " + std::to_string(total) + " values are not " +
                             "the same number per particle of " + std::to_string(count));
        std::vector<double> mine;
        mine.reserve(values.size() + keys_.size());
        for (std::size_t i = 0; i < keys_.size(); ++i)
        {
            mine.push_back(static_cast<double>(keys_[i]));
            mine.insert(mine.end(), values.begin() + i * width, values.begin() + (i + 1) * width);
        }
        const auto all = comm_.gatherToMaster(mine);
        std::vector<double> whole;
        if (!comm_.master()) return whole;
        whole.resize(static_cast<std::size_t>(total));
        for (const auto& buffer : all)
            for (std::size_t k = 0; k < buffer.size(); k += 1 + width)
                std::copy(buffer.begin() + k + 1, buffer.begin() + k + 1 + width,
                          whole.begin() + static_cast<std::size_t>(buffer[k]) * width);
        return whole;
    }

    // The owner of a position: the owner of its cell on the last sort's grid (clamped to it).
    int ownerOf(const Vec<Dim>& x) const { return owners_[sortGrid_.cellIndex(x)]; }

private:
    // Wall images' keys: after every real particle (keys below 2^40), by source key, then in
    // the order of their making (at most 256 images a particle, GhostWalls).
    static constexpr std::int64_t imageKeys = std::int64_t{1} << 40;
    static constexpr std::int64_t imagesPerParticle = 256;

    // The ghost slots [n, size) hold this process's own wall images (ids -1 - source index,
    // made source by source): their keys, and the serial run's ids.
    void keyImages(ParticleSet<Dim>& ps, std::size_t n)
    {
        ownImages_ = ps.size() - n;
        if (!ps.wallDistance.empty()) ps.wallDistance.resize(ps.size(), 0.0);
        std::int64_t previous = -1, made = 0;
        for (std::size_t g = n; g < ps.size(); ++g)
        {
            const std::int64_t source = -1 - ps.id[g];
            if (source < 0 || static_cast<std::size_t>(source) >= n)
                throw FatalError("parallel halo: wall image " + std::to_string(g - n) +
                                 " has no own source particle");
            made = source == previous ? made + 1 : 0;
            previous = source;
            const std::int64_t key = keys_[static_cast<std::size_t>(source)];
            haloKeys_.push_back(imageKeys + key * imagesPerParticle + made);
            ps.id[g] = -1 - key;
        }
    }

    // The distance along axis a from x to the range [lo, hi] (the minimum image along a
    // periodic axis).
    static Real distanceToRange(Real x, Real lo, Real hi, const Domain<Dim>& domain, int a)
    {
        const auto outside = [&](Real y) { return std::max({lo - y, Real(0), y - hi}); };
        Real d = outside(x);
        if (domain.periodic[a])
        {
            const Real L = domain.length(a);
            d = std::min({d, outside(x - L), outside(x + L)});
        }
        return d;
    }

    // A carried or alongside value as doubles (its bytes; a record of doubles has no padding
    // a reader could see).
    template <class T>
    struct Bytes
    {
        static_assert(sizeof(T) % sizeof(double) == 0, "a record of doubles");
        static constexpr std::size_t width = sizeof(T) / sizeof(double);
        static void pack(const T& value, std::vector<double>& out)
        {
            const std::size_t at = out.size();
            out.resize(at + width);
            std::memcpy(static_cast<void*>(out.data() + at), static_cast<const void*>(&value),
                        sizeof(T));
        }
        static T unpack(const std::vector<double>& in, std::size_t k)
        {
            T value;
            std::memcpy(static_cast<void*>(&value), static_cast<const void*>(in.data() + k),
                        sizeof(T));
            return value;
        }
    };

    // Whether 'carried' holds one value per own particle on every process; if not, it is
    // emptied on every process (the values no longer belong to the particles).
    template <class T>
    bool carries(const ParticleSet<Dim>& ps, std::vector<T>* carried) const
    {
        if (!carried) return false;
        if (!comm_.any(carried->size() != ps.realCount())) return true;
        carried->clear();
        return false;
    }

    struct Record
    {
        Vec<Dim> x, v, viscous;
        Real rho, p, m, wallDistance;
        int type;
        std::int64_t id, key;
    };

    static std::size_t recordSize(const ParticleSet<Dim>& ps)
    {
        return 3 * Dim + 6 + (ps.wallDistance.empty() ? 0 : 1);
    }

    // A particle's record ('viscous': the viscous terms' velocity, a wall image's own, a real
    // particle's v).
    static void pack(const ParticleSet<Dim>& ps, std::size_t i, std::int64_t key,
                     std::vector<double>& out)
    {
        const std::size_t n = ps.realCount();
        const Vec<Dim>& viscous = i < n ? ps.v[i] : ps.ghostViscousVelocity[i - n];
        for (int a = 0; a < Dim; ++a) out.push_back(ps.x[i][a]);
        for (int a = 0; a < Dim; ++a) out.push_back(ps.v[i][a]);
        for (int a = 0; a < Dim; ++a) out.push_back(viscous[a]);
        out.push_back(ps.rho[i]);
        out.push_back(ps.p[i]);
        out.push_back(ps.m[i]);
        out.push_back(static_cast<double>(ps.type[i]));
        out.push_back(static_cast<double>(ps.id[i]));
        out.push_back(static_cast<double>(key));
        if (!ps.wallDistance.empty()) out.push_back(ps.wallDistance[i]);
    }

    static Record unpack(const std::vector<double>& in, std::size_t k, const ParticleSet<Dim>& ps)
    {
        Record r;
        for (int a = 0; a < Dim; ++a) r.x[a] = in[k++];
        for (int a = 0; a < Dim; ++a) r.v[a] = in[k++];
        for (int a = 0; a < Dim; ++a) r.viscous[a] = in[k++];
        r.rho = in[k++];
        r.p = in[k++];
        r.m = in[k++];
        r.type = static_cast<int>(in[k++]);
        r.id = static_cast<std::int64_t>(in[k++]);
        r.key = static_cast<std::int64_t>(in[k++]);
        r.wallDistance = ps.wallDistance.empty() ? 0.0 : in[k++];
        return r;
    }

    // Keep only the real particles 'which' (in that order), with their keys and carried values.
    template <class T>
    void keep(ParticleSet<Dim>& ps, const std::vector<std::size_t>& which, std::vector<T>* carried)
    {
        const auto pick = [&](const auto& field) {
            std::decay_t<decltype(field)> out;
            out.reserve(which.size());
            for (std::size_t i : which) out.push_back(field[i]);
            return out;
        };
        std::vector<Real> wallDistance;
        if (!ps.wallDistance.empty()) wallDistance = pick(ps.wallDistance);
        keys_ = pick(keys_);
        if (carried) *carried = pick(*carried);
        ps.assignReal(pick(ps.x), pick(ps.v), pick(ps.rho), pick(ps.p), pick(ps.m), pick(ps.type),
                      pick(ps.id));
        ps.wallDistance = std::move(wallDistance);
    }

    // The bounding box of the whole set: of the first 'count' local particles (own, or own
    // and halo), reduced over all processes.
    std::pair<Vec<Dim>, Vec<Dim>> globalBox(const ParticleSet<Dim>& ps, std::size_t count) const
    {
        std::vector<double> lo(Dim, std::numeric_limits<double>::max());
        std::vector<double> hi(Dim, std::numeric_limits<double>::lowest());
        for (std::size_t i = 0; i < count; ++i)
            for (int a = 0; a < Dim; ++a)
            {
                lo[a] = std::min(lo[a], ps.x[i][a]);
                hi[a] = std::max(hi[a], ps.x[i][a]);
            }
        comm_.minimum(lo);
        comm_.maximum(hi);
        Vec<Dim> lower, upper;
        for (int a = 0; a < Dim; ++a) lower[a] = lo[a], upper[a] = hi[a];
        if (lo[0] > hi[0]) lower = upper = Vec<Dim>::Zero();  // no particle anywhere
        return {lower, upper};
    }

    // The sort's grid (the whole set's), the global count of each of its cells and their owners
    // ('replicated': every process holds the whole set, so the counts are its own).
    void decompose(const ParticleSet<Dim>& ps, const Domain<Dim>& domain, Real support,
                   bool replicated = false)
    {
        const auto [lower, upper] = globalBox(ps, ps.realCount());
        order_.resize(ps.realCount());
        std::iota(order_.begin(), order_.end(), std::size_t{0});
        const GlobalCellOrder<Dim> global{lower, upper, &order_};
        sortGrid_.build(ps.x, ps.realCount(), domain, support, &global);
        cellCount_.assign(sortGrid_.cellCount(), 0);
        for (std::size_t i = 0; i < ps.realCount(); ++i) ++cellCount_[sortGrid_.cellOf(i)];
        if (!replicated) comm_.sum(cellCount_);
        std::array<int, 3> cells{1, 1, 1};
        for (int a = 0; a < Dim; ++a) cells[a] = sortGrid_.cellsPerAxis()[a];
        owners_ = decomposition_.owners(cells, cellCount_);
    }

    // After decompose() and the migration to the cells' owners: order the own particles by
    // (cell, key) and give each the index the serial sort gives it: its cell's start in the
    // whole set plus its rank within the cell. 'carried' (may be null) is ordered alike.
    template <class T>
    void renumber(ParticleSet<Dim>& ps, std::vector<T>* carried)
    {
        const std::size_t n = ps.realCount();
        std::vector<std::size_t> cell(n), order(n);
        for (std::size_t i = 0; i < n; ++i) cell[i] = sortGrid_.cellIndex(ps.x[i]);
        std::iota(order.begin(), order.end(), std::size_t{0});
        std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
            return cell[a] != cell[b] ? cell[a] < cell[b] : keys_[a] < keys_[b];
        });
        std::vector<long> start(cellCount_.size() + 1, 0);
        for (std::size_t c = 0; c < cellCount_.size(); ++c) start[c + 1] = start[c] + cellCount_[c];
        ps.permuteReal(order);
        if (carried) ParticleSet<Dim>::permuteField(*carried, order);
        std::vector<std::int64_t> renumbered(n);
        for (std::size_t k = 0; k < n; ++k)
        {
            const std::size_t c = cell[order[k]];
            const bool sameCell = k > 0 && cell[order[k - 1]] == c;
            renumbered[k] = sameCell ? renumbered[k - 1] + 1 : start[c];
            if (owners_[c] != comm_.rank())
                throw FatalError("parallel sort: a particle of cell " + std::to_string(c) +
                                 " is on process " + std::to_string(comm_.rank()) +
                                 ", not on its owner " + std::to_string(owners_[c]));
        }
        keys_ = renumbered;
    }

    const Communicator& comm_;
    Decomposition decomposition_;
    std::vector<std::int64_t> keys_;
    std::vector<std::int64_t> haloKeys_;  // of the ghost slots: own wall images, then the halo
    std::size_t ownImages_ = 0;           // own wall images at the start of the ghost slots
    std::vector<std::vector<std::size_t>> haloSent_;  // of the last halo: what went to whom
    std::size_t haloSources_ = 0;                     // own particles and images it was made of
    Cells sortGrid_;               // the grid of the last sort (ownership between sorts)
    std::vector<long> cellCount_;  // the whole set's particles per cell at the last sort
    std::vector<int> owners_;      // the owner of each cell of sortGrid_
    std::vector<std::size_t> order_;
};

} // namespace sph::parallel
