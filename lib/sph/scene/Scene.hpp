// Scene<Model, Material>: one SPH scene, fluid or solid, assembled at compile time from a Model
// (a struct of type aliases naming the kernel, equation of state, term list, wall treatment and
// integrator of one application) and its material (materials/WeaklyCompressibleFluid: Tait
// pressure with the wall floor; materials/ElasticSolid: the stress and its rates). The scene
// names no term: its rate record is composed from the fields the terms declare
// (terms/Rates.hpp), the terms' contract is checked at compile time (terms/TermList.hpp), and
// everything a material does differently is asked of the material.
//
// One evaluation of the rates (computeRates) is, in order:
//   1. the material's state from the particles' (pressure; for a solid also sigma / rho^2, ...),
//   2. ghosts rebuilt from the new state (boundary),
//   3. cell list rebuilt (counting sort) over real particles and ghosts; the material's pass
//      before the pair loop, if any (the solid's kernel normalisation),
//   4. ONE fused neighbour loop (neighbour/PairLoop.hpp) in gather form: each real particle
//      sums all listed pair terms over its neighbours, then adds the per-particle and finish
//      terms. Each particle writes only its own rates, so OpenMP needs no atomics and results
//      are bit-identical for any thread count. A particle that does not move sums only the
//      density terms (or nothing, when its density is fixed), as its material says; the loop
//      is compiled for the terms the case switches on (TermList::withActive: a term that is
//      off costs nothing per pair) and evaluates W(r) only when one of those needs it.
#pragma once

#include "sph/core/FatalError.hpp"
#include "sph/core/MemoryUse.hpp"
#include "sph/core/Types.hpp"
#include "sph/io/Checkpoint.hpp"
#include "sph/materials/WeaklyCompressibleFluid.hpp"
#include "sph/neighbour/CellList.hpp"
#include "sph/neighbour/Domain.hpp"
#include "sph/neighbour/PairLoop.hpp"
#include "sph/parallel/ParticleDistribution.hpp"
#include "sph/particles/ParticleSet.hpp"
#include "sph/terms/PairGeometry.hpp"
#include "sph/terms/Rates.hpp"

#include <cmath>
#include <cstddef>
#include <type_traits>
#include <utility>
#include <vector>

namespace sph
{

namespace detail
{
template <class Terms>
struct RecordOf;
template <template <class...> class List, class... Terms>
struct RecordOf<List<Terms...>>
{
    template <int Dim>
    using type = terms::ComposeRates<Dim, Terms...>;
    template <int Dim, class Excluded>
    using without = terms::ComposeRatesWithout<Dim, Excluded, Terms...>;
};
// A material with per-particle state of its own that travels with the particles and into the
// halo when the scene is decomposed (an elastic solid's stress: ElasticSolid::CarriedState).
template <class M, class = void>
struct HasCarriedState : std::false_type {};
template <class M>
struct HasCarriedState<M, std::void_t<typename M::CarriedState>> : std::true_type {};
// The rates and the material's state of one particle, carried together.
template <class Rates, class State>
struct CarriedRecord
{
    Rates rates;
    State state;
};
template <class M, class P, class = void>
struct HasMaterialBeginStep : std::false_type {};
template <class M, class P>
struct HasMaterialBeginStep<M, P, std::void_t<decltype(std::declval<M&>().beginStep(std::declval<P&>()))>>
    : std::true_type {};
} // namespace detail

template <class Model, class Material>
class Scene
{
public:
    static constexpr int Dim = Model::dim;
    using Kernel = typename Model::Kernel;
    using Eos = typename Model::Eos;
    using Terms = typename Model::Terms;
    using Boundary = typename Model::Boundary;
    using FieldView = typename Material::FieldView;
    // d v/dt, d rho/dt and every field the listed terms declare: what the pair loop sums.
    using SceneRates = typename detail::RecordOf<Terms>::template type<Dim>;
    // What rates() keeps of it between evaluations: all but the XSPH correction, which has a
    // vector of its own (xsphRates()), allocated only while the term is on (16 bytes a particle
    // in 2D that a case with XSPH off does not pay).
    using StoredRates =
        typename detail::RecordOf<Terms>::template without<Dim, terms::XsphRate<Dim>>;
    // What moves a particle besides v (the integrators read these): the XSPH correction and the
    // transport velocity's offset, where a listed term declares them.
    static constexpr bool hasXsph = std::is_base_of_v<terms::XsphRate<Dim>, SceneRates>;
    static constexpr bool hasTransport = std::is_base_of_v<terms::TransportRate<Dim>, SceneRates>;
    // An elastic solid's deviatoric stress, integrated with x, v and rho.
    static constexpr bool hasStress = Material::hasStress;
    static_assert(Terms::template checkContract<FieldView, Dim, SceneRates>(),
                  "the Model's terms do not keep the term contract (terms/TermList.hpp)");

