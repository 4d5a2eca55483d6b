// FluidScene<Model>: the weakly-compressible fluid of the seed paper §2.1, assembled at compile
// time from a Model (a struct of type aliases naming the kernel, equation of state, term list,
// wall treatment and integrator of one application).
//
// One evaluation of the rates (computeRates) is, in order:
//   1. pressure of every real particle from its density (equation of state),
//   2. ghosts rebuilt from the new state (boundary),
//   3. cell list rebuilt (counting sort) over real particles and ghosts,
//   4. ONE fused neighbour loop in gather form: each real particle sums all listed pair terms
//      over its neighbours, then adds the per-particle terms. Each particle writes only its own
//      rates, so OpenMP needs no atomics and results are bit-identical for any thread count.
//      A boundary particle, which does not move, sums only the density terms (or nothing, when
//      its density is fixed); W(r) is evaluated only when a term that is on needs it.
#pragma once

#include "sph/core/Types.hpp"
#include "sph/neighbour/CellList.hpp"
#include "sph/neighbour/Domain.hpp"
#include "sph/particles/ParticleSet.hpp"
#include "sph/core/FatalError.hpp"
#include "sph/terms/FieldView.hpp"
#include "sph/terms/MorrisViscosity.hpp"
#include "sph/terms/PairGeometry.hpp"
#include "sph/terms/TransportVelocity.hpp"
#include "sph/terms/XsphCorrection.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <numeric>
#include <type_traits>
#include <vector>

namespace sph
{

template <class Model>
class FluidScene
{
public:
    static constexpr int Dim = Model::dim;
    using Kernel = typename Model::Kernel;
    using Eos = typename Model::Eos;
    using Terms = typename Model::Terms;
    using Boundary = typename Model::Boundary;
    // Scenes whose Model lists XSPH also store its velocity correction per particle.
    static constexpr bool hasXsph = Terms::template has<terms::XsphCorrection>();
    // ... and those that list the transport-velocity correction its acceleration a_b.
    static constexpr bool hasTransport = Terms::template has<terms::TransportVelocity>();
    static_assert(!hasTransport || hasXsph, "RatesWithTransport extends RatesWithXsph");
    using SceneRates = std::conditional_t<
        hasTransport, terms::RatesWithTransport<Dim>,
        std::conditional_t<hasXsph, terms::RatesWithXsph<Dim>, terms::Rates<Dim>>>;

    FluidScene(ParticleSet<Dim> particles, Domain<Dim> domain, Kernel kernel, Eos eos,
               Terms terms, Boundary boundary)
        : particles_(std::move(particles)), domain_(domain), kernel_(kernel), eos_(eos),
          terms_(std::move(terms)), boundary_(std::move(boundary))
    {
        if constexpr (Terms::template has<terms::MorrisViscosity>())
            if (terms_.template get<terms::MorrisViscosity>().extrapolatesAtWalls() &&
                particles_.wallDistance.empty())
                throw FatalError("system/sphSchemes: 'noSlip extrapolated' needs the distances of the "
                                 "particles from the walls, which this application's walls do not "
                                 "provide; use 'noSlip wallVelocity' (ghost walls are no-slip by "
                                 "construction)");
        updatePressure();
    }

