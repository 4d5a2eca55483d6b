// IntegratorChoice<Schemes...>: a Model's time integrators, one chosen per case by
// 'timeIntegration <name>;' in system/sphSchemes (the first is the default). All listed schemes
// are compiled in; the choice costs one dispatch per step, not per particle.
//
//   using Integrator = IntegratorChoice<PredictorCorrector<2>, Leapfrog<2>>;
#pragma once

#include "sph/core/FatalError.hpp"
#include "sph/core/MemoryUse.hpp"
#include "sph/integrators/IntegratorNames.hpp"
#include "sph/io/Checkpoint.hpp"

#include <string>
#include <type_traits>
#include <utility>
#include <variant>
#include <vector>

namespace sph::integrators
{

template <class... Schemes>
class IntegratorChoice
{
public:
    static std::vector<std::string> names() { return {Schemes::name...}; }

    // Select by the name of system/sphSchemes' timeIntegration (checked by checkModelSchemes).
    void select(const std::string& scheme)
    {
        if (!trySelect<Schemes...>(scheme))
            throw FatalError("timeIntegration: no scheme '" + scheme + "' in this program");
    }

    int forceEvaluationsPerStep() const
    {
        return std::visit([](const auto& s) { return std::decay_t<decltype(s)>::forceEvaluationsPerStep; },
                          scheme_);
    }

    template <class Scene>
    void step(Scene& scene, Real time, Real dt)
    {
        std::visit([&](auto& s) { s.step(scene, time, dt); }, scheme_);
    }

    MemoryGroup memoryUse() const
    {
        return std::visit([](const auto& s) { return s.memoryUse(); }, scheme_);
    }

    template <class Scene>
    io::StateMap saveState(const Scene& scene) const
    {
        return std::visit(
            [&](const auto& s) {
                if constexpr (HasIntegratorState<std::decay_t<decltype(s)>, Scene>::value)
                    return s.saveState(scene);
                else return io::StateMap{};
            },
            scheme_);
    }

    template <class Scene>
    void restoreState(Scene& scene, const io::CheckpointState& c)
    {
        std::visit(
            [&](auto& s) {
                if constexpr (HasIntegratorState<std::decay_t<decltype(s)>, Scene>::value)
                    s.restoreState(scene, c);
            },
            scheme_);
    }

private:
    template <class First, class... Rest>
    bool trySelect(const std::string& scheme)
    {
        if (scheme == First::name)
        {
            scheme_.template emplace<First>();
            return true;
        }
        if constexpr (sizeof...(Rest) > 0) return trySelect<Rest...>(scheme);
        else return false;
    }

    std::variant<Schemes...> scheme_;
};

} // namespace sph::integrators
