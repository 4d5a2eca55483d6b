// CellList: uniform grid of cells no smaller than the kernel support, rebuilt from scratch by a
// counting sort (count particles per cell, prefix sum, scatter): O(N), no hashing, no per-cell
// allocation (the design of Cabana's LinkedCellList and DualSPHysics' begincell arrays).
//
// After build(), the particles of cell c are sortedIndex()[cellStart(c) .. cellStart(c+1)).
// Along periodic axes the grid spans exactly the periodic length and neighbour cells wrap
// (minimum image); along other axes it spans the particles' bounding box.
// forEachNeighbourCell() visits each distinct neighbour cell once, also when a periodic axis
// has fewer cells than the stencil is wide.
//
// Reach r: cells of support / r, so the neighbours of a particle lie in the (2r + 1)^Dim cells
// around its own. r = 1 (3 x 3 cells of the support in 2D) tests 9 s^2 candidates for the
// pi s^2 inside the support (35%); r = 2 (5 x 5 cells of half the support) 6.25 s^2 (50%),
// fewer distance tests and fewer mispredicted branches for a few more cell ranges.
//
// Indices are 32-bit (CellIndex): a cell list of at most 2^32 - 1 particles (build() refuses
// more), half the bytes a particle of 64-bit ones (cell starts, each particle's cell, the sorted
// index), and the same order.
#pragma once

#include "sph/core/MemoryUse.hpp"
#include "sph/core/Format.hpp"
#include "sph/core/FatalError.hpp"
#include "sph/core/Types.hpp"
#include "sph/neighbour/Domain.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <string>
#include <utility>
#include <vector>

namespace sph
{

// Domain decomposition's hook (parallel/ParticleDistribution.hpp): a process lists its own and
// its halo particles on the grid of the whole particle set (the bounding box of all processes'
// particles along non-periodic axes), entering each cell in 'order' (local indices by the
// serial run's array order), so that every cell lists its particles as the serial run's does.
template <int Dim>
struct GlobalCellOrder
{
    Vec<Dim> lower, upper;                     // the global bounding box
    const std::vector<std::size_t>* order;     // a permutation of the n particles built
};

// The particle and cell indices a cell list stores.
using CellIndex = std::uint32_t;

template <int Dim, int Reach = 1>
class CellList
{
    static_assert(Reach >= 1 && Reach <= 3, "CellList: reach 1 to 3 cells per support");

public:
    static constexpr int width = 2 * Reach + 1;  // cells across the stencil
    // Cells in the stencil around a cell: (2 Reach + 1)^Dim.
    static constexpr int stencilSize()
    {
        int s = 1;
        for (int a = 0; a < Dim; ++a) s *= width;
        return s;
    }

    // Bin positions x[0..n) into cells of at least 'minCellSize' / Reach ('minCellSize' is the
    // interaction radius).
    void build(const std::vector<Vec<Dim>>& x, std::size_t n, const Domain<Dim>& domain,
               Real minCellSize, const GlobalCellOrder<Dim>* global = nullptr)
    {
        if (n > std::numeric_limits<CellIndex>::max())
            throw FatalError("cell list: " + std::to_string(n) + " particles, more than its " +
                             "32-bit indices hold (" +
                             std::to_string(std::numeric_limits<CellIndex>::max()) + ")");
        domain_ = domain;
        setUpGrid(x, n, minCellSize / Reach, global);

        const std::size_t nCells = cellCount();
        cellStart_.assign(nCells + 1, 0);
        cellOf_.resize(n);
        for (std::size_t i = 0; i < n; ++i)
        {
            cellOf_[i] = static_cast<CellIndex>(cellIndex(x[i]));
            ++cellStart_[cellOf_[i] + 1];
        }
        for (std::size_t c = 0; c < nCells; ++c) cellStart_[c + 1] += cellStart_[c];
        sorted_.resize(n);
        std::vector<CellIndex> fill(cellStart_.begin(), cellStart_.end() - 1);
        auto enter = [&](std::size_t i) {
            sorted_[fill[cellOf_[i]]++] = static_cast<CellIndex>(i);
        };
        if (global)
            for (std::size_t i : *global->order) enter(i);
        else
            for (std::size_t i = 0; i < n; ++i) enter(i);
    }