    // Evaluate d v/dt and d rho/dt of every real particle at 'time'.
    void computeRates(Real /*time*/)
    {
        updatePressure();
        boundary_.update(particles_, kernel_.support());
        cells_.build(particles_.x, particles_.size(), domain_, kernel_.support());
        terms::FieldView<Dim> f(particles_);
        if constexpr (hasTransport)
            if (transportActive()) f.transportOffset = updateTransportOffset();
        rates_.resize(particles_.realCount());
        const std::size_t nReal = particles_.realCount();
        const Real support2 = kernel_.support() * kernel_.support();
        const auto& sorted = cells_.sortedIndex();
        const long nCells = static_cast<long>(cells_.cellCount());
        const bool wantsW = Terms::needsW && terms_.wantsW();

        // Dynamic chunks of cells: the fluid fills only part of the grid (a dam-break column), so
        // equal shares of cells are unequal shares of work. Each particle's sum is still made by
        // one thread in a fixed order, so the result does not depend on the thread count.
#pragma omp parallel for schedule(dynamic, 32)
        for (long c = 0; c < nCells; ++c)
        {
            if (cells_.cellStart(c) == cells_.cellStart(c + 1)) continue;
            // The neighbour cells are found once per cell, not once per particle, as ranges of
            // the sorted index (a row of cells is one range).
            std::array<std::pair<std::size_t, std::size_t>, Cells::stencilSize()> near;
            const int nNear = cells_.neighbourRanges(c, near);

            for (std::size_t k = cells_.cellStart(c); k < cells_.cellStart(c + 1); ++k)
            {
                const std::size_t i = sorted[k];
                if (i >= nReal) continue;  // ghosts receive no rates
                SceneRates r;
                // A boundary particle does not move: of its rates only d rho/dt is used, and
                // none at all if its density is fixed (interface particles, seed §4.2).
                const bool moves = movesParticle(i);
                if (!moves && !evolvesDensity(i))
                {
                    rates_[i] = r;
                    continue;
                }
                terms::PairGeometry<Dim> g;
                for (int n = 0; n < nNear; ++n)
                {
                    const std::size_t end = near[n].second;
                    for (std::size_t kj = near[n].first; kj < end; ++kj)
                    {
                        const std::size_t j = sorted[kj];
                        g.rij = domain_.separation(f.x[i], f.x[j]);
                        g.r2 = g.rij.squaredNorm();
                        // r = 0 is the particle itself (or a coincident one, whose gradient is zero).
                        if (g.r2 >= support2 || g.r2 == 0.0) continue;
                        g.r = std::sqrt(g.r2);
                        g.gradW = kernel_.gradient(g.rij, g.r);
                        if (!moves)
                        {
                            terms_.densityPair(f, i, j, g, r);
                            continue;
                        }
                        if constexpr (Terms::needsW)
                            if (wantsW) g.W = kernel_.value(g.r);
                        terms_.pair(f, i, j, g, r);
                    }
                }
                if (moves) terms_.particle(i, r);
                rates_[i] = r;
            }
        }
    }

    // Reorder the real particles by cell so neighbours sit close in memory (ids are kept).
    void sortByCell()
    {
        particles_.clearGhosts();
        Cells cl;  // the loop's own cells, so each row range is contiguous in memory
        cl.build(particles_.x, particles_.realCount(), domain_, kernel_.support());
        particles_.permuteReal(cl.sortedIndex());
        // The rates move with their particles: the leapfrog's next kick uses them.
        if (rates_.size() == particles_.realCount())
            ParticleSet<Dim>::permuteField(rates_, cl.sortedIndex());
    }

    // Integrator interface.
    ParticleSet<Dim>& particles() { return particles_; }
    const ParticleSet<Dim>& particles() const { return particles_; }
    const std::vector<SceneRates>& rates() const { return rates_; }
    std::vector<SceneRates>& mutableRates() { return rates_; }  // a restart's (Leapfrog)
    // The scene's per-particle storage (ghosts included), for the log's "Memory" line.
    MemoryUse memoryUse() const
    {
        MemoryGroup rates{"rates", {}};
        rates.add(hasTransport ? "dvdt,drhodt,xsph,transport"
                               : (hasXsph ? "dvdt,drhodt,xsph" : "dvdt,drhodt"),
                  rates_);
        if (!transportOffset_.empty()) rates.add("transportOffset", transportOffset_);
        return {particles_.memoryUse(), rates, cells_.memoryUse()};
    }
    // dr/dt: the velocity, plus the XSPH correction where the Model lists it (seed eq. 22),
    // plus the transport velocity's offset dt/2 a_b where it does (TransportVelocity).
    Vec<Dim> positionRate(std::size_t i) const
    {
        if constexpr (hasTransport)
            return particles_.v[i] + rates_[i].xsph + transportOffsetOf(i);
        else if constexpr (hasXsph) return particles_.v[i] + rates_[i].xsph;
        else return particles_.v[i];
    }
    // The integrator announces each step's dt before it moves the particles: the transport
    // velocity's offset is dt/2 a_b (Adami et al. 2013's half-step kick of the transport velocity).
    void beginStep(Real dt) { stepDt_ = dt; }
    // v~ - v of every particle and ghost at the last evaluation (empty with the term off).
    const std::vector<Vec<Dim>>& transportOffset() const { return transportOffset_; }
    bool movesParticle(std::size_t i) const
    {
        return particles_.type[i] == static_cast<int>(ParticleType::Fluid);
    }
    // With sliding walls on, a boundary particle moves at its own (prescribed, constant)
    // velocity: the rows of a plate sliding along itself (couetteSPH's upper wall). A wall at
    // rest has v = 0 and so stays where it is either way.
    bool slidesParticle(std::size_t i) const { return slidingWalls_ && !movesParticle(i); }
    void slideWalls(bool slide) { slidingWalls_ = slide; }
    // Fluid and wall-layer particles evolve their density by continuity; interface particles
    // on the wall surface keep rho0 (seed §4.2).
    bool evolvesDensity(std::size_t i) const
    {
        const int t = particles_.type[i];
        return t == static_cast<int>(ParticleType::Fluid) ||
               t == static_cast<int>(ParticleType::Wall) ||
               (interfaceEvolves_ && t == static_cast<int>(ParticleType::WallInterface));
    }
    void wrap(Vec<Dim>& x) const { domain_.wrap(x); }

