// announceStep: an integrator tells its scene the step's dt before it moves the particles, for a
// scene whose particle motion depends on it (FluidScene: the transport velocity's offset
// dt/2 a_b). A scene without beginStep(dt) (the solid, the integrators' test oscillator) is left
// alone.
// slidesRigidly: whether a particle the scene does not integrate (a boundary particle) is carried
// along at its own, prescribed velocity: the particles of a sliding wall (FluidScene with
// moving walls, the Couette plate). Scenes without slidesParticle(i) have none.
#pragma once

#include "sph/core/Types.hpp"

#include <cstddef>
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
template <class S, class = void>
struct HasSlidingWalls : std::false_type {};
template <class S>
struct HasSlidingWalls<S, std::void_t<decltype(std::declval<const S&>().slidesParticle(std::size_t()))>>
    : std::true_type {};
} // namespace detail

template <class Scene>
void announceStep(Scene& scene, Real dt)
{
    if constexpr (detail::HasBeginStep<Scene>::value) scene.beginStep(dt);
}

template <class Scene>
bool slidesRigidly(const Scene& scene, std::size_t i)
{
    if constexpr (detail::HasSlidingWalls<Scene>::value) return scene.slidesParticle(i);
    else return false;
}

} // namespace sph::integrators