    std::size_t cellCount() const
    {
        std::size_t c = 1;
        for (int a = 0; a < Dim; ++a) c *= static_cast<std::size_t>(cells_[a]);
        return c;
    }
    const std::array<int, Dim>& cellsPerAxis() const { return cells_; }
    std::size_t cellStart(std::size_t c) const { return cellStart_[c]; }
    const std::vector<CellIndex>& sortedIndex() const { return sorted_; }

    MemoryGroup memoryUse() const
    {
        MemoryGroup g{"cells", {}};
        g.add("cellStart", cellStart_);
        g.add("cellOf", cellOf_);
        g.add("sorted", sorted_);
        return g;
    }

    std::size_t cellOf(std::size_t i) const { return cellOf_[i]; }

    // Call f(neighbourCell) for every distinct cell adjacent to (or equal to) cell c.
    template <class F>
    void forEachNeighbourCell(std::size_t c, F&& f) const
    {
        std::array<int, Dim> base = unflatten(c);
        std::array<std::size_t, stencilSize()> seen{};
        int nSeen = 0;
        for (int k = 0; k < stencilSize(); ++k)
        {
            std::array<int, Dim> ijk;
            int code = k;
            bool inside = true;
            for (int a = 0; a < Dim; ++a)
            {
                int idx = base[a] + (code % width) - Reach;
                code /= width;
                if (domain_.periodic[a]) idx = (idx + cells_[a]) % cells_[a];
                else if (idx < 0 || idx >= cells_[a]) inside = false;
                ijk[a] = idx;
            }
            if (!inside) continue;
            const std::size_t nc = flatten(ijk);
            // Only a periodic axis narrower than the stencil can list a cell twice.
            if (wraps_)
            {
                if (std::find(seen.begin(), seen.begin() + nSeen, nc) != seen.begin() + nSeen)
                    continue;
                seen[nSeen++] = nc;
            }
            f(nc);
        }
    }

    // The sortedIndex() ranges [begin, end) of the particles in the cells around cell c: the
    // stencil's cells in index order, consecutive cells (a row along axis 0) merged into one
    // range, so a neighbour loop runs over 2 Reach + 1 ranges in 2D instead of (2 Reach + 1)^2.
    // Returns the number of ranges written to 'ranges'.
    int neighbourRanges(std::size_t c,
                        std::array<std::pair<std::size_t, std::size_t>, stencilSize()>& ranges) const
    {
        int n = 0;
        if (wraps_)
        {
            // Rare (a periodic axis narrower than the stencil): cell by cell, duplicates removed.
            std::size_t last = std::numeric_limits<std::size_t>::max();
            forEachNeighbourCell(c, [&](std::size_t nc) {
                if (n > 0 && nc == last + 1) ranges[n - 1].second = cellStart_[nc + 1];
                else ranges[n++] = {cellStart_[nc], cellStart_[nc + 1]};
                last = nc;
            });
            return n;
        }
        const std::array<int, Dim> base = unflatten(c);
        // Along axis 0 the stencil's cells are consecutive: one range, or two where a periodic
        // axis 0 wraps around.
        const int lo0 = base[0] - Reach, hi0 = base[0] + Reach;
        int rowLo[2], rowHi[2], nRow = 0;
        if (domain_.periodic[0] && lo0 < 0)
        {
            rowLo[nRow] = lo0 + cells_[0]; rowHi[nRow++] = cells_[0] - 1;
            rowLo[nRow] = 0; rowHi[nRow++] = hi0;
        }
        else if (domain_.periodic[0] && hi0 >= cells_[0])
        {
            rowLo[nRow] = lo0; rowHi[nRow++] = cells_[0] - 1;
            rowLo[nRow] = 0; rowHi[nRow++] = hi0 - cells_[0];
        }
        else
        {
            rowLo[nRow] = std::max(lo0, 0); rowHi[nRow++] = std::min(hi0, cells_[0] - 1);
        }
        // The other axes: every combination of offsets -Reach..Reach.
        int rows = 1;
        for (int a = 1; a < Dim; ++a) rows *= width;
        for (int k = 0; k < rows; ++k)
        {
            std::size_t offset = 0, stride = static_cast<std::size_t>(cells_[0]);
            bool inside = true;
            int code = k;
            for (int a = 1; a < Dim; ++a)
            {
                int idx = base[a] + (code % width) - Reach;
                code /= width;
                if (domain_.periodic[a]) idx = (idx + cells_[a]) % cells_[a];
                else if (idx < 0 || idx >= cells_[a]) { inside = false; break; }
                offset += stride * static_cast<std::size_t>(idx);
                stride *= static_cast<std::size_t>(cells_[a]);
            }
            if (!inside) continue;
            for (int r = 0; r < nRow; ++r)
                ranges[n++] = {cellStart_[offset + rowLo[r]], cellStart_[offset + rowHi[r] + 1]};
        }
        return n;
    }