    // A fluid: the material is built from the equation of state.
    template <class M = Material,
              std::enable_if_t<std::is_constructible_v<M, const Eos&>, int> = 0>
    Scene(ParticleSet<Dim> particles, Domain<Dim> domain, Kernel kernel, Eos eos, Terms terms,
          Boundary boundary)
        : particles_(std::move(particles)), domain_(domain), kernel_(kernel), eos_(eos),
          terms_(std::move(terms)), boundary_(std::move(boundary)), material_(eos)
    {
        terms_.check(particles_);
        material_.updateState(particles_, terms_);
    }

    // A solid: the material also holds each particle's body label.
    template <class M = Material,
              std::enable_if_t<std::is_constructible_v<M, const Eos&, std::size_t, std::vector<int>>,
                               int> = 0>
    Scene(ParticleSet<Dim> particles, std::vector<int> body, Domain<Dim> domain, Kernel kernel,
          Eos eos, Terms terms, Boundary boundary)
        : particles_(std::move(particles)), domain_(domain), kernel_(kernel), eos_(eos),
          terms_(std::move(terms)), boundary_(std::move(boundary)),
          material_(eos, particles_.realCount(), std::move(body))
    {
        terms_.check(particles_);
        material_.updateState(particles_, terms_);
    }

    // Evaluate the rates of every real particle at 'time'.
    void computeRates(Real /*time*/)
    {
        material_.updateState(particles_, terms_);
        // Domain decomposition: the walls' images of the own particles, then the halo (with the
        // other processes' images and the transport velocity's offsets), the cells in the
        // serial order.
        if (distribution_) distribution_->clearHalo(particles_);
        boundary_.update(particles_, kernel_.support());
        bool transport = false;
        if constexpr (hasTransport)
            transport = terms_.template fieldActive<Dim, terms::TransportRate>();
        if (transport) updateTransportOffset();
        bool xsph = false;
        if constexpr (hasXsph) xsph = terms_.template fieldActive<Dim, terms::XsphRate>();
        if (xsph) xsph_.resize(particles_.realCount());
        else if (xsph_.capacity() > 0) std::vector<Vec<Dim>>().swap(xsph_);
        if (distribution_)
        {
            if constexpr (carriesMaterialState)  // the material's fields the terms read
            {
                distribution_->exchangeHalo(particles_, kernel_.support(), domain_,
                                            &material_.haloState());
                material_.afterHalo(particles_, terms_);
            }
            else
                distribution_->exchangeHalo(particles_, kernel_.support(), domain_,
                                            transport ? &transportOffset_ : nullptr);
            distribution_->buildCells(cells_, particles_, domain_, kernel_.support());
        }
        else cells_.build(particles_.x, particles_.size(), domain_, kernel_.support());
        FieldView f = material_.fieldView(particles_);
        material_.beforePairs(particles_, cells_, domain_, kernel_, f);
        if constexpr (carriesMaterialState)
            if (distribution_) material_.completeHalo(*distribution_, f);
        if (transport) f.transportOffset = transportOffset_.data();
        rates_.resize(particles_.realCount());
        const Real support2 = kernel_.support() * kernel_.support();
        // The loop is compiled for the terms this case switches on (TermList::withActive).
        terms_.withActive([&](const auto& active) { pairLoop(f, support2, active); });
    }

