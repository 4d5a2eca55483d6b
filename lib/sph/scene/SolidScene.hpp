// SolidScene<Model>: the elastic solid of the seed paper §2.2 with the stabilising terms of §3,
// assembled at compile time from a Model (kernel, equation of state eos::LinearSolid, term list,
// boundary, integrator), in the same shape as FluidScene.
//
// State per particle: x, v, rho (ParticleSet) and the deviatoric stress S (here; integrated by
// the predictor-corrector like x, v, rho), plus the body each particle belongs to (ring 0 or 1),
// which only the monitors use: the physics treats all particles as one continuum. Both go into
// checkpoints (saveState/restoreState, TimeLoop's hooks) in the particle order of the moment.
//
// One evaluation of the rates (computeRates) is, in order:
//   1. per particle: p from rho (eq. 12), sigma = -p I + S (eq. 10), sigma / rho^2 (eq. 9) and,
//      if the Model lists SolidArtificialStress, R_i in principal axes (eq. 20);
//   2. cell list rebuilt (counting sort); with 'velocityGradient kernelCorrected', a first
//      neighbour pass for every particle's kernel normalisation B_i^{-1}, which the corrected
//      momentum equation needs for both particles of a pair (VelocityGradient, SolidMomentum);
//   3. ONE fused neighbour loop in gather form over the listed pair terms (continuity, momentum,
//      velocity gradient, artificial viscosity, artificial stress, XSPH), then the per-particle
//      terms and the 'finish' terms (the Jaumann stress rate from the summed velocity gradient).
// Each particle writes only its own rates: no atomics, bit-identical for any thread count.
#pragma once

#include "sph/core/Types.hpp"
#include "sph/io/Checkpoint.hpp"
#include "sph/neighbour/CellList.hpp"
#include "sph/neighbour/Domain.hpp"
#include "sph/particles/ParticleSet.hpp"
#include "sph/terms/PairGeometry.hpp"
#include "sph/terms/SolidArtificialStress.hpp"
#include "sph/terms/SolidFieldView.hpp"
#include "sph/terms/VelocityGradient.hpp"
#include "sph/terms/XsphCorrection.hpp"

#include <array>
#include <cmath>
#include <vector>

namespace sph
{

template <class Model>
class SolidScene
{
public:
    static constexpr int Dim = Model::dim;
    using Kernel = typename Model::Kernel;
    using Eos = typename Model::Eos;
    using Terms = typename Model::Terms;
    using Boundary = typename Model::Boundary;
    using SceneRates = terms::SolidRates<Dim>;
    static constexpr bool hasXsph = Terms::template has<terms::XsphCorrection>();
    static constexpr bool hasTransport = false;  // particles move with v (+ XSPH)
    static constexpr bool hasArtificialStress =
        Terms::template has<terms::SolidArtificialStress>();

    SolidScene(ParticleSet<Dim> particles, std::vector<int> body, Domain<Dim> domain,
               Kernel kernel, Eos eos, Terms terms, Boundary boundary)
        : particles_(std::move(particles)), body_(std::move(body)), domain_(domain),
          kernel_(kernel), eos_(eos), terms_(std::move(terms)), boundary_(std::move(boundary))
    {
        S_.assign(particles_.realCount(), Tensor<Dim>::Zero());
        updateStress();
    }

