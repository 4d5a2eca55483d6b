// PairGeometry: what every pair term needs about particles i and j, computed once per pair
// inside the fused neighbour loop and shared by all terms of a TermList.
#pragma once

#include "sph/core/Types.hpp"
#include "sph/terms/Rates.hpp"

namespace sph::terms
{

template <int Dim>
struct PairGeometry
{
    Vec<Dim> rij;    // r_i - r_j (minimum image)
    Real r2;         // |r_ij|^2
    Real r;          // |r_ij|
    Vec<Dim> gradW;  // grad_i W(|r_ij|, h)
    Real W = 0;      // W(|r_ij|, h); computed only when a term that is on asks for it
};

} // namespace sph::terms
