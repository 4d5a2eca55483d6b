// SolidArtificialStress: the artificial stress against the tensile instability of an elastic
// solid, seed paper eqs. (15), (18), (20), (21) (Gray, Monaghan & Swift 2001, §4; Monaghan 2000):
//   (dv_i/dt)_AS = sum_j m_j (R_i + R_j) phi_ij^n . grad_i W_ij,   phi_ij = W(r_ij) / W(dx0),
// where R_i is built in the principal axes of particle i's stress sigma_i = -p_i I + S_i:
//   2D: tan 2 theta = 2 sigma_xy / (sigma_xx - sigma_yy); principal values
//       s1 = c^2 sxx + 2 s c sxy + s^2 syy,  s2 = s^2 sxx - 2 s c sxy + c^2 syy (c = cos, s = sin);
//   R'_k = -xi s_k / rho_i^2 where s_k > 0 (tension), else 0;
//   back to x, y: R_xx = R'_1 c^2 + R'_2 s^2, R_yy = R'_1 s^2 + R'_2 c^2, R_xy = (R'_1 - R'_2) s c.
// 3D: the three principal directions are the eigenvectors Q of sigma, R = Q diag(R'_k) Q^T
// (tested against hand-computed cases, tests/unit/dim3). Applied per Cartesian component instead, a
// shear stress would switch the term on in directions that are not in tension. A negative R
// enters eq. (15) like a pressure: it pushes apart the particle pairs whose tension would make
// them clump, and grows as they approach through phi^n (tested on two particles).
// Pairs of the same and of different bodies alike (the rings interact as one continuum).
//
// Usage (system/sphSchemes):  artificialStress { xi 0.3; n 4; }    // or: off (xi = 0)
#pragma once

#include "sph/terms/ArtificialStress.hpp"
#include "sph/terms/PairGeometry.hpp"
#include "sph/terms/SolidFieldView.hpp"
#include "sph/terms/TermContext.hpp"
#include "sph/terms/TermHooks.hpp"

#include <Eigen/Eigenvalues>
#include <cmath>

#include <string>
#include <vector>

namespace sph::terms
{

class SolidArtificialStress
{
public:
    static constexpr const char* name = "solidArtificialStress";
    static constexpr unsigned hooks = hook::pair | hook::needsW;
    static std::vector<std::string> keywords() { return {"artificialStress"}; }

    SolidArtificialStress(Real xi, int n, Real kernelAtSpacing)
        : xi_(xi), n_(n), invW0_(1.0 / kernelAtSpacing)
    {
    }

    template <int Dim>
    static SolidArtificialStress fromCase(const TermContext<Dim>& c)
    {
        Real xi = 0;
        int n = 4;
        ArtificialStress::readArtificialStressEntry(c.schemes, xi, n);
        return SolidArtificialStress(xi, n, c.kernelAtSpacing);
    }

    // R_i of eq. (20) for a particle of stress sigma and density rho, in principal axes.
    static Tensor<2> particleStress(const Tensor<2>& sigma, Real rho, Real xi)
    {
        const Real sxx = sigma(0, 0), syy = sigma(1, 1), sxy = 0.5 * (sigma(0, 1) + sigma(1, 0));
        const Real theta = 0.5 * std::atan2(2.0 * sxy, sxx - syy);
        const Real c = std::cos(theta), s = std::sin(theta);
        const Real s1 = c * c * sxx + 2.0 * s * c * sxy + s * s * syy;
        const Real s2 = s * s * sxx - 2.0 * s * c * sxy + c * c * syy;
        const Real k = -xi / (rho * rho);
        const Real r1 = s1 > 0.0 ? k * s1 : 0.0;
        const Real r2 = s2 > 0.0 ? k * s2 : 0.0;
        Tensor<2> R;
        R(0, 0) = r1 * c * c + r2 * s * s;
        R(1, 1) = r1 * s * s + r2 * c * c;
        R(0, 1) = R(1, 0) = (r1 - r2) * s * c;
        return R;
    }

    static Tensor<3> particleStress(const Tensor<3>& sigma, Real rho, Real xi)
    {
        Eigen::SelfAdjointEigenSolver<Tensor<3>> eig(0.5 * (sigma + sigma.transpose()));
        Vec<3> r = eig.eigenvalues();
        for (int k = 0; k < 3; ++k) r[k] = r[k] > 0.0 ? -xi * r[k] / (rho * rho) : 0.0;
        return eig.eigenvectors() * r.asDiagonal() * eig.eigenvectors().transpose();
    }

    template <int Dim>
    Tensor<Dim> particleStress(const Tensor<Dim>& sigma, Real rho) const
    {
        return particleStress(sigma, rho, xi_);
    }

    template <int Dim>
    void pair(const SolidFieldView<Dim>& f, std::size_t i, std::size_t j,
              const PairGeometry<Dim>& g, Rates<Dim>& rates) const
    {
        if (xi_ == 0.0) return;
        const Real phi = g.W * invW0_;
        Real phiN = phi;
        for (int k = 1; k < n_; ++k) phiN *= phi;
        rates.dvdt.noalias() += (f.m[j] * phiN) * ((f.artificial[i] + f.artificial[j]) * g.gradW);
    }

    bool active() const { return xi_ > 0; }
    Real xi() const { return xi_; }
    int n() const { return n_; }

private:
    Real xi_;
    int n_;
    Real invW0_;
};

} // namespace sph::terms
