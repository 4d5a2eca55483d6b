// MorrisViscosity: laminar viscous force of Morris, Fox & Zhu (1997), seed paper eq. (6),
//   (dv_i/dt)_visc = sum_j 2 mu m_j / (rho_i rho_j) (r_ij . grad_i W_ij) / (r_ij^2 + eta^2) v_ij,
// with eta^2 = 0.01 h^2. It combines an SPH first derivative with a finite difference, so it
// approximates mu/rho Laplacian(v). Since r_ij . grad_i W_ij < 0, the pair pulls v_i towards
// v_j: the term is diffusive (a shear layer decays; tested). A ghost neighbour contributes
// with its no-slip velocity 2 v_wall - v (GhostWalls), which is what makes the wall no-slip.
//
// Usage (system/sphSchemes):  viscosity Morris;   mu = rho0 nu from constant/transportProperties
#pragma once

#include "sph/terms/FieldView.hpp"
#include "sph/terms/PairGeometry.hpp"
#include "sph/terms/TermContext.hpp"

namespace sph::terms
{

class MorrisViscosity
{
public:
    static constexpr const char* name = "Morris";
    static constexpr bool needsW = false;

    MorrisViscosity(Real dynamicViscosity, Real h)
        : twoMu_(2.0 * dynamicViscosity), eta2_(0.01 * h * h)
    {
    }

    template <int Dim>
    static MorrisViscosity fromCase(const TermContext<Dim>& c)
    {
        return MorrisViscosity(c.rho0 * c.nu, c.h);
    }

    template <int Dim>
    void pair(const FieldView<Dim>& f, std::size_t i, std::size_t j, const PairGeometry<Dim>& g,
              Rates<Dim>& rates) const
    {
        const Real coeff = twoMu_ * f.m[j] / (f.rho[i] * f.rho[j]) * g.rij.dot(g.gradW) /
                           (g.r2 + eta2_);
        rates.dvdt += coeff * (f.v[i] - f.viscousVelocity(j));
    }

    Real dynamicViscosity() const { return 0.5 * twoMu_; }

private:
    Real twoMu_;
    Real eta2_;
};

} // namespace sph::terms
