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
//   v_A - v_B = beta (v_A - v_w),   beta = min(beta_max, 1 + d_B / d_A),   beta_max = 6,
// with d_A, d_B the distances of A and B from the wall surface (the scene's walls provide them).
//
// Usage (system/sphSchemes):  viscosity Morris;   mu = rho0 nu from constant/transportProperties
//                             noSlip    wallVelocity;  // seed §4.2 (default) | extrapolated
#pragma once

#include "sph/core/FatalError.hpp"
#include "sph/terms/FieldView.hpp"
#include "sph/terms/PairGeometry.hpp"
#include "sph/terms/TermContext.hpp"
#include "sph/terms/TermHooks.hpp"

#include <algorithm>

#include <string>
#include <vector>

namespace sph::terms
{

class MorrisViscosity
{
public:
    static constexpr const char* name = "Morris";
    static constexpr unsigned hooks = hook::pair | hook::check;
    static std::vector<std::string> keywords() { return {"viscosity", "noSlip"}; }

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

    // 'noSlip extrapolated' needs each particle's distance from the walls.
    template <int Dim>
    void check(const ParticleSet<Dim>& ps) const
    {
        if (extrapolate_ && ps.wallDistance.empty())
            throw FatalError("system/sphSchemes: 'noSlip extrapolated' needs the distances of the "
                             "particles from the walls, which this application's walls do not "
                             "provide; use 'noSlip wallVelocity' (ghost walls are no-slip by "
                             "construction)");
    }

    bool extrapolatesAtWalls() const { return extrapolate_; }

    Real dynamicViscosity() const { return 0.5 * twoMu_; }

private:
    // Wall rows at dx/2, 3dx/2, 5dx/2 behind the wall and the first fluid row dx/2 in front need
    // beta up to 1 + (5dx/2) / (dx/2) = 6 for the linear extension through the wall; the cap
    // only bites for a particle closer to the wall than its nominal dx/2, where 1/d_A would
    // explode. (Morris et al. capped at 1.5; that left a plane channel of these walls with 6%
    // too little drag at 20 particles across.)
    static constexpr Real betaMax = 6.0;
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
