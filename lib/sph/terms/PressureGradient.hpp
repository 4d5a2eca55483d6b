// PressureGradient: the symmetric SPH pressure force of the seed paper, eq. (5),
//   (dv_i/dt)_p = - sum_j m_j ( p_i / rho_i^2 + p_j / rho_j^2 ) grad_i W_ij.
// Antisymmetric in i, j: linear momentum is conserved pair by pair.
#pragma once

#include "sph/terms/FieldView.hpp"
#include "sph/terms/PairGeometry.hpp"
#include "sph/terms/TermContext.hpp"
#include "sph/terms/TermHooks.hpp"

#include <string>
#include <vector>

namespace sph::terms
{

class PressureGradient
{
public:
    static constexpr const char* name = "pressure";
    static constexpr unsigned hooks = hook::pair;
    static std::vector<std::string> keywords() { return {}; }

    template <int Dim>
    static PressureGradient fromCase(const TermContext<Dim>&) { return {}; }

    template <int Dim>
    void pair(const FieldView<Dim>& f, std::size_t i, std::size_t j, const PairGeometry<Dim>& g,
              Rates<Dim>& rates) const
    {
        const Real pi = f.p[i] / (f.rho[i] * f.rho[i]);
        const Real pj = f.p[j] / (f.rho[j] * f.rho[j]);
        rates.dvdt -= f.m[j] * (pi + pj) * g.gradW;
    }
};

} // namespace sph::terms
