// integratorNames<Integrator>(): the timeIntegration words a Model's integrator answers to: one
// scheme's name, or every scheme of an IntegratorChoice. integratorName(): them joined by '|',
// for the log. integrators::HasIntegratorState<I, Scene>: whether an integrator carries state
// between steps (saveState/restoreState, the leapfrog's rates) that checkpoints must hold.
#pragma once

#include <string>
#include <type_traits>
#include <utility>
#include <vector>

namespace sph
{

namespace detail
{
template <class I, class = void>
struct HasNames : std::false_type {};
template <class I>
struct HasNames<I, std::void_t<decltype(I::names())>> : std::true_type {};
} // namespace detail

template <class Integrator>
std::vector<std::string> integratorNames()
{
    if constexpr (detail::HasNames<Integrator>::value) return Integrator::names();
    else return {Integrator::name};
}

template <class Integrator>
std::string integratorName()
{
    std::string s;
    for (const auto& n : integratorNames<Integrator>()) s += (s.empty() ? "" : "|") + n;
    return s;
}

namespace integrators
{
template <class I, class Scene, class = void>
struct HasIntegratorState : std::false_type {};
template <class I, class Scene>
struct HasIntegratorState<I, Scene,
                          std::void_t<decltype(std::declval<const I&>().saveState(
                              std::declval<const Scene&>()))>> : std::true_type {};
} // namespace integrators

} // namespace sph
