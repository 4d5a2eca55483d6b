// ElasticSolid<Model>: the material of an elastic-solid scene (seed paper §2.2, §3). Its state
// besides x, v, rho: the deviatoric stress S (integrated like x, v, rho by the integrators,
// evolved by HookeJaumannRate's dS/dt), and the body each particle belongs to (ring 0 or 1),
// which only the monitors use: the physics treats all particles as one continuum. Both go into
// checkpoints (saveState/restoreState) in the particle order of the moment.
//
// Before each evaluation, per particle: p from rho (eq. 12), sigma = -p I + S (eq. 10),
// sigma / rho^2 (the factor of eq. 9) and, if the Model lists SolidArtificialStress, R_i in
// principal axes (eq. 20). With 'velocityGradient kernelCorrected' a first neighbour pass gives
// every particle's kernel normalisation B_i^{-1}, which the corrected momentum equation needs
// for both particles of a pair (VelocityGradient, SolidMomentum).
#pragma once

#include "sph/core/MemoryUse.hpp"
#include "sph/io/Checkpoint.hpp"
#include "sph/materials/WeaklyCompressibleFluid.hpp"
#include "sph/neighbour/PairLoop.hpp"
#include "sph/particles/ParticleSet.hpp"
#include "sph/terms/SolidArtificialStress.hpp"
#include "sph/terms/SolidFieldView.hpp"
#include "sph/terms/VelocityGradient.hpp"

#include <cmath>
#include <vector>

namespace sph::materials
{

template <class Model>
class ElasticSolid
{
public:
    static constexpr int Dim = Model::dim;
    using Eos = typename Model::Eos;
    using Terms = typename Model::Terms;
    using FieldView = terms::SolidFieldView<Dim>;
    static constexpr int cellReach = 2;
    static constexpr bool hasStress = true;  // S, integrated with x, v, rho
    static constexpr const char* name = "elasticSolid";
    static constexpr bool hasArtificialStress =
        Terms::template has<terms::SolidArtificialStress>();

    ElasticSolid(const Eos& eos, std::size_t nParticles, std::vector<int> body)
        : eos_(eos), body_(std::move(body))
    {
        S_.assign(nParticles, Tensor<Dim>::Zero());
    }

    void updateState(ParticleSet<Dim>& ps, const Terms& terms)
    {
        const std::size_t n = ps.realCount();
        haloS_.clear();
        stressRho2_.resize(n);
        if constexpr (hasArtificialStress) artificial_.resize(n);
        correctsMomentum_ = correctsMomentum(terms);
#pragma omp parallel for schedule(static)
        for (std::size_t i = 0; i < n; ++i)
        {
            const Real rho = ps.rho[i];
            const Real p = eos_.pressure(rho);
            ps.p[i] = p;
            const Tensor<Dim> sigma = S_[i] - p * Tensor<Dim>::Identity();
            stressRho2_[i] = sigma / (rho * rho);
            if constexpr (hasArtificialStress)
                artificial_[i] =
                    terms.template get<terms::SolidArtificialStress>().particleStress(sigma, rho);
        }
    }

    FieldView fieldView(const ParticleSet<Dim>& ps) const
    {
        return FieldView(ps, haloS_.empty() ? S_.data() : haloS_.data(), stressRho2_.data(),
                         hasArtificialStress ? artificial_.data() : nullptr);
    }

    // B_i^{-1}, B_i = sum_j (m_j / rho_j) (r_j - r_i) (x) grad_i W_ij over all neighbours (fixed
    // ones included), for every real particle, when the momentum equation uses it.
    template <class Cells, class Kernel>
    void beforePairs(const ParticleSet<Dim>& ps, const Cells& cells, const Domain<Dim>& domain,
                     const Kernel& kernel, FieldView& f)
    {
        if (!correctsMomentum_) return;
        normInv_.resize(ps.realCount());
        const Real support2 = kernel.support() * kernel.support();
        forEachNeighbourhood(cells, ps.realCount(), [&](std::size_t i, const auto& near) {
            const Tensor<Dim> B = near.sumWithin(
                ps.x.data(), domain, ps.x[i], support2, Tensor<Dim>(Tensor<Dim>::Zero()),
                [&](Tensor<Dim>& sum, std::size_t j, const Vec<Dim>& rij, Real r2)
                    SPH_LAMBDA_INLINE {
                        const Vec<Dim> gradW = kernel.gradient(rij, std::sqrt(r2));
                        sum.noalias() -= (ps.m[j] / ps.rho[j]) * (rij * gradW.transpose());
                    });
            normInv_[i] = terms::VelocityGradient::normalisationInverse<Dim>(B);
        });
        f.normInv = normInv_.data();
    }

    // Every solid particle moves, and every particle (the clamp's too) evolves its density and
    // stress, so each needs all pair sums.
    bool moves(const ParticleSet<Dim>& ps, std::size_t i) const
    {
        return ps.type[i] == static_cast<int>(ParticleType::Solid);
    }
    bool evolvesDensity(const ParticleSet<Dim>&, std::size_t) const { return true; }
    bool evolvesStress(std::size_t) const { return true; }
    PairSums pairSums(const ParticleSet<Dim>&, std::size_t) const { return PairSums::All; }

