// TotalLagrangianSolid<Kernel>: an elastic solid in the total-Lagrangian SPH form (Vignjevic,
// Reveles & Campbell 2006; Bonet & Lok 1999; Zhang, Hu & Adams 2017 and Wu et al. 2023 for the
// SPHinXsys form used here). Everything spatial lives in the reference configuration X (the
// particles at t = 0): the neighbour lists, the volumes V0 = m / rho0 and the kernel-corrected
// gradient g_ij = B0_i^T grad_i W(X_i - X_j), B0_i = [sum_j V0_j (X_j - X_i) (x) grad_i W_ij]^-1,
// so a linear field is differentiated exactly. Per step:
//   F_i = sum_j V0_j (x_j - x_i) (x) g_ij                       (deformation gradient)
//   P_i = F_i S_i,  S_i = lambda tr(E_i) I + 2 mu E_i,  E_i = (F_i^T F_i - I) / 2
//         (St Venant-Kirchhoff: Hooke's law, plane strain in 2D, at small strain, any rotation)
//   m_i dv_i/dt = sum_j V0_i V0_j (P_i B0_i^T + P_j B0_j^T) grad_i W_ij       (+ viscosity)
// The elastic force is exactly -dU/dx_i of the discrete strain energy U = sum_i V0_i psi(F_i),
// psi = lambda/2 tr(E)^2 + mu E:E (the reference neighbour lists are symmetric), so the
// elastic energy is conserved by construction; the pair force is antisymmetric (linear
// momentum to round-off); no neighbour search after the start and no tensile instability
// (no artificial stress). Monaghan's artificial viscosity (seed eqs. 16-17) may be added on the
// current pair geometry of the reference neighbours, rho_i = rho0 / det F_i; it only removes
// energy, and its power is returned so a run can account for it.
// Particles that do not move (a clamp) keep their place but take part in every sum.
// Time stepping: kick-drift-kick (velocity Verlet), the viscosity at the drifted positions with
// the half-step velocity.
#pragma once

#include "sph/core/FatalError.hpp"
#include "sph/core/MemoryUse.hpp"
#include "sph/core/Types.hpp"

#include <Eigen/LU>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <numeric>
#include <string>
#include <vector>

namespace sph::solid
{

template <class Kernel>
class TotalLagrangianSolid
{
public:
    static constexpr int Dim = Kernel::dim;
    using V = Vec<Dim>;
    using T = Tensor<Dim>;

    struct Properties
    {
        Real rho0 = 0, lambda = 0, mu = 0;
        Real zeta1 = 0, zeta2 = 0, c0 = 0;  // artificial viscosity (off when both are 0)
    };

    // X: reference positions (also the start positions), v: start velocities, volume: V0,
    // moves: false for a particle held in place.
    TotalLagrangianSolid(std::vector<V> X, std::vector<V> v, std::vector<Real> volume,
                         std::vector<char> moves, const Kernel& kernel, const Properties& p)
        : kernel_(kernel), p_(p), X_(std::move(X)), x_(X_), v_(std::move(v)),
          V0_(std::move(volume)), moves_(std::move(moves))
    {
        const std::size_t n = X_.size();
        if (v_.size() != n || V0_.size() != n || moves_.size() != n)
            throw FatalError("TotalLagrangianSolid: position, velocity, volume and 'moves' counts "
                             "differ");
        buildNeighbours();
        B0_.resize(n);
        for (std::size_t i = 0; i < n; ++i)
        {
            T A = T::Zero();
            for (std::size_t k = start_[i]; k < start_[i + 1]; ++k)
                A.noalias() += V0_[nbr_[k]] * ((X_[nbr_[k]] - X_[i]) * gradW0_[k].transpose());
            if (!(std::abs(A.determinant()) > 1e-6))
                throw FatalError("TotalLagrangianSolid: particle " + std::to_string(i) +
                                 " has too few neighbours for the kernel correction");
            B0_[i] = A.inverse();
        }
        F_.assign(n, T::Identity());
        P_.assign(n, T::Zero());
        a_.assign(n, V::Zero());
        aVisc_.assign(n, V::Zero());
        update(v_);
    }

    // The stress state from the current positions (F, P) and the accelerations for velocities vel.
    void update(const std::vector<V>& vel)
    {
        updateStress();
        updateAccelerations(vel);
    }