    // Reorder the real particles by cell so neighbours sit close in memory (ids are kept; the
    // material's own fields and the rates move with their particles: the leapfrog's next kick
    // uses the rates).
    void sortByCell()
    {
        if (distribution_)  // across processes, the rates with their particles
        {
            withCarried([&](auto* carried) {
                distribution_->sortByCell(particles_, domain_, kernel_.support(), carried);
            });
            return;
        }
        particles_.clearGhosts();
        Cells cl;  // the loop's own cells, so each row range is contiguous in memory
        cl.build(particles_.x, particles_.realCount(), domain_, kernel_.support());
        particles_.permuteReal(cl.sortedIndex());
        const auto& order = cl.sortedIndex();
        material_.permute(std::vector<std::size_t>(order.begin(), order.end()));
        if (rates_.size() == particles_.realCount())
            ParticleSet<Dim>::permuteField(rates_, cl.sortedIndex());
        if (xsph_.size() == particles_.realCount())
            ParticleSet<Dim>::permuteField(xsph_, cl.sortedIndex());
    }

    // Remove the real particles flagged in 'drop' (one flag per real particle: fluid that left
    // the domain through an open side), keeping the others in their order; the material's
    // fields and the rates go with their particles. Serial scenes only (a decomposed run
    // refuses open sides). Returns the number removed.
    std::size_t removeReal(const std::vector<char>& drop)
    {
        const std::size_t n = particles_.realCount();
        std::vector<std::size_t> order;
        order.reserve(n);
        for (std::size_t i = 0; i < n; ++i)
            if (!drop[i]) order.push_back(i);
        const std::size_t kept = order.size();
        if (kept == n) return 0;
        for (std::size_t i = 0; i < n; ++i)
            if (drop[i]) order.push_back(i);
        particles_.clearGhosts();
        particles_.permuteReal(order);
        particles_.truncateReal(kept);
        material_.permute(order);
        material_.truncate(kept);
        if (rates_.size() == n)
        {
            ParticleSet<Dim>::permuteField(rates_, order);
            rates_.resize(kept);
        }
        if (xsph_.size() == n)
        {
            ParticleSet<Dim>::permuteField(xsph_, order);
            xsph_.resize(kept);
        }
        return n - kept;
    }

    // Domain decomposition (parallel/ParticleDistribution.hpp). distributeOver: every process
    // built the whole set; each keeps the particles of its own cells, sorted as sortByCell
    // does. migrate: between sorts, particles that left their process's cells go to their
    // owner's (after a step; a no-op in a serial run).
    using Distribution = parallel::ParticleDistribution<Dim, Material::cellReach>;
    void distributeOver(Distribution& distribution)
    {
        distribution_ = &distribution;
        if constexpr (carriesMaterialState)
            withCarried([&](auto* carried) {
                distribution.distributeReplicated(particles_, domain_, kernel_.support(), true,
                                                  carried);
            });
        else distribution.distributeReplicated(particles_, domain_, kernel_.support());
        rates_.clear();
        xsph_.clear();
    }
    // keepOwnParticles: a restart gave every process the checkpoint's whole set (and the
    // integrator its rates); each keeps the particles of its own cells, in the checkpoint's
    // order (not re-sorted: a serial restart does not sort either). The rates travel with their
    // particles: the leapfrog's next kick and the transport velocity's next offset read them.
    void keepOwnParticles()
    {
        withCarried([&](auto* carried) {
            distribution_->distributeReplicated(particles_, domain_, kernel_.support(), false,
                                                carried);
        });
    }
    void migrate()
    {
        if (distribution_)
            withCarried([&](auto* carried) { distribution_->migrate(particles_, carried); });
    }
    const Distribution* distribution() const { return distribution_; }
    // The same scene on one process (a copy, not decomposed): what rank 0 makes of the gathered
    // set for the monitors that need the whole scene (setups/SolidRunSettings.hpp).
    Scene undistributedCopy() const
    {
        Scene copy(*this);
        copy.distribution_ = nullptr;
        return copy;
    }