    // The cell holding position p, clamped to the grid (also used for sampling probes).
    std::size_t cellIndex(const Vec<Dim>& p) const
    {
        std::array<int, Dim> ijk;
        for (int a = 0; a < Dim; ++a)
        {
            int idx = static_cast<int>(std::floor((p[a] - origin_[a]) / size_[a]));
            ijk[a] = std::clamp(idx, 0, cells_[a] - 1);
        }
        return flatten(ijk);
    }

private:
    void setUpGrid(const std::vector<Vec<Dim>>& x, std::size_t n, Real minCellSize,
                   const GlobalCellOrder<Dim>* global)
    {
        for (int a = 0; a < Dim; ++a)
        {
            if (domain_.periodic[a])
            {
                for (std::size_t i = 0; i < n; ++i)
                    if (!std::isfinite(x[i][a]))
                        throw FatalError("cell list: particle " + std::to_string(i) +
                                         " has a position that is not finite (NaN or Inf)");
                const Real L = domain_.length(a);
                cells_[a] = std::max(1, static_cast<int>(std::floor(L / minCellSize)));
                origin_[a] = domain_.lower[a];
                size_[a] = L / cells_[a];
            }
            else
            {
                Real lo = std::numeric_limits<Real>::max();
                Real hi = std::numeric_limits<Real>::lowest();
                for (std::size_t i = 0; i < n; ++i)
                {
                    if (!std::isfinite(x[i][a]))
                        throw FatalError("cell list: particle " + std::to_string(i) +
                                         " has a position that is not finite (NaN or Inf)");
                    lo = std::min(lo, x[i][a]);
                    hi = std::max(hi, x[i][a]);
                }
                if (n == 0) lo = hi = 0.0;
                if (global) lo = global->lower[a], hi = global->upper[a];
                const Real span = hi - lo;
                const double count = std::floor(span / minCellSize) + 1.0;
                if (count > 1.0e8)
                    throw FatalError("cell list: particles spread over " + str(span) +
                                     " along axis " + std::to_string(a) +
                                     ", far beyond the domain (the simulation has blown up?)");
                cells_[a] = static_cast<int>(count);
                origin_[a] = lo;
                size_[a] = minCellSize;
            }
        }
        wraps_ = false;
        for (int a = 0; a < Dim; ++a) wraps_ = wraps_ || (domain_.periodic[a] && cells_[a] < width);
        if (cellCount() > 200000000)
            throw FatalError("cell list: more than 2e8 cells; particles far outside the domain?");
    }

    std::size_t flatten(const std::array<int, Dim>& ijk) const
    {
        std::size_t c = 0;
        for (int a = Dim - 1; a >= 0; --a) c = c * cells_[a] + ijk[a];
        return c;
    }

    std::array<int, Dim> unflatten(std::size_t c) const
    {
        std::array<int, Dim> ijk;
        for (int a = 0; a < Dim; ++a)
        {
            ijk[a] = static_cast<int>(c % cells_[a]);
            c /= cells_[a];
        }
        return ijk;
    }

    Domain<Dim> domain_;
    std::array<int, Dim> cells_{};
    Vec<Dim> origin_ = Vec<Dim>::Zero();
    Vec<Dim> size_ = Vec<Dim>::Ones();
    bool wraps_ = false;  // a periodic axis has fewer cells than the stencil is wide
    std::vector<CellIndex> cellStart_;
    std::vector<CellIndex> cellOf_;
    std::vector<CellIndex> sorted_;
};

} // namespace sph
