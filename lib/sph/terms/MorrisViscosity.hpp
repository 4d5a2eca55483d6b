// MorrisViscosity: laminar viscous force of Morris, Fox & Zhu (1997), seed paper eq. (6),
//   (dv_i/dt)_visc = sum_j 2 mu m_j / (rho_i rho_j) (r_ij . grad_i W_ij) / (r_ij^2 + eta^2) v_ij,
// with eta^2 = 0.01 h^2. It combines an SPH first derivative with a finite difference, so it
// approximates mu/rho Laplacian(v). Since r_ij . grad_i W_ij < 0, the pair pulls v_i towards
// v_j: the term is diffusive (a shear layer decays; tested). A ghost neighbour contributes
// with its no-slip velocity 2 v_wall - v (GhostWalls), which is what makes the wall no-slip.
//
// Boundary particles (seed §4.2) carry the wall velocity. Seen by this operator, a fluid whose
// velocity stops dead at the wall and stays at the wall's value all through the wall layers
// has a kink there: the first fluid layers feel too much drag (a Poiseuille channel at 20
// particles across needed 10% too much force: the no-slip wall sits about dx/2 inside the
// fluid). 'noSlip extrapolated' gives each boundary particle B, for the pair with fluid A, the
// velocity the flow would have continued to behind the wall (Morris, Fox & Zhu 1997, J. Comput.
// Phys. 136, 214, §2.5): v_B = v_w - (d_B / d_A)(v_A - v_w), i.e. the pair sees
//   v_A - v_B = beta (v_A - v_w),   beta = min(beta_max, 1 + d_B / d_A),   beta_max = 1.5,
// with d_A, d_B the distances of A and B from the wall surface (the scene's walls provide them).
//
// Usage (system/sphSchemes):  viscosity Morris;   mu = rho0 nu from constant/transportProperties
//                             noSlip    wallVelocity;  // seed §4.2 (default) | extrapolated
#pragma once

#include "sph/terms/FieldView.hpp"
#include "sph/terms/PairGeometry.hpp"
#include "sph/terms/TermContext.hpp"

#include <algorithm>

namespace sph::terms
{

class MorrisViscosity
{
public:
    static constexpr const char* name = "Morris";
    static constexpr bool needsW = false;

    MorrisViscosity(Real dynamicViscosity, Real h, bool extrapolateAtWalls = false)
        : twoMu_(2.0 * dynamicViscosity), eta2_(0.01 * h * h), extrapolate_(extrapolateAtWalls)
    {
    }

    template <int Dim>
    static MorrisViscosity fromCase(const TermContext<Dim>& c)
    {
        const bool extrapolate = c.schemes && c.schemes->found("noSlip") &&
                                 c.schemes->getWord("noSlip", {"wallVelocity", "extrapolated"}) ==
                                     "extrapolated";
        return MorrisViscosity(c.rho0 * c.nu, c.h, extrapolate);
    }

    template <int Dim>
    void pair(const FieldView<Dim>& f, std::size_t i, std::size_t j, const PairGeometry<Dim>& g,
              Rates<Dim>& rates) const
    {
        const Real coeff = twoMu_ * f.m[j] / (f.rho[i] * f.rho[j]) * g.rij.dot(g.gradW) /
                           (g.r2 + eta2_);
        if (extrapolate_ && isBoundary(f.type[j]) && f.type[i] == fluid)
        {
            const Real beta = f.wallDistance[i] > 0
                                  ? std::min(betaMax, 1.0 + f.wallDistance[j] / f.wallDistance[i])
                                  : betaMax;
            rates.dvdt += coeff * beta * (f.v[i] - f.v[j]);
            return;
        }
        rates.dvdt += coeff * (f.v[i] - f.viscousVelocity(j));
    }

    bool extrapolatesAtWalls() const { return extrapolate_; }

    Real dynamicViscosity() const { return 0.5 * twoMu_; }

private:
    static constexpr Real betaMax = 1.5;
    static constexpr int fluid = static_cast<int>(ParticleType::Fluid);
    static bool isBoundary(int t)
    {
        return t == static_cast<int>(ParticleType::Wall) ||
               t == static_cast<int>(ParticleType::WallInterface);
    }

    Real twoMu_;
    Real eta2_;
    bool extrapolate_ = false;
};

} // namespace sph::terms