    // Integrator interface.
    ParticleSet<Dim>& particles() { return particles_; }
    const ParticleSet<Dim>& particles() const { return particles_; }
    const std::vector<StoredRates>& rates() const { return rates_; }
    std::vector<StoredRates>& mutableRates() { return rates_; }  // a restart's (Leapfrog)
    // The XSPH correction of every real particle at the last evaluation: empty while the term
    // is off (and always without it); a restart's (Leapfrog) through mutableXsphRates.
    const std::vector<Vec<Dim>>& xsphRates() const { return xsph_; }
    std::vector<Vec<Dim>>& mutableXsphRates() { return xsph_; }
    // dr/dt: the velocity, plus the XSPH correction where a term declares it (seed eq. 22),
    // plus the transport velocity's offset dt/2 a_b where one does (TransportVelocity).
    Vec<Dim> positionRate(std::size_t i) const
    {
        if constexpr (hasXsph)
            if (!xsph_.empty())
            {
                if constexpr (hasTransport)
                    return particles_.v[i] + xsph_[i] + transportOffsetOf(i);
                else return particles_.v[i] + xsph_[i];
            }
        if constexpr (hasTransport) return particles_.v[i] + transportOffsetOf(i);
        else return particles_.v[i];
    }
    // The integrator announces each step's dt before it moves the particles: the transport
    // velocity's offset is dt/2 a_b (Adami et al. 2013's half-step kick of the transport velocity).
    // A material may adjust the state at the step's start (a fluid's wall density floor).
    void beginStep(Real dt)
    {
        stepDt_ = dt;
        if constexpr (detail::HasMaterialBeginStep<Material, ParticleSet<Dim>>::value)
            material_.beginStep(particles_);
    }
    // v~ - v of every particle and ghost at the last evaluation (empty with the term off).
    const std::vector<Vec<Dim>>& transportOffset() const { return transportOffset_; }
    bool movesParticle(std::size_t i) const { return material_.moves(particles_, i); }
    bool evolvesDensity(std::size_t i) const { return material_.evolvesDensity(particles_, i); }
    // With sliding walls on, a boundary particle moves at its own (prescribed, constant)
    // velocity: the rows of a plate sliding along itself (couetteSPH's upper wall). A wall at
    // rest has v = 0 and so stays where it is either way.
    bool slidesParticle(std::size_t i) const { return slidingWalls_ && !movesParticle(i); }
    void slideWalls(bool slide) { slidingWalls_ = slide; }
    void wrap(Vec<Dim>& x) const { domain_.wrap(x); }

    // The scene's per-particle storage (ghosts included), for the log's "Memory" line.
    MemoryUse memoryUse() const
    {
        MemoryGroup rates{"rates", {}};
        rates.add(StoredRates::fieldNames(), rates_);
        rates.add("xsph", xsph_);
        if (!transportOffset_.empty()) rates.add("transportOffset", transportOffset_);
        MemoryUse use{particles_.memoryUse(), rates, cells_.memoryUse()};
        material_.addMemoryUse(use);
        return use;
    }

    const Domain<Dim>& domain() const { return domain_; }
    const Kernel& kernel() const { return kernel_; }
    const Eos& eos() const { return eos_; }
    Terms& terms() { return terms_; }
    const Terms& terms() const { return terms_; }
    Boundary& boundary() { return boundary_; }
    Material& material() { return material_; }
    const Material& material() const { return material_; }

