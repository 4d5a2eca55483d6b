// ArtificialViscosity: Monaghan's artificial viscous pressure, seed paper eqs. (16)-(17),
//   Pi_ij = -zeta1 (c_i + c_j)(h_i + h_j) / (2 (rho_i + rho_j)) psi_ij
//           + zeta2 (h_i + h_j)^2 / (2 (rho_i + rho_j)) psi_ij^2,
//   psi_ij = v_ij . r_ij / (r_ij^2 + eta^2) when v_ij . r_ij < 0 (approaching), else 0,
// entering the momentum equation beside p/rho^2, eq. (14):
//   (dv_i/dt)_AV = - sum_j m_j Pi_ij grad_i W_ij.
// Pi_ij >= 0, so it repels approaching particles and removes kinetic energy (tested). With one
// smoothing length and sound speed per scene, (c_i + c_j)(h_i + h_j)/2 = 2 c0 h and
// (h_i + h_j)^2/2 = 2 h^2; c_i is taken as c0, which for the |rho/rho0 - 1| <~ 1% of a
// weakly-compressible run changes c by at most ~3%.
//
// Usage (system/sphSchemes):  artificialViscosity { zeta1 0.02; zeta2 0; }   // or: off
#pragma once

#include "sph/terms/FieldView.hpp"
#include "sph/terms/PairGeometry.hpp"
#include "sph/terms/TermContext.hpp"
#include "sph/terms/TermHooks.hpp"

#include <string>
#include <vector>

namespace sph::terms
{

class ArtificialViscosity
{
public:
    static constexpr const char* name = "artificialViscosity";
    static constexpr unsigned hooks = hook::pair;
    static std::vector<std::string> keywords() { return {"artificialViscosity"}; }

    ArtificialViscosity(Real zeta1, Real zeta2, Real c0, Real h)
        : linear_(2.0 * zeta1 * c0 * h), quadratic_(2.0 * zeta2 * h * h), eta2_(0.01 * h * h),
          zeta1_(zeta1), zeta2_(zeta2)
    {
    }

    template <int Dim>
    static ArtificialViscosity fromCase(const TermContext<Dim>& c)
    {
        Real zeta1 = 0, zeta2 = 0;
        if (c.schemes && c.schemes->found("artificialViscosity"))
        {
            if (c.schemes->isDict("artificialViscosity"))
            {
                const auto& d = c.schemes->subDict("artificialViscosity");
                d.allowKeys({"zeta1", "zeta2"});
                zeta1 = d.getInRange("zeta1", 0.0, 10.0);
                zeta2 = d.found("zeta2") ? d.getInRange("zeta2", 0.0, 10.0) : 0.0;
            }
            else
            {
                c.schemes->getWord("artificialViscosity", {"off"});
            }
        }
        return ArtificialViscosity(zeta1, zeta2, c.c0, c.h);
    }

    template <int Dim>
    void pair(const FieldView<Dim>& f, std::size_t i, std::size_t j, const PairGeometry<Dim>& g,
              Rates<Dim>& rates) const
    {
        const Real vr = (f.v[i] - f.v[j]).dot(g.rij);
        if (vr >= 0.0) return;
        const Real psi = vr / (g.r2 + eta2_);
        const Real Pi = (-linear_ * psi + quadratic_ * psi * psi) / (f.rho[i] + f.rho[j]);
        rates.dvdt -= f.m[j] * Pi * g.gradW;
    }

    bool active() const { return linear_ > 0 || quadratic_ > 0; }
    Real zeta1() const { return zeta1_; }
    Real zeta2() const { return zeta2_; }

private:
    Real linear_;     // zeta1 (c_i + c_j)(h_i + h_j) / 2
    Real quadratic_;  // zeta2 (h_i + h_j)^2 / 2
    Real eta2_;
    Real zeta1_, zeta2_;
};

} // namespace sph::terms