    // The state of a checkpoint: positions, velocities and the accelerations of the step that
    // reached them (the viscous part was evaluated with the half-step velocity, so it is not
    // recomputed from v); F and P follow from the positions, so the run continues bit-identically.
    void restore(std::vector<V> x, std::vector<V> v, std::vector<V> a, std::vector<V> aVisc)
    {
        const std::size_t n = X_.size();
        if (x.size() != n || v.size() != n || a.size() != n || aVisc.size() != n)
            throw FatalError("TotalLagrangianSolid: the state to restore has " +
                             std::to_string(x.size()) + " particles, the solid " +
                             std::to_string(n));
        x_ = std::move(x);
        v_ = std::move(v);
        a_ = std::move(a);
        aVisc_ = std::move(aVisc);
        updateStress();
    }

    // F and P B0^T of every particle from the current positions.
    void updateStress()
    {
        const std::size_t n = x_.size();
        // Each particle writes only its own F, P and a: any thread count gives the same bits.
#pragma omp parallel for schedule(static)
        for (std::size_t i = 0; i < n; ++i)
        {
            T F = T::Zero();
            for (std::size_t k = start_[i]; k < start_[i + 1]; ++k)
                F.noalias() += V0_[nbr_[k]] * ((x_[nbr_[k]] - x_[i]) * gradW0_[k].transpose());
            F_[i] = F * B0_[i];
            P_[i] = F_[i] * secondPiola(F_[i]) * B0_[i].transpose();  // P B0^T, for the force
        }
    }

    // The accelerations (elastic and viscous) for velocities vel at the current stress state.
    void updateAccelerations(const std::vector<V>& vel)
    {
        const std::size_t n = x_.size();
        const bool viscous = p_.zeta1 > 0 || p_.zeta2 > 0;
        const Real h = kernel_.h(), eta2 = 0.01 * h * h;
#pragma omp parallel for schedule(static)
        for (std::size_t i = 0; i < n; ++i)
        {
            V f = V::Zero(), fv = V::Zero();
            if (moves_[i])
                for (std::size_t k = start_[i]; k < start_[i + 1]; ++k)
                {
                    const std::size_t j = nbr_[k];
                    f.noalias() += V0_[j] * ((P_[i] + P_[j]) * gradW0_[k]);
                    if (!viscous) continue;
                    const V xij = x_[i] - x_[j];
                    const Real vr = (vel[i] - vel[j]).dot(xij);
                    if (vr >= 0) continue;
                    const Real r = xij.norm(), psi = vr / (r * r + eta2);
                    const Real rhoSum = density(i) + density(j);
                    const Real Pi = (-2 * p_.zeta1 * p_.c0 * h * psi +
                                     2 * p_.zeta2 * h * h * psi * psi) / rhoSum;
                    fv.noalias() -= p_.rho0 * V0_[j] * Pi * kernel_.gradient(xij, r);
                }
            a_[i] = f / p_.rho0 + fv;  // V0_i V0_j P / m_i = V0_j P / rho0
            aVisc_[i] = fv;
        }
    }

    // One kick-drift-kick step of length dt; returns the viscosity's mean power over the step
    // (<= 0).
    Real step(Real dt)
    {
        const std::size_t n = x_.size();
        Real power = viscousPower();
        for (std::size_t i = 0; i < n; ++i)
            if (moves_[i])
            {
                v_[i] += 0.5 * dt * a_[i];
                x_[i] += dt * v_[i];
            }
        update(v_);
        for (std::size_t i = 0; i < n; ++i)
            if (moves_[i]) v_[i] += 0.5 * dt * a_[i];
        return 0.5 * (power + viscousPower());
    }

    // sum_i m_i v_i . a_visc,i at the current state (the rate of the viscosity's work).
    Real viscousPower() const
    {
        Real s = 0;
        for (std::size_t i = 0; i < x_.size(); ++i) s += p_.rho0 * V0_[i] * v_[i].dot(aVisc_[i]);
        return s;
    }

    // U = sum_i V0_i psi(F_i), psi = lambda/2 tr(E)^2 + mu E:E.
    Real strainEnergy() const
    {
        Real U = 0;
        for (std::size_t i = 0; i < x_.size(); ++i)
        {
            const T E = greenLagrange(F_[i]);
            U += V0_[i] * (0.5 * p_.lambda * E.trace() * E.trace() + p_.mu * E.squaredNorm());
        }
        return U;
    }
    Real kineticEnergy() const
    {
        Real K = 0;
        for (std::size_t i = 0; i < x_.size(); ++i)
            K += 0.5 * p_.rho0 * V0_[i] * v_[i].squaredNorm();
        return K;
    }