    // The material's own accessors, where it has them (a fluid's wall options; a solid's
    // stress, body labels and checkpointed state), so that callers keep one object to talk to.
    template <class M = Material>
    auto allowWallSuction(bool allow) -> decltype(std::declval<M&>().allowWallSuction(allow))
    {
        material_.allowWallSuction(allow);
    }
    template <class M = Material>
    auto floorWallDensity(bool floor) -> decltype(std::declval<M&>().floorWallDensity(floor))
    {
        material_.floorWallDensity(floor);
    }
    template <class M = Material>
    auto wallsMayPull() const -> decltype(std::declval<const M&>().wallsMayPull())
    {
        return material_.wallsMayPull();
    }
    template <class M = Material>
    auto evolveInterfaceDensity(bool e) -> decltype(std::declval<M&>().evolveInterfaceDensity(e))
    {
        material_.evolveInterfaceDensity(e);
    }
    template <class M = Material>
    auto deviatoricStress() -> decltype(std::declval<M&>().deviatoricStress())
    {
        return material_.deviatoricStress();
    }
    template <class M = Material>
    auto deviatoricStress() const -> decltype(std::declval<const M&>().deviatoricStress())
    {
        return material_.deviatoricStress();
    }
    template <class M = Material>
    auto evolvesStress(std::size_t i) const -> decltype(std::declval<const M&>().evolvesStress(i))
    {
        return material_.evolvesStress(i);
    }
    template <class M = Material>
    auto stress(std::size_t i) const -> decltype(std::declval<const M&>().stress(Real(), i))
    {
        return material_.stress(particles_.rho[i], i);
    }
    template <class M = Material>
    auto deviatoricSquared(std::size_t i) const
        -> decltype(std::declval<const M&>().deviatoricSquared(i))
    {
        return material_.deviatoricSquared(i);
    }
    template <class M = Material>
    auto body() const -> decltype(std::declval<const M&>().body())
    {
        return material_.body();
    }
    template <class M = Material>
    auto normalisationInverse() const -> decltype(std::declval<const M&>().normalisationInverse())
    {
        return material_.normalisationInverse();
    }
    template <class M = Material>
    auto correctsMomentum() const -> decltype(M::correctsMomentum(std::declval<const Terms&>()))
    {
        return Material::correctsMomentum(terms_);
    }
    template <class M = Material>
    auto saveState() const -> decltype(std::declval<const M&>().saveState())
    {
        return material_.saveState();
    }
    template <class M = Material>
    auto restoreState(const io::CheckpointState& c)
        -> decltype(std::declval<M&>().restoreState(c, std::size_t()))
    {
        material_.restoreState(c, particles_.realCount());
    }

private:
    static constexpr bool carriesMaterialState = detail::HasCarriedState<Material>::value;
    static_assert(!(carriesMaterialState && hasTransport),
                  "the halo sends one field alongside: the material's or the transport offset");

    // move(carried): a migration or sort of the decomposed set, 'carried' what travels with each
    // particle: the rates and, for a material with state of its own, that state (the rates
    // default where there are none yet; they stay empty then).
    template <class Move>
    void withCarried(Move&& move)
    {
        // The rates as carryRates joins them (with the XSPH correction while it is on), and
        // with them the material's own state.
        carryRates([&](auto* rates) {
            if constexpr (!carriesMaterialState) move(rates);
            else
            {
                using RateRecord = typename std::decay_t<decltype(*rates)>::value_type;
                using Record = detail::CarriedRecord<RateRecord, typename Material::CarriedState>;
                const std::size_t n = particles_.realCount();
                const bool rated = rates->size() == n;
                const auto state = material_.carriedState();
                std::vector<Record> carried(n);
                for (std::size_t i = 0; i < n; ++i)
                    carried[i] = {rated ? (*rates)[i] : RateRecord{}, state[i]};
                move(&carried);
                std::vector<typename Material::CarriedState> moved(carried.size());
                rates->clear();
                for (std::size_t i = 0; i < carried.size(); ++i)
                {
                    moved[i] = carried[i].state;
                    if (rated) rates->push_back(carried[i].rates);
                }
                material_.takeCarriedState(moved);
            }
        });
    }

    // The fused loop of computeRates over the terms that are on ('active').
    template <class Active>
    void pairLoop(const FieldView& f, Real support2, const Active& active)
    {
        forEachNeighbourhood(cells_, particles_.realCount(), [&](std::size_t i, const auto& near) {
            const materials::PairSums sums = material_.pairSums(particles_, i);
            if (sums == materials::PairSums::None)
            {
                store(i, SceneRates{});
                return;
            }
            const bool all = sums == materials::PairSums::All;
            SceneRates r = near.sumWithin(
                f.x, domain_, f.x[i], support2, SceneRates{},
                [&](SceneRates& sum, std::size_t j, const Vec<Dim>& rij, Real r2)
                    SPH_LAMBDA_INLINE {
                    // A particle that does not move sums only the terms that change its density.
                    terms::PairGeometry<Dim> g;
                    g.rij = rij;
                    g.r2 = r2;
                    g.r = std::sqrt(r2);
                    g.gradW = kernel_.gradient(g.rij, g.r);
                    if (!all)
                    {
                        active.densityPair(f, i, j, g, sum);
                        return;
                    }
                    if constexpr (Active::needsW) g.W = kernel_.value(g.r);
                    active.pair(f, i, j, g, sum);
                });
            if (!all)
            {
                store(i, r);
                return;
            }
            terms_.particle(i, r);
            terms_.finish(f, i, r);
            store(i, r);
        });
    }

