// SolidFieldView: the FieldView of an elastic-solid scene, plus the per-particle tensors its
// terms read, computed once per force evaluation by SolidScene before the neighbour loop:
//   S            deviatoric stress (integrated, eq. 11)
//   stressRho2   sigma_i / rho_i^2 with sigma = -p I + S (eq. 10), the factor of eq. (9)
//   artificial   R_i of the solid's artificial stress (eq. 20, principal axes), or nullptr
//                when the Model does not list SolidArtificialStress
//   normInv      B_i^{-1}, the inverse kernel normalisation of VelocityGradient (Bonet & Lok
//                1999), when 'velocityGradient kernelCorrected' asks the momentum equation to
//                use it too, else nullptr
#pragma once

#include "sph/terms/FieldView.hpp"

namespace sph::terms
{

template <int Dim>
struct SolidFieldView : FieldView<Dim>
{
    const Tensor<Dim>* S;
    const Tensor<Dim>* stressRho2;
    const Tensor<Dim>* artificial;
    const Tensor<Dim>* normInv = nullptr;

    SolidFieldView(const ParticleSet<Dim>& ps, const Tensor<Dim>* deviatoric,
                   const Tensor<Dim>* sigmaOverRho2, const Tensor<Dim>* artificialStress)
        : FieldView<Dim>(ps), S(deviatoric), stressRho2(sigmaOverRho2),
          artificial(artificialStress)
    {
    }
};

} // namespace sph::terms