    const Domain<Dim>& domain() const { return domain_; }
    const Kernel& kernel() const { return kernel_; }
    const Eos& eos() const { return eos_; }
    Terms& terms() { return terms_; }
    const Terms& terms() const { return terms_; }
    Boundary& boundary() { return boundary_; }
    // A scene whose walls are always wetted (internal flow, the periodic hill) lets its wall
    // particles pull as well: there the floor below would make walls repulsive wherever the
    // flow's pressure dips below p0, opening a gap along the wall.
    void allowWallSuction(bool allow) { wallSuction_ = allow; }
    // 'interfaceDensity evolving': the interface particles on the wall surface evolve their
    // density by continuity too (as all boundary particles of DualSPHysics' dynamic boundary do),
    // instead of keeping rho0 (seed §4.2). Then the surface itself pushes back on fluid that
    // comes close, not only the layers behind it: on the periodic hill's flanks fluid particles
    // otherwise crept onto the interface line (dx = h/10 and h/20, within one flow time).
    void evolveInterfaceDensity(bool evolve) { interfaceEvolves_ = evolve; }

private:
    // v~ - v = dt/2 a_b of particle i from its last rates (Adami et al.'s half-step kick).
    Vec<Dim> transportOffsetOf(std::size_t i) const { return (0.5 * stepDt_) * rates_[i].transport; }

    bool transportActive() const
    {
        if constexpr (hasTransport) return terms_.template get<terms::TransportVelocity>().active();
        else return false;
    }

    // v~ - v = dt/2 a_b of every particle as the last evaluation left it (the offset the step
    // moved the particles with), for ContinuityEquation: 0 for boundary particles, which do not
    // move; a ghost's is its source's mirrored (the components across the walls it was
    // reflected in reversed, as the ghost's kinematic velocity), since the mirror image moves
    // with its source. Copied out of the rates because the loop overwrites those while it reads
    // neighbours.
    const Vec<Dim>* updateTransportOffset()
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
        return transportOffset_.data();
    }

    // Pressure from density. A wall particle can push but never pull: its pressure is not
    // allowed below p0. Otherwise a wall layer that fluid drains away from (density below rho0 by
    // continuity) attracts the fluid and a film stays glued to the wall (seen in the dam break;
    // DualSPHysics bounds its boundary density below by rho0 for the same reason).
    void updatePressure()
    {
        const std::size_t n = particles_.realCount();
        const int wall = static_cast<int>(ParticleType::Wall);
#pragma omp parallel for schedule(static)
        for (std::size_t i = 0; i < n; ++i)
        {
            const Real p = eos_.pressure(particles_.rho[i]);
            particles_.p[i] = particles_.type[i] == wall && !wallSuction_ ? std::max(p, eos_.p0()) : p;
        }
    }

    ParticleSet<Dim> particles_;
    Domain<Dim> domain_;
    Kernel kernel_;
    Eos eos_;
    Terms terms_;
    Boundary boundary_;
    // Cells of half the support (CellList's Reach 2): half the distance tests of support-sized
    // cells are hits instead of a third (issue 6 throughput; benchmarks/README.md).
    using Cells = CellList<Dim, 2>;
    Cells cells_;
    std::vector<SceneRates> rates_;
    std::vector<Vec<Dim>> transportOffset_;  // empty unless the transport velocity is on
    Real stepDt_ = 0;
    bool wallSuction_ = false;
    bool slidingWalls_ = false;
    bool interfaceEvolves_ = false;
};

} // namespace sph
