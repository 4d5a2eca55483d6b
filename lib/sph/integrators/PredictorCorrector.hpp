// PredictorCorrector: the explicit predictor-corrector scheme of the seed paper §4
// (Monaghan 1989), second order in time:
//   predictor   phi* = phi^n + dt/2 F(phi^n)
//   corrector   phi^{n+1/2} = phi^n + dt/2 F(phi*)
//   update      phi^{n+1} = 2 phi^{n+1/2} - phi^n  (= phi^n + dt F(phi*))
// for phi = (x, v, rho) of every integrated particle, and the deviatoric stress S of a scene that
// has one (hasStress: an elastic solid, with deviatoricStress(), rates()[i].dSdt and
// evolvesStress(i)). The scene refreshes ghosts, pressure and neighbours before each of the two
// force evaluations.
//
// The Scene keeps the integrators' contract (StepAnnouncement.hpp, checked at compile time).
//
// Usage (system/sphSchemes):  timeIntegration predictorCorrector;
#pragma once

#include "sph/core/MemoryUse.hpp"
#include "sph/core/Types.hpp"
#include "sph/integrators/RateFields.hpp"
#include "sph/integrators/SceneContract.hpp"
#include "sph/io/Checkpoint.hpp"

#include <type_traits>
#include <utility>
#include <vector>

namespace sph::integrators
{

template <int Dim>
class PredictorCorrector
{
public:
    static constexpr const char* name = "predictorCorrector";
    static constexpr int forceEvaluationsPerStep = 2;

    template <class Scene>
    void step(Scene& scene, Real time, Real dt)
    {
        static_assert(checkIntegrable<Scene>());
        scene.beginStep(dt);
        auto& ps = scene.particles();
        const std::size_t n = ps.realCount();
        x0_.assign(ps.x.begin(), ps.x.begin() + n);
        v0_.assign(ps.v.begin(), ps.v.begin() + n);
        rho0_.assign(ps.rho.begin(), ps.rho.begin() + n);
        if constexpr (Scene::hasStress)
        {
            const auto& S = scene.deviatoricStress();
            S0_.assign(S.begin(), S.begin() + n);
        }

        scene.computeRates(time);
        advance(scene, 0.5 * dt);
        scene.computeRates(time + 0.5 * dt);
        advance(scene, dt);
    }

    // With the transport velocity on, a step's first evaluation moves the density by the offset
    // dt/2 a_b of the previous step's last rates (FluidScene::updateTransportOffset): the
    // checkpoint carries that a_b, so a restarted run continues bit for bit. Nothing otherwise.
    template <class Scene>
    io::StateMap saveState(const Scene& scene) const
    {
        io::StateMap s;
        if constexpr (Scene::hasTransport)
            if (!scene.rates().empty() && scene.rates().size() == scene.particles().realCount())
                s["predictorCorrector.transport"] =
                    flattenRateField<Dim>(scene.rates(), [](auto& r) -> auto& { return r.transport; });
        return s;
    }

    template <class Scene>
    void restoreState(Scene& scene, const io::CheckpointState& c)
    {
        if constexpr (Scene::hasTransport)
        {
            if (!c.has("predictorCorrector.transport")) return;  // written without the term: a_b = 0
            const std::size_t n = scene.particles().realCount();
            auto& F = scene.mutableRates();
            F.assign(n, typename std::decay_t<decltype(F)>::value_type{});
            unflattenRateField<Dim>(c.get("predictorCorrector.transport", Dim * n), F,
                                    [](auto& r) -> auto& { return r.transport; });
        }
    }

    // The state at the start of the step, kept for the corrector.
    MemoryGroup memoryUse() const
    {
        MemoryGroup g{"integrator", {}};
        g.add("x0", x0_);
        g.add("v0", v0_);
        g.add("rho0", rho0_);
        g.add("S0", S0_);
        return g;
    }

private:
    // phi = phi^n + tau F(current state), for every integrated particle.
    template <class Scene>
    void advance(Scene& scene, Real tau)
    {
        auto& ps = scene.particles();
        const auto& rates = scene.rates();
        const std::size_t n = ps.realCount();
#pragma omp parallel for schedule(static) if (n > 1024)
        for (std::size_t i = 0; i < n; ++i)
        {
            if (scene.movesParticle(i))
            {
                // dx/dt of particle i's own state (SceneContract), read before v_i changes.
                ps.x[i] = x0_[i] + tau * scene.positionRate(i);
                scene.wrap(ps.x[i]);
                ps.v[i] = v0_[i] + tau * rates[i].dvdt;
            }
            else if (scene.slidesParticle(i))
            {
                ps.x[i] = x0_[i] + tau * ps.v[i];
                scene.wrap(ps.x[i]);
            }
            if (scene.evolvesDensity(i)) ps.rho[i] = rho0_[i] + tau * rates[i].drhodt;
            if constexpr (Scene::hasStress)
                if (scene.evolvesStress(i))
                    scene.deviatoricStress()[i] = S0_[i] + tau * rates[i].dSdt;
        }
    }

    std::vector<Vec<Dim>> x0_, v0_;
    std::vector<Real> rho0_;
    std::vector<Tensor<Dim>> S0_;
};

} // namespace sph::integrators
