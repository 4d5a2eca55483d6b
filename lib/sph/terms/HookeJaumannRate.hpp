// HookeJaumannRate: the deviatoric stress rate of an isotropic elastic solid, Hooke's law in
// Jaumann's objective form, seed paper eq. (11),
//   dS^{ab}/dt = 2 mu (eps'^{ab} - delta^{ab} eps'^{cc} / 3) + S^{ac} Omega^{bc} + Omega^{ac} S^{cb},
// i.e. dS/dt = 2 mu (e - tr(e) I / 3) + S Omega^T + Omega S, from the SPH velocity gradient L
// (VelocityGradient, L^{ab} = dv^a/dx^b): strain rate e = (L + L^T) / 2, rotation rate
// Omega = (L - L^T) / 2. Since Omega^T = -Omega the rotation part is Omega S - S Omega: a stress
// carried by a rigid rotation Q(t) rotates as Q S Q^T (tested).
// In 2D the 1/3 is kept: this is plane strain (e_zz = 0), with the out-of-plane deviatoric stress
// S_zz = -(S_xx + S_yy) implied (its rate is -2 mu tr(e) / 3 and the rotation terms do not touch
// it), so the stored in-plane S need not be traceless (PHYSICS-NOTES).
// A per-particle 'finish' term: it runs after the pair loop has summed grad v.
//
// Usage: always on in a solid Model; mu = E / (2 (1 + nu)) from constant/solidProperties.
#pragma once

#include "sph/terms/PairGeometry.hpp"
#include "sph/terms/SolidFieldView.hpp"
#include "sph/terms/TermContext.hpp"
#include "sph/terms/TermHooks.hpp"

#include <string>
#include <vector>

namespace sph::terms
{

class HookeJaumannRate
{
public:
    static constexpr const char* name = "hookeJaumann";
    static constexpr unsigned hooks = hook::finish;
    static std::vector<std::string> keywords() { return {}; }
    template <int D>
    using Rate = StressRate<D>;

    explicit HookeJaumannRate(Real shearModulus) : mu_(shearModulus) {}

    template <int Dim>
    static HookeJaumannRate fromCase(const TermContext<Dim>& c)
    {
        return HookeJaumannRate(c.shearModulus);
    }

    // dS/dt from the velocity gradient L and the current deviatoric stress S.
    template <int Dim>
    Tensor<Dim> rate(const Tensor<Dim>& L, const Tensor<Dim>& S) const
    {
        const Tensor<Dim> e = 0.5 * (L + L.transpose());
        const Tensor<Dim> omega = 0.5 * (L - L.transpose());
        return 2.0 * mu_ * (e - (e.trace() / 3.0) * Tensor<Dim>::Identity()) +
               S * omega.transpose() + omega * S;
    }

    // R: a rate record with VelocityGradientRate (grad v, summed) and StressRate (dS/dt).
    template <int Dim, class R>
    void finish(const SolidFieldView<Dim>& f, std::size_t i, R& rates) const
    {
        rates.dSdt = rate<Dim>(rates.gradV, f.S[i]);
    }

    Real shearModulus() const { return mu_; }

private:
    Real mu_;
};

} // namespace sph::terms