    void computeRates(Real /*time*/)
    {
        updateStress();
        boundary_.update(particles_, kernel_.support());
        cells_.build(particles_.x, particles_.size(), domain_, kernel_.support());
        rates_.resize(particles_.realCount());

        terms::SolidFieldView<Dim> f(particles_, S_.data(), stressRho2_.data(),
                                     hasArtificialStress ? artificial_.data() : nullptr);
        const std::size_t nReal = particles_.realCount();
        const Real support2 = kernel_.support() * kernel_.support();
        const auto& sorted = cells_.sortedIndex();
        const long nCells = static_cast<long>(cells_.cellCount());
        if (correctsMomentum())
        {
            computeNormalisation();
            f.normInv = normInv_.data();
        }

#pragma omp parallel for schedule(static)
        for (long c = 0; c < nCells; ++c)
        {
            std::array<std::size_t, CellList<Dim>::stencilSize()> near;
            int nNear = 0;
            cells_.forEachNeighbourCell(c, [&](std::size_t nc) { near[nNear++] = nc; });
            for (std::size_t k = cells_.cellStart(c); k < cells_.cellStart(c + 1); ++k)
            {
                const std::size_t i = sorted[k];
                if (i >= nReal) continue;
                SceneRates r;
                terms::PairGeometry<Dim> g;
                for (int n = 0; n < nNear; ++n)
                {
                    const std::size_t end = cells_.cellStart(near[n] + 1);
                    for (std::size_t kj = cells_.cellStart(near[n]); kj < end; ++kj)
                    {
                        const std::size_t j = sorted[kj];
                        g.rij = domain_.separation(f.x[i], f.x[j]);
                        g.r2 = g.rij.squaredNorm();
                        if (g.r2 >= support2 || g.r2 == 0.0) continue;
                        g.r = std::sqrt(g.r2);
                        g.gradW = kernel_.gradient(g.rij, g.r);
                        if constexpr (Terms::needsW) g.W = kernel_.value(g.r);
                        terms_.pair(f, i, j, g, r);
                    }
                }
                terms_.particle(i, r);
                terms_.finish(f, i, r);
                rates_[i] = r;
            }
        }
    }

    // Whether the momentum equation uses the kernel normalisation (velocityGradient kernelCorrected).
    bool correctsMomentum() const
    {
        if constexpr (Terms::template has<terms::VelocityGradient>())
            return terms_.template get<terms::VelocityGradient>().correctsMomentum();
        else
            return false;
    }
    const std::vector<Tensor<Dim>>& normalisationInverse() const { return normInv_; }

    // Reorder the real particles by cell (ids, stresses and body labels go with them).
    void sortByCell()
    {
        particles_.clearGhosts();
        CellList<Dim> cl;
        cl.build(particles_.x, particles_.realCount(), domain_, kernel_.support());
        const auto& order = cl.sortedIndex();
        particles_.permuteReal(order);
        ParticleSet<Dim>::permuteField(S_, order);
        ParticleSet<Dim>::permuteField(body_, order);
    }

    // The per-particle state outside the ParticleSet, for checkpoints: S (Dim x Dim per
    // particle, row by row) and the body labels. B^{-1}, sigma / rho^2 and R are recomputed
    // from x, rho and S at every evaluation and are not stored.
    io::StateMap saveState() const
    {
        std::vector<double> S(S_.size() * Dim * Dim), body(body_.begin(), body_.end());
        for (std::size_t i = 0; i < S_.size(); ++i)
            for (int a = 0; a < Dim; ++a)
                for (int b = 0; b < Dim; ++b) S[(i * Dim + a) * Dim + b] = S_[i](a, b);
        return {{"deviatoricStress", std::move(S)}, {"body", std::move(body)}};
    }
    // After the particles were restored (same count): their S and body labels.
    void restoreState(const io::CheckpointState& c)
    {
        const std::size_t n = particles_.realCount();
        const auto& S = c.get("deviatoricStress", n * Dim * Dim);
        const auto& body = c.get("body", n);
        S_.resize(n);
        for (std::size_t i = 0; i < n; ++i)
            for (int a = 0; a < Dim; ++a)
                for (int b = 0; b < Dim; ++b) S_[i](a, b) = S[(i * Dim + a) * Dim + b];
        body_.assign(body.begin(), body.end());
    }

    // Integrator interface.
    ParticleSet<Dim>& particles() { return particles_; }
    const ParticleSet<Dim>& particles() const { return particles_; }
    const std::vector<SceneRates>& rates() const { return rates_; }
    std::vector<Tensor<Dim>>& deviatoricStress() { return S_; }
    const std::vector<Tensor<Dim>>& deviatoricStress() const { return S_; }
    // The scene's per-particle storage, for the log's "Memory" line.
    MemoryUse memoryUse() const
    {
        MemoryGroup solid{"solid", {}};
        solid.add("body", body_);
        solid.add("S", S_);
        solid.add("stressOverRho2", stressRho2_);
        solid.add("artificialStress", artificial_);
        solid.add("normalisation", normInv_);
        MemoryGroup rates{"rates", {}};
        rates.add("dvdt,drhodt,xsph,gradV,gradVNormalisation,dSdt", rates_);
        return {particles_.memoryUse(), solid, rates, cells_.memoryUse()};
    }
    Vec<Dim> positionRate(std::size_t i) const
    {
        if constexpr (hasXsph) return particles_.v[i] + rates_[i].xsph;
        else return particles_.v[i];
    }
    bool movesParticle(std::size_t i) const
    {
        return particles_.type[i] == static_cast<int>(ParticleType::Solid);
    }
    bool evolvesDensity(std::size_t) const { return true; }
    bool evolvesStress(std::size_t) const { return true; }
    void wrap(Vec<Dim>& x) const { domain_.wrap(x); }

