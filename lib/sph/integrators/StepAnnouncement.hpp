// announceStep: an integrator tells its scene the step's dt before it moves the particles, for a
// scene whose particle motion depends on it (FluidScene: the transport velocity's offset
// dt/2 a_b). A scene without beginStep(dt) (the solid, the integrators' test oscillator) is left
// alone.
#pragma once

#include "sph/core/Types.hpp"

#include <type_traits>
#include <utility>

namespace sph::integrators
{

namespace detail
{
template <class S, class = void>
struct HasBeginStep : std::false_type {};
template <class S>
struct HasBeginStep<S, std::void_t<decltype(std::declval<S&>().beginStep(Real()))>>
    : std::true_type {};
} // namespace detail

template <class Scene>
void announceStep(Scene& scene, Real dt)
{
    if constexpr (detail::HasBeginStep<Scene>::value) scene.beginStep(dt);
}

} // namespace sph::integrators
