// VelocityGradient: the SPH velocity gradient the solid's stress rate needs (seed paper §2.2;
// Gray, Monaghan & Swift 2001, eq. 2.13),
//   (grad v)_i^{ab} = dv^a/dx^b |_i = sum_j (m_j / rho_j) (v_j^a - v_i^a) dW_ij/dx_i^b.
// The (v_j - v_i) form gives zero for a uniform velocity (rigid translation: no strain), also at
// a free surface; for a linear field it returns L B_i with the kernel's normalisation
//   B_i = sum_j (m_j / rho_j) (r_j - r_i) (x) grad_i W_ij,
// which is close to I inside a lattice but falls to about half of it in the direction normal to
// a free surface: there the standard form underestimates the strain rate, and a plate in bending,
// whose largest strains are at its surfaces, comes out too soft (measured in
// validation/oscillatingPlate). 'corrected' multiplies by B_i^{-1} (Bonet & Lok 1999,
// Randles & Libersky 1996), exact for any linear velocity field, also at surfaces (tested); it
// falls back to the standard form where B_i is near singular (|det B_i| < 0.05: a particle with
// too few neighbours to span the plane). Only the strain and rotation rates change: the momentum
// equation, and so the conservation of linear momentum, is untouched.
// Fixed (clamp) neighbours take part with their own (zero) velocity, which is how a clamp holds
// a plate. The finish stage must run before HookeJaumannRate's (list it first in the Model).
//
// 'kernelCorrected' is 'corrected' plus the same B^{-1} in the momentum equation
// (SolidMomentum): the material then computes B_i^{-1} of every particle in a pass before the
// force loop (ElasticSolid::beforePairs), which the gradient uses as well. The pair of corrected gradient and corrected momentum equation is
// the linearisation of total-Lagrangian corrected SPH; the standard pair leaves the plate's
// surface rows too soft (validation/oscillatingPlate).
//
// Usage (system/sphSchemes):  velocityGradient standard;   // the seed's (default); or
//                             velocityGradient corrected;  // B^{-1} in grad v only
//                             velocityGradient kernelCorrected;  // and in the momentum eq.
#pragma once

#include "sph/terms/FieldView.hpp"
#include "sph/terms/PairGeometry.hpp"
#include "sph/terms/SolidFieldView.hpp"
#include "sph/terms/TermContext.hpp"
#include "sph/terms/TermHooks.hpp"

#include <cmath>
#include <string>

#include <string>
#include <vector>

namespace sph::terms
{

class VelocityGradient
{
public:
    static constexpr const char* name = "velocityGradient";
    static constexpr unsigned hooks = hook::pair | hook::finish;
    static std::vector<std::string> keywords() { return {"velocityGradient"}; }
    template <int D>
    using Rate = VelocityGradientRate<D>;

    explicit VelocityGradient(bool corrected = false, bool momentum = false)
        : corrected_(corrected || momentum), momentum_(momentum)
    {
    }

    template <int Dim>
    static VelocityGradient fromCase(const TermContext<Dim>& c)
    {
        std::string word = "standard";
        if (c.schemes && c.schemes->found("velocityGradient"))
            word = c.schemes->getWord("velocityGradient", {"standard", "corrected", "kernelCorrected"});
        return VelocityGradient(word != "standard", word == "kernelCorrected");
    }

    template <int Dim>
    void pair(const FieldView<Dim>& f, std::size_t i, std::size_t j, const PairGeometry<Dim>& g,
              VelocityGradientRate<Dim>& rates) const
    {
        const Real Vj = f.m[j] / f.rho[j];
        rates.gradV.noalias() += Vj * ((f.v[j] - f.v[i]) * g.gradW.transpose());
        // kernelCorrected: B_i^{-1} is the material's, from its pass before the pair loop (the
        // same sum over the same neighbours in the same order), so it is not summed twice.
        if (corrected_ && !momentum_)
            rates.gradVNormalisation.noalias() -= Vj * (g.rij * g.gradW.transpose());
    }

    // With kernelCorrected the field view must carry B^{-1} (f.normInv: ElasticSolid sets it).
    template <int Dim>
    void finish(const SolidFieldView<Dim>& f, std::size_t i, VelocityGradientRate<Dim>& rates) const
    {
        if (!corrected_) return;
        if (momentum_) rates.gradV = rates.gradV * f.normInv[i];
        else rates.gradV = rates.gradV * normalisationInverse<Dim>(rates.gradVNormalisation);
    }

    bool corrected() const { return corrected_; }
    bool correctsMomentum() const { return momentum_; }

    // B_i^{-1} from the summed normalisation B_i = sum_j V_j (r_j - r_i) (x) grad_i W_ij, or I
    // where B_i is near singular (the same fallback as the gradient's).
    template <int Dim>
    static Tensor<Dim> normalisationInverse(const Tensor<Dim>& B)
    {
        const Real det = B.determinant();
        return std::abs(det) > 0.05 ? Tensor<Dim>(B.inverse()) : Tensor<Dim>(Tensor<Dim>::Identity());
    }

private:
    bool corrected_, momentum_;
};

} // namespace sph::terms