    // The full in-plane stress sigma = -p I + S (eq. 10) of particle i, with the current p.
    Tensor<Dim> stress(std::size_t i) const
    {
        return S_[i] - eos_.pressure(particles_.rho[i]) * Tensor<Dim>::Identity();
    }
    // S:S including the implied out-of-plane S_zz = -(S_xx + S_yy) in 2D (plane strain).
    Real deviatoricSquared(std::size_t i) const
    {
        Real s2 = S_[i].squaredNorm();
        if constexpr (Dim == 2) s2 += S_[i].trace() * S_[i].trace();
        return s2;
    }
    const std::vector<int>& body() const { return body_; }
    const Domain<Dim>& domain() const { return domain_; }
    const Kernel& kernel() const { return kernel_; }
    const Eos& eos() const { return eos_; }
    Terms& terms() { return terms_; }
    const Terms& terms() const { return terms_; }
    Boundary& boundary() { return boundary_; }

private:
    // B_i^{-1}, B_i = sum_j (m_j / rho_j) (r_j - r_i) (x) grad_i W_ij over all neighbours (fixed
    // ones included), for every real particle; needs the cell list of this evaluation.
    void computeNormalisation()
    {
        const std::size_t nReal = particles_.realCount();
        normInv_.resize(nReal);
        const Real support2 = kernel_.support() * kernel_.support();
        const auto& sorted = cells_.sortedIndex();
        const long nCells = static_cast<long>(cells_.cellCount());
#pragma omp parallel for schedule(static)
        for (long c = 0; c < nCells; ++c)
        {
            std::array<std::size_t, CellList<Dim>::stencilSize()> near;
            int nNear = 0;
            cells_.forEachNeighbourCell(c, [&](std::size_t nc) { near[nNear++] = nc; });
            for (std::size_t k = cells_.cellStart(c); k < cells_.cellStart(c + 1); ++k)
            {
                const std::size_t i = sorted[k];
                if (i >= nReal) continue;
                Tensor<Dim> B = Tensor<Dim>::Zero();
                for (int n = 0; n < nNear; ++n)
                    for (std::size_t kj = cells_.cellStart(near[n]); kj < cells_.cellStart(near[n] + 1); ++kj)
                    {
                        const std::size_t j = sorted[kj];
                        const Vec<Dim> rij = domain_.separation(particles_.x[i], particles_.x[j]);
                        const Real r2 = rij.squaredNorm();
                        if (r2 >= support2 || r2 == 0.0) continue;
                        const Real r = std::sqrt(r2);
                        B.noalias() -= (particles_.m[j] / particles_.rho[j]) *
                                       (rij * kernel_.gradient(rij, r).transpose());
                    }
                normInv_[i] = terms::VelocityGradient::normalisationInverse<Dim>(B);
            }
        }
    }

    void updateStress()
    {
        const std::size_t n = particles_.realCount();
        stressRho2_.resize(n);
        if constexpr (hasArtificialStress) artificial_.resize(n);
#pragma omp parallel for schedule(static)
        for (std::size_t i = 0; i < n; ++i)
        {
            const Real rho = particles_.rho[i];
            const Real p = eos_.pressure(rho);
            particles_.p[i] = p;
            const Tensor<Dim> sigma = S_[i] - p * Tensor<Dim>::Identity();
            stressRho2_[i] = sigma / (rho * rho);
            if constexpr (hasArtificialStress)
                artificial_[i] =
                    terms_.template get<terms::SolidArtificialStress>().particleStress(sigma, rho);
        }
    }

    ParticleSet<Dim> particles_;
    std::vector<int> body_;
    Domain<Dim> domain_;
    Kernel kernel_;
    Eos eos_;
    Terms terms_;
    Boundary boundary_;
    CellList<Dim> cells_;
    std::vector<Tensor<Dim>> S_, stressRho2_, artificial_, normInv_;
    std::vector<SceneRates> rates_;
};

} // namespace sph
