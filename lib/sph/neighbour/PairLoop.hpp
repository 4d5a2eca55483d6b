// The one neighbour loop of sphSuite. Every pass over particle pairs (the rates of fluids and
// solids, the solid's kernel-correction matrix, monitors, SPH interpolation at points) walks a
// CellList through these functions, so the order in which a particle's neighbours are summed is
// the same everywhere, fixed by the cell list alone:
//
//   forEachNeighbourhood(cells, n, fn)   fn(i, nb) for every particle i < n, in parallel over
//                                        cells (dynamic chunks; or serial), particles in cell order;
//   Neighbourhood::forEachWithin(...)    f(j, rij, r2) for each neighbour j with 0 < r2 < s^2,
//                                        the stencil's cells in index order (rows of cells as one
//                                        contiguous range of the sorted index);
//   Neighbourhood::sumWithin(..., init, f) the same walk as a sum: f(acc, j, rij, r2) adds each
//                                        neighbour's part to the walk's own accumulator;
//   neighbourhoodOfPoint(cells, p)       the same walk around an arbitrary point.
//
// Gather form: each particle's sum is made by one thread in this fixed order, so results do not
// depend on the number of threads (tested end to end in tests/smoke/threadsIdentical.sh).
#pragma once

#include "sph/core/Types.hpp"
#include "sph/neighbour/CellList.hpp"
#include "sph/neighbour/Domain.hpp"

#include <array>
#include <cstddef>
#include <utility>
#include <vector>

namespace sph
{

// The candidates around one cell: the sorted-index ranges of the cells of its stencil.
template <int Dim, int Reach>
class Neighbourhood
{
public:
    using Cells = CellList<Dim, Reach>;

    Neighbourhood(const Cells& cells, std::size_t cell)
        : sorted_(cells.sortedIndex().data()), nRanges_(cells.neighbourRanges(cell, ranges_))
    {
    }

    // f(j) for every particle of the stencil's cells (no distance test; i itself included).
    template <class F>
    SPH_ALWAYS_INLINE void forEachCandidate(F&& f) const
    {
        for (int n = 0; n < nRanges_; ++n)
            for (std::size_t k = ranges_[n].first, end = ranges_[n].second; k < end; ++k)
                f(sorted_[k]);
    }

    // f(j, rij, r2) for every j within 'support' of position xi (rij = xi - x_j, minimum image),
    // excluding r2 = 0: the particle itself, or a coincident one, whose kernel gradient is zero.
    template <class F>
    SPH_ALWAYS_INLINE void forEachWithin(const Vec<Dim>* x, const Domain<Dim>& domain,
                                         const Vec<Dim>& xi, Real support2, F&& f) const
    {
        walk<false>(x, domain, xi, support2, f);
    }

    // The sum over the neighbours within 'support' of xi (r2 = 0 excluded, as forEachWithin): acc
    // starts as 'init' and f(acc, j, rij, r2) adds each neighbour's part. The accumulator is the
    // walk's own local, not a reference the caller's closure captured, so the compiler keeps it
    // in registers across the loop (a sum captured by reference stayed in memory).
    template <class Acc, class F>
    SPH_ALWAYS_INLINE Acc sumWithin(const Vec<Dim>* x, const Domain<Dim>& domain,
                                    const Vec<Dim>& xi, Real support2, Acc init, F&& f) const
    {
        Acc acc = init;
        walk<false>(x, domain, xi, support2, f, acc);
        return acc;
    }

    // The same including r2 = 0: the particles around a point (a probe on a particle counts it).
    template <class F>
    SPH_ALWAYS_INLINE void forEachInSupport(const Vec<Dim>* x, const Domain<Dim>& domain,
                                            const Vec<Dim>& point, Real support2, F&& f) const
    {
        walk<true>(x, domain, point, support2, f);
    }

private:
    // f(lead..., j, rij, r2) for each candidate within the support ('lead': an accumulator).
    template <bool coincident, class F, class... Lead>
    SPH_ALWAYS_INLINE void walk(const Vec<Dim>* x, const Domain<Dim>& domain, const Vec<Dim>& xi,
                                Real support2, F& f, Lead&... lead) const
    {
        for (int n = 0; n < nRanges_; ++n)
            for (std::size_t k = ranges_[n].first, end = ranges_[n].second; k < end; ++k)
            {
                const std::size_t j = sorted_[k];
                const Vec<Dim> rij = domain.separation(xi, x[j]);
                const Real r2 = rij.squaredNorm();
                if (r2 >= support2 || (!coincident && r2 == 0.0)) continue;
                f(lead..., j, rij, r2);
            }
    }

    const CellIndex* sorted_;
    std::array<std::pair<std::size_t, std::size_t>, Cells::stencilSize()> ranges_;
    int nRanges_;
};

// fn(i, neighbourhood) for every particle i < nTargets of the cell list (the others, ghosts,
// are neighbours only). Cells are shared out in dynamic chunks: particles fill only part of the
// grid (a dam-break column, two rings), so equal shares of cells would be unequal shares of work.
// The neighbourhood is found once per cell, not once per particle. 'parallel' false: one thread,
// in cell order (a pass that is not independent per particle: BodyMonitor's union-find).
template <int Dim, int Reach, class PerParticle>
void forEachNeighbourhood(const CellList<Dim, Reach>& cells, std::size_t nTargets, PerParticle&& fn,
                          bool parallel = true)
{
    const auto& sorted = cells.sortedIndex();
    const long nCells = static_cast<long>(cells.cellCount());
#pragma omp parallel for schedule(dynamic, 32) if (parallel)
    for (long c = 0; c < nCells; ++c)
    {
        if (cells.cellStart(c) == cells.cellStart(c + 1)) continue;
        const Neighbourhood<Dim, Reach> near(cells, static_cast<std::size_t>(c));
        for (std::size_t k = cells.cellStart(c); k < cells.cellStart(c + 1); ++k)
        {
            const std::size_t i = sorted[k];
            if (i < nTargets) fn(i, near);
        }
    }
}

// The neighbourhood of an arbitrary point (a probe, a sampling line).
template <int Dim, int Reach>
Neighbourhood<Dim, Reach> neighbourhoodOfPoint(const CellList<Dim, Reach>& cells, const Vec<Dim>& p)
{
    return Neighbourhood<Dim, Reach>(cells, cells.cellIndex(p));
}

} // namespace sph
