// ContinuityEquation: conservation of mass, seed paper eq. (3),
//   d rho_i / dt = sum_j m_j (v_i - v_j) . grad_i W_ij.
// Ghost and wall neighbours take part, so a wall resists compression.
// Where particles move with a transport velocity v~ = v + offset (TransportVelocity), v~ takes
// the place of v: the density then follows the particles as a summation density would.
#pragma once

#include "sph/terms/FieldView.hpp"
#include "sph/terms/PairGeometry.hpp"
#include "sph/terms/TermContext.hpp"
#include "sph/terms/TermHooks.hpp"

#include <string>
#include <vector>

namespace sph::terms
{

class ContinuityEquation
{
public:
    static constexpr const char* name = "continuity";
    static constexpr unsigned hooks = hook::pair | hook::changesDensity;
    static std::vector<std::string> keywords() { return {}; }

    template <int Dim>
    static ContinuityEquation fromCase(const TermContext<Dim>&) { return {}; }

    template <int Dim>
    void pair(const FieldView<Dim>& f, std::size_t i, std::size_t j, const PairGeometry<Dim>& g,
              Rates<Dim>& rates) const
    {
        if (f.transportOffset)
            rates.drhodt += f.m[j] * (f.v[i] + f.transportOffset[i] - f.v[j] - f.transportOffset[j])
                                         .dot(g.gradW);
        else
            rates.drhodt += f.m[j] * (f.v[i] - f.v[j]).dot(g.gradW);
    }
};

} // namespace sph::terms