    // The Cauchy stress sigma = P F^T / det F of particle i.
    T cauchyStress(std::size_t i) const
    {
        const T& F = F_[i];
        return F * secondPiola(F) * F.transpose() / F.determinant();
    }
    T firstPiola(std::size_t i) const { return F_[i] * secondPiola(F_[i]); }
    Real density(std::size_t i) const { return p_.rho0 / F_[i].determinant(); }

    // After editing positions() or velocities() from outside: recompute the state.
    void refresh() { update(v_); }

    std::size_t size() const { return x_.size(); }
    std::vector<V>& positions() { return x_; }
    std::vector<V>& velocities() { return v_; }
    const std::vector<V>& positions() const { return x_; }
    const std::vector<V>& velocities() const { return v_; }
    const std::vector<V>& accelerations() const { return a_; }
    const std::vector<V>& viscousAccelerations() const { return aVisc_; }
    const std::vector<V>& referencePositions() const { return X_; }
    const T& deformationGradient(std::size_t i) const { return F_[i]; }
    Real volume(std::size_t i) const { return V0_[i]; }
    bool moves(std::size_t i) const { return moves_[i] != 0; }
    std::size_t pairCount() const { return nbr_.size(); }
    const Kernel& kernel() const { return kernel_; }

    // The bytes of its fields, for the log's memory line.
    MemoryGroup memoryUse() const
    {
        MemoryGroup g{"totalLagrangian", {}};
        g.add("X", X_);
        g.add("x", x_);
        g.add("v", v_);
        g.add("a", a_);
        g.add("aVisc", aVisc_);
        g.add("V0", V0_);
        g.add("neighbours", nbr_);
        g.add("gradW0", gradW0_);
        g.add("B0", B0_);
        g.add("F", F_);
        g.add("PB0T", P_);
        return g;
    }

private:
    static T greenLagrange(const T& F) { return 0.5 * (F.transpose() * F - T::Identity()); }
    T secondPiola(const T& F) const
    {
        const T E = greenLagrange(F);
        return p_.lambda * E.trace() * T::Identity() + 2 * p_.mu * E;
    }

    // The reference neighbours within the support (a sweep along x over particles sorted by X_x)
    // and grad_i W(X_i - X_j) of each pair.
    void buildNeighbours()
    {
        const std::size_t n = X_.size();
        const Real s = kernel_.support(), s2 = s * s;
        std::vector<std::size_t> order(n);
        std::iota(order.begin(), order.end(), 0);
        std::sort(order.begin(), order.end(),
                  [&](std::size_t a, std::size_t b) { return X_[a][0] < X_[b][0]; });
        std::vector<std::vector<std::size_t>> lists(n);
        for (std::size_t a = 0; a < n; ++a)
            for (std::size_t b = a + 1; b < n && X_[order[b]][0] - X_[order[a]][0] < s; ++b)
            {
                const std::size_t i = order[a], j = order[b];
                const Real r2 = (X_[i] - X_[j]).squaredNorm();
                if (r2 < s2 && r2 > 0)
                {
                    lists[i].push_back(j);
                    lists[j].push_back(i);
                }
            }
        start_.assign(n + 1, 0);
        for (std::size_t i = 0; i < n; ++i)
        {
            std::sort(lists[i].begin(), lists[i].end());
            start_[i + 1] = start_[i] + lists[i].size();
        }
        nbr_.resize(start_[n]);
        gradW0_.resize(start_[n]);
        for (std::size_t i = 0; i < n; ++i)
            for (std::size_t k = 0; k < lists[i].size(); ++k)
            {
                const std::size_t j = lists[i][k];
                const V Xij = X_[i] - X_[j];
                nbr_[start_[i] + k] = j;
                gradW0_[start_[i] + k] = kernel_.gradient(Xij, Xij.norm());
            }
    }

    Kernel kernel_;
    Properties p_;
    std::vector<V> X_, x_, v_, a_, aVisc_;
    std::vector<Real> V0_;
    std::vector<char> moves_;
    std::vector<std::size_t> start_, nbr_;
    std::vector<V> gradW0_;
    std::vector<T> B0_, F_, P_;  // P_ holds P B0^T
};

} // namespace sph::solid
