// CellList: uniform grid of cells no smaller than the kernel support, rebuilt from scratch by a
// counting sort (count particles per cell, prefix sum, scatter): O(N), no hashing, no per-cell
// allocation (the design of Cabana's LinkedCellList and DualSPHysics' begincell arrays).
//
// After build(), the particles of cell c are sortedIndex()[cellStart(c) .. cellStart(c+1)).
// Along periodic axes the grid spans exactly the periodic length and neighbour cells wrap
// (minimum image); along other axes it spans the particles' bounding box.
// forEachNeighbourCell() visits each distinct neighbour cell once, also when a periodic axis
// has fewer than three cells.
#pragma once

#include "sph/core/Format.hpp"
#include "sph/core/FatalError.hpp"
#include "sph/core/Types.hpp"
#include "sph/neighbour/Domain.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <limits>
#include <string>
#include <vector>

namespace sph
{

template <int Dim>
class CellList
{
public:
    // Bin positions x[0..n) into cells of at least 'minCellSize'.
    void build(const std::vector<Vec<Dim>>& x, std::size_t n, const Domain<Dim>& domain,
               Real minCellSize)
    {
        domain_ = domain;
        setUpGrid(x, n, minCellSize);

        const std::size_t nCells = cellCount();
        cellStart_.assign(nCells + 1, 0);
        cellOf_.resize(n);
        for (std::size_t i = 0; i < n; ++i)
        {
            cellOf_[i] = cellIndex(x[i]);
            ++cellStart_[cellOf_[i] + 1];
        }
        for (std::size_t c = 0; c < nCells; ++c) cellStart_[c + 1] += cellStart_[c];
        sorted_.resize(n);
        std::vector<std::size_t> fill(cellStart_.begin(), cellStart_.end() - 1);
        for (std::size_t i = 0; i < n; ++i) sorted_[fill[cellOf_[i]]++] = i;
    }

    std::size_t cellCount() const
    {
        std::size_t c = 1;
        for (int a = 0; a < Dim; ++a) c *= static_cast<std::size_t>(cells_[a]);
        return c;
    }
    const std::array<int, Dim>& cellsPerAxis() const { return cells_; }
    std::size_t cellStart(std::size_t c) const { return cellStart_[c]; }
    const std::vector<std::size_t>& sortedIndex() const { return sorted_; }
    std::size_t cellOf(std::size_t i) const { return cellOf_[i]; }

    // Call f(neighbourCell) for every distinct cell adjacent to (or equal to) cell c.
    template <class F>
    void forEachNeighbourCell(std::size_t c, F&& f) const
    {
        std::array<int, Dim> base = unflatten(c);
        std::array<std::size_t, ipow3()> seen{};
        int nSeen = 0;
        for (int k = 0; k < ipow3(); ++k)
        {
            std::array<int, Dim> ijk;
            int code = k;
            bool inside = true;
            for (int a = 0; a < Dim; ++a)
            {
                int idx = base[a] + (code % 3) - 1;
                code /= 3;
                if (domain_.periodic[a]) idx = (idx + cells_[a]) % cells_[a];
                else if (idx < 0 || idx >= cells_[a]) inside = false;
                ijk[a] = idx;
            }
            if (!inside) continue;
            const std::size_t nc = flatten(ijk);
            if (std::find(seen.begin(), seen.begin() + nSeen, nc) != seen.begin() + nSeen)
                continue;
            seen[nSeen++] = nc;
            f(nc);
        }
    }

    // Call f(j) for every particle j in the cells around particle position cell c.
    template <class F>
    void forEachCandidate(std::size_t c, F&& f) const
    {
        forEachNeighbourCell(c, [&](std::size_t nc) {
            for (std::size_t k = cellStart_[nc]; k < cellStart_[nc + 1]; ++k) f(sorted_[k]);
        });
    }

    static constexpr int ipow3() { return Dim == 1 ? 3 : (Dim == 2 ? 9 : 27); }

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
    void setUpGrid(const std::vector<Vec<Dim>>& x, std::size_t n, Real minCellSize)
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
    std::vector<std::size_t> cellStart_;
    std::vector<std::size_t> cellOf_;
    std::vector<std::size_t> sorted_;
};

} // namespace sph
