// SolidMomentum: the elastic solid's equation of motion, seed paper eq. (9) (eq. 15 without the
// stabilising terms, which are their own classes),
//   dv_i^a/dt = sum_j m_j (sigma_i^{ab} / rho_i^2 + sigma_j^{ab} / rho_j^2) dW_ij/dx_i^b,
// sigma = -p I + S (eq. 10). For sigma = -p I this is the fluid's pressure term (5) exactly:
// compression (p > 0) repels, tension (sigma > 0 along r_ij) attracts (tested). The pair sum is
// antisymmetric in i, j, so linear momentum is conserved to round-off; with a non-isotropic
// sigma the pair force is not central, so angular momentum is conserved only approximately
// (Gray, Monaghan & Swift 2001; measured in validation/ringCollision).
//
// With 'velocityGradient kernelCorrected' (VelocityGradient) the stress is multiplied by the
// inverse kernel normalisation of each particle, B^{-1} (Bonet & Lok 1999; the momentum
// equation of total-Lagrangian corrected SPH, SPHinXsys/TrixiParticles):
//   dv_i/dt = sum_j m_j (sigma_i B_i^{-T} / rho_i^2 + sigma_j B_j^{-T} / rho_j^2) grad_i W_ij,
// the adjoint of the corrected velocity gradient (the pair term stays antisymmetric: linear
// momentum is still conserved to round-off). Without it the surface rows of a plate, where
// the kernel is cut off (B_xx about 0.77 at h = 1.3 dx), transmit about a quarter less
// stress; in bending those rows carry most of the stiffness (validation/oscillatingPlate).
//
// Usage: always on in a solid Model (no dictionary entry of its own).
#pragma once

#include "sph/terms/PairGeometry.hpp"
#include "sph/terms/SolidFieldView.hpp"
#include "sph/terms/TermContext.hpp"
#include "sph/terms/TermHooks.hpp"

#include <string>
#include <vector>

namespace sph::terms
{

class SolidMomentum
{
public:
    static constexpr const char* name = "solidMomentum";
    static constexpr unsigned hooks = hook::pair;
    static std::vector<std::string> keywords() { return {}; }

    template <int Dim>
    static SolidMomentum fromCase(const TermContext<Dim>&) { return {}; }

    template <int Dim>
    void pair(const SolidFieldView<Dim>& f, std::size_t i, std::size_t j,
              const PairGeometry<Dim>& g, Rates<Dim>& rates) const
    {
        if (f.normInv)
            rates.dvdt.noalias() += f.m[j] * ((f.stressRho2[i] * f.normInv[i].transpose() +
                                               f.stressRho2[j] * f.normInv[j].transpose()) *
                                              g.gradW);
        else
            rates.dvdt.noalias() += f.m[j] * ((f.stressRho2[i] + f.stressRho2[j]) * g.gradW);
    }
};

} // namespace sph::terms