    // Particle i's sums into rates_ and, while XSPH is on, xsph_.
    void store(std::size_t i, const SceneRates& r)
    {
        rates_[i] = StoredRates::of(r);
        if constexpr (hasXsph)
            if (!xsph_.empty()) xsph_[i] = r.xsph;
    }

    // The distribution carries one record a particle with it (parallel/ParticleDistribution):
    // the stored rates, joined to the XSPH correction while it is on.
    template <class Carry>
    void carryRates(Carry&& carry)
    {
        if constexpr (hasXsph)
            if (!xsph_.empty() && xsph_.size() == rates_.size())
            {
                std::vector<SceneRates> joined(rates_.size());
                for (std::size_t i = 0; i < rates_.size(); ++i)
                {
                    rates_[i].copyTo(joined[i]);
                    joined[i].xsph = xsph_[i];
                }
                carry(&joined);
                rates_.resize(joined.size());
                xsph_.resize(joined.size());
                for (std::size_t i = 0; i < joined.size(); ++i)
                {
                    rates_[i] = StoredRates::of(joined[i]);
                    xsph_[i] = joined[i].xsph;
                }
                return;
            }
        xsph_.clear();
        carry(&rates_);
    }

    // v~ - v = dt/2 a_b of particle i from its last rates (Adami et al.'s half-step kick).
    Vec<Dim> transportOffsetOf(std::size_t i) const
    {
        if constexpr (hasTransport) return (0.5 * stepDt_) * rates_[i].transport;
        else return Vec<Dim>::Zero();
    }

    // v~ - v = dt/2 a_b of every particle as the last evaluation left it (the offset the step
    // moved the particles with), for ContinuityEquation: 0 for boundary particles, which do not
    // move; a ghost's is its source's mirrored (the components across the walls it was
    // reflected in reversed, as the ghost's kinematic velocity), since the mirror image moves
    // with its source. Copied out of the rates because the loop overwrites those while it reads
    // neighbours. Decomposed: of the own particles and images, before the halo brings the
    // other processes' (an image's source is still its local index then).
    void updateTransportOffset()
    {
        const std::size_t n = particles_.size(), nReal = particles_.realCount();
        const std::size_t nRated = std::min(rates_.size(), nReal);
        transportOffset_.assign(n, Vec<Dim>::Zero());
        for (std::size_t i = 0; i < nRated; ++i)
            if (movesParticle(i)) transportOffset_[i] = transportOffsetOf(i);
        for (std::size_t g = nReal; g < n; ++g)
        {
            const auto source = static_cast<std::size_t>(-1 - particles_.id[g]);
            for (int a = 0; a < Dim; ++a)
                transportOffset_[g][a] = particles_.x[g][a] == particles_.x[source][a]
                                             ? transportOffset_[source][a]
                                             : -transportOffset_[source][a];
        }
    }

    ParticleSet<Dim> particles_;
    Domain<Dim> domain_;
    Kernel kernel_;
    Eos eos_;
    Terms terms_;
    Boundary boundary_;
    Material material_;
    // Cells of support / cellReach (the material's choice; 2: half the distance tests of
    // support-sized cells are hits instead of a third, benchmarks/README.md).
    using Cells = CellList<Dim, Material::cellReach>;
    Cells cells_;
    std::vector<StoredRates> rates_;
    std::vector<Vec<Dim>> xsph_;             // empty unless XSPH is on
    std::vector<Vec<Dim>> transportOffset_;  // empty unless the transport velocity is on
    Real stepDt_ = 0;
    bool slidingWalls_ = false;
    Distribution* distribution_ = nullptr;  // null: one process
};

} // namespace sph