    // The stress and body labels move with their particles when the scene re-sorts.
    void permute(const std::vector<std::size_t>& order)
    {
        ParticleSet<Dim>::permuteField(S_, order);
        ParticleSet<Dim>::permuteField(body_, order);
    }

    // Domain decomposition (parallel/ParticleDistribution.hpp, Scene's hooks).
    // What travels with a particle when it migrates or the set is re-sorted: S and the body.
    struct CarriedState
    {
        Tensor<Dim> S;
        double body;
    };
    std::vector<CarriedState> carriedState() const
    {
        std::vector<CarriedState> out(S_.size());
        for (std::size_t i = 0; i < S_.size(); ++i) out[i] = {S_[i], double(body_[i])};
        return out;
    }
    void takeCarriedState(const std::vector<CarriedState>& state)
    {
        S_.resize(state.size());
        body_.resize(state.size());
        for (std::size_t i = 0; i < state.size(); ++i)
            S_[i] = state[i].S, body_[i] = static_cast<int>(state[i].body);
    }
    // What the halo brings besides the ParticleSet's fields: S, sent alongside the own
    // particles' (haloState(), filled by exchangeHalo); then afterHalo makes sigma / rho^2 and R
    // of the halo's particles from their rho and S as their owners do (the same operations on
    // the same values: the same bits), and completeHalo, after the normalisation pass over the
    // own particles, brings the halo's B^{-1} from their owners (a second exchange: B_j needs
    // j's whole neighbourhood).
    std::vector<Tensor<Dim>>& haloState()
    {
        haloS_ = S_;
        return haloS_;
    }
    void afterHalo(const ParticleSet<Dim>& ps, const Terms& terms)
    {
        const std::size_t n = ps.realCount(), all = ps.size();
        stressRho2_.resize(all);
        if constexpr (hasArtificialStress) artificial_.resize(all);
        for (std::size_t i = n; i < all; ++i)
        {
            const Real rho = ps.rho[i];
            const Tensor<Dim> sigma = haloS_[i] - eos_.pressure(rho) * Tensor<Dim>::Identity();
            stressRho2_[i] = sigma / (rho * rho);
            if constexpr (hasArtificialStress)
                artificial_[i] =
                    terms.template get<terms::SolidArtificialStress>().particleStress(sigma, rho);
        }
    }
    template <class Distribution>
    void completeHalo(const Distribution& distribution, FieldView& f)
    {
        if (!f.normInv) return;
        distribution.exchangeHaloValues(normInv_);
        f.normInv = normInv_.data();
    }

    void addMemoryUse(MemoryUse& use) const
    {
        MemoryGroup solid{"solid", {}};
        solid.add("body", body_);
        solid.add("S", S_);
        solid.add("stressOverRho2", stressRho2_);
        solid.add("artificialStress", artificial_);
        solid.add("normalisation", normInv_);
        use.insert(use.begin() + 1, solid);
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
    // After the particles were restored (n of them): their S and body labels.
    void restoreState(const io::CheckpointState& c, std::size_t n)
    {
        const auto& S = c.get("deviatoricStress", n * Dim * Dim);
        const auto& body = c.get("body", n);
        S_.resize(n);
        for (std::size_t i = 0; i < n; ++i)
            for (int a = 0; a < Dim; ++a)
                for (int b = 0; b < Dim; ++b) S_[i](a, b) = S[(i * Dim + a) * Dim + b];
        body_.assign(body.begin(), body.end());
    }

    // Whether the momentum equation uses the kernel normalisation (velocityGradient kernelCorrected).
    static bool correctsMomentum(const Terms& terms)
    {
        if constexpr (Terms::template has<terms::VelocityGradient>())
            return terms.template get<terms::VelocityGradient>().correctsMomentum();
        else
            return false;
    }

    // The full stress sigma = -p I + S (eq. 10) of particle i, with p from its current rho.
    Tensor<Dim> stress(Real rho, std::size_t i) const
    {
        return S_[i] - eos_.pressure(rho) * Tensor<Dim>::Identity();
    }
    // S:S including the implied out-of-plane S_zz = -(S_xx + S_yy) in 2D (plane strain).
    Real deviatoricSquared(std::size_t i) const
    {
        Real s2 = S_[i].squaredNorm();
        if constexpr (Dim == 2) s2 += S_[i].trace() * S_[i].trace();
        return s2;
    }
    std::vector<Tensor<Dim>>& deviatoricStress() { return S_; }
    const std::vector<Tensor<Dim>>& deviatoricStress() const { return S_; }
    const std::vector<Tensor<Dim>>& normalisationInverse() const { return normInv_; }
    const std::vector<int>& body() const { return body_; }
    const Eos& eos() const { return eos_; }

private:
    Eos eos_;
    std::vector<int> body_;
    std::vector<Tensor<Dim>> S_, stressRho2_, artificial_, normInv_;
    std::vector<Tensor<Dim>> haloS_;  // decomposed: S of the own particles and the halo's
    bool correctsMomentum_ = false;
};

} // namespace sph::materials
