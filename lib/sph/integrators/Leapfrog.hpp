// Leapfrog: kick-drift-kick leapfrog (velocity Verlet) with ONE force evaluation per step, the
// scheme of most production weakly-compressible SPH codes (Monaghan 2005, Rep. Prog. Phys. 68,
// 1703: leapfrog, with the velocity-dependent forces evaluated at a predicted velocity;
// DualSPHysics' Verlet and symplectic schemes are of the same family). For phi = (v, rho) with
// rates F and x with rate v (+ XSPH):
//   kick       phi^{n+1/2} = phi^n + dt/2 F^n
//   drift      x^{n+1}     = x^n + dt (v^{n+1/2} + xsph^n [+ dt/2 a_b^n, TransportVelocity])
//   predict    phi*        = phi^{n+1/2} + dt/2 F^n        (the rates' velocity and density)
//   evaluate   F^{n+1}     = F(x^{n+1}, phi*)
//   kick       phi^{n+1}   = phi^{n+1/2} + dt/2 F^{n+1}
// (Small sets run their loops on one thread: thread start-up would cost more than the work.)
// F^{n+1} is kept for the next step's first kick, so a step costs one evaluation where the
// predictor-corrector (seed §4) costs two. For position-dependent forces (pressure) it is the
// symplectic, time-reversible velocity Verlet, second order and stable for omega dt < 2 (the
// predictor-corrector is a midpoint rule, marginally unstable for undamped oscillations); the
// velocity-dependent terms (viscosity, artificial viscosity) see a first-order prediction.
//
// The scene's rates() after a step are F^{n+1}: a scene that reorders its particles reorders its
// rates with them (FluidScene::sortByCell). The first step, or one after a restart from a
// checkpoint without the rates, evaluates F^n first. saveState/restoreState put F^n in the
// checkpoint, so a restarted run is bit-identical to an uninterrupted one.
//
// Usage (system/sphSchemes):  timeIntegration leapfrog;
#pragma once

#include "sph/core/MemoryUse.hpp"
#include "sph/core/Types.hpp"
#include "sph/integrators/RateFields.hpp"
#include "sph/integrators/SceneContract.hpp"
#include "sph/io/Checkpoint.hpp"

#include <cstddef>
#include <string>
#include <vector>

namespace sph::integrators
{

template <int Dim>
class Leapfrog
{
public:
    static constexpr const char* name = "leapfrog";
    static constexpr int forceEvaluationsPerStep = 1;

    template <class Scene>
    void step(Scene& scene, Real time, Real dt)
    {
        static_assert(checkIntegrable<Scene>());
        scene.beginStep(dt);
        auto& ps = scene.particles();
        const std::size_t n = ps.realCount();
        if (!primed_ || scene.rates().size() != n) scene.computeRates(time);
        primed_ = true;
        const auto& F = scene.rates();
        const Real half = 0.5 * dt;

        vHalf_.resize(n);
        rhoHalf_.resize(n);
#pragma omp parallel for schedule(static) if (n > 1024)
        for (std::size_t i = 0; i < n; ++i)
        {
            vHalf_[i] = ps.v[i];
            rhoHalf_[i] = ps.rho[i];
            if (scene.movesParticle(i))
            {
                // positionRate = v^n (+ xsph^n), read before v_i changes; the drift takes
                // v^{n+1/2} (+ xsph^n).
                const Vec<Dim> positionRate = scene.positionRate(i);
                vHalf_[i] += half * F[i].dvdt;
                ps.x[i] += dt * (positionRate + half * F[i].dvdt);
                scene.wrap(ps.x[i]);
                ps.v[i] = vHalf_[i] + half * F[i].dvdt;
            }
            else if (scene.slidesParticle(i))
            {
                ps.x[i] += dt * ps.v[i];
                scene.wrap(ps.x[i]);
            }
            if (scene.evolvesDensity(i))
            {
                rhoHalf_[i] += half * F[i].drhodt;
                ps.rho[i] = rhoHalf_[i] + half * F[i].drhodt;
            }
        }

        scene.computeRates(time + dt);
        const auto& Fnew = scene.rates();
#pragma omp parallel for schedule(static) if (n > 1024)
        for (std::size_t i = 0; i < n; ++i)
        {
            if (scene.movesParticle(i)) ps.v[i] = vHalf_[i] + half * Fnew[i].dvdt;
            if (scene.evolvesDensity(i)) ps.rho[i] = rhoHalf_[i] + half * Fnew[i].drhodt;
        }
    }

    // F^n for the checkpoint: the next step's first kick uses it.
    template <class Scene>
    io::StateMap saveState(const Scene& scene) const
    {
        io::StateMap s;
        if (!primed_) return s;
        const auto& F = scene.rates();
        std::vector<double> d;
        d.reserve(F.size());
        for (const auto& r : F) d.push_back(r.drhodt);
        s["leapfrog.dvdt"] = flattenRateField<Dim>(F, [](auto& r) -> auto& { return r.dvdt; });
        s["leapfrog.drhodt"] = std::move(d);
        if constexpr (Scene::hasXsph)  // 0 while the term is off, as it sums none
            s["leapfrog.xsph"] =
                scene.xsphRates().empty()
                    ? std::vector<double>(Dim * F.size(), 0.0)
                    : flattenRateField<Dim>(scene.xsphRates(), [](auto& r) -> auto& { return r; });
        if constexpr (Scene::hasTransport)
            s["leapfrog.transport"] =
                flattenRateField<Dim>(F, [](auto& r) -> auto& { return r.transport; });
        return s;
    }

    // Takes F^n back from a checkpoint; one without it (written by the predictor-corrector, or
    // the blow-up's last good state) makes the next step evaluate F^n afresh.
    template <class Scene>
    void restoreState(Scene& scene, const io::CheckpointState& c)
    {
        primed_ = false;
        if (!c.has("leapfrog.dvdt")) return;
        const std::size_t n = scene.particles().realCount();
        const auto& d = c.get("leapfrog.drhodt", n);
        auto& F = scene.mutableRates();
        F.resize(n);
        unflattenRateField<Dim>(c.get("leapfrog.dvdt", Dim * n), F,
                                [](auto& r) -> auto& { return r.dvdt; });
        for (std::size_t i = 0; i < n; ++i) F[i].drhodt = d[i];
        if constexpr (Scene::hasXsph)
        {
            auto& xsph = scene.mutableXsphRates();
            xsph.resize(n);
            unflattenRateField<Dim>(c.get("leapfrog.xsph", Dim * n), xsph,
                                    [](auto& r) -> auto& { return r; });
        }
        if constexpr (Scene::hasTransport)
        {
            // A checkpoint written by a program without the transport velocity has no a_b^n: 0.
            if (c.has("leapfrog.transport"))
                unflattenRateField<Dim>(c.get("leapfrog.transport", Dim * n), F,
                                        [](auto& r) -> auto& { return r.transport; });
            else
                for (auto& r : F) r.transport.setZero();
        }
        primed_ = true;
    }

    MemoryGroup memoryUse() const
    {
        MemoryGroup g{"integrator", {}};
        g.add("vHalf", vHalf_);
        g.add("rhoHalf", rhoHalf_);
        return g;
    }

private:
    bool primed_ = false;
    std::vector<Vec<Dim>> vHalf_;
    std::vector<Real> rhoHalf_;
};

} // namespace sph::integrators
