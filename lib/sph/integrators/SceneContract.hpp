// The contract between an integrator and the scene it steps, checked at compile time
// (checkIntegrable, at the top of every integrator's step): what the scene must provide, with a
// message naming what is missing. Scene<Model, Material> keeps it; the integrators' unit tests'
// oscillator keeps it too.
//   static constexpr bool hasXsph, hasTransport, hasStress;   // what moves and what integrates
//   particles(), rates() (dvdt, drhodt [, transport, dSdt]), mutableRates()
//   xsphRates(), mutableXsphRates()   where hasXsph: the XSPH correction a particle (empty
//                               while the term is off)
//   computeRates(time)          the rates at the current state
//   positionRate(i)             dx/dt: v, + the XSPH correction, + the transport offset; of
//                               particle i's own v and rates only (the integrators read it
//                               just before they change v_i, and store no copy)
//   movesParticle(i)            integrate x and v of particle i
//   slidesParticle(i)           carry a boundary particle along at its own velocity (the sliding
//                               Couette plate), else leave it where it is
//   evolvesDensity(i)           integrate rho of particle i
//   beginStep(dt)               told each step's dt before the particles move (the transport
//                               velocity's offset dt/2 a_b)
//   wrap(x)                     periodic wrap of a position
//   deviatoricStress(), evolvesStress(i)   where hasStress (an elastic solid)
#pragma once

#include "sph/core/Types.hpp"

#include <cstddef>
#include <type_traits>
#include <utility>

namespace sph::integrators
{

namespace detail
{
#define SPH_SCENE_MEMBER(Trait, expr)                                                              \
    template <class S, class = void>                                                               \
    struct Trait : std::false_type {};                                                             \
    template <class S>                                                                             \
    struct Trait<S, std::void_t<decltype(expr)>> : std::true_type {};
SPH_SCENE_MEMBER(HasFlags, (S::hasXsph, S::hasTransport, S::hasStress))
SPH_SCENE_MEMBER(HasParticles, std::declval<S&>().particles().realCount())
SPH_SCENE_MEMBER(HasRates, std::declval<const S&>().rates()[0].dvdt)
SPH_SCENE_MEMBER(HasComputeRates, std::declval<S&>().computeRates(Real()))
SPH_SCENE_MEMBER(HasPositionRate, std::declval<const S&>().positionRate(std::size_t()))
SPH_SCENE_MEMBER(HasMoves, bool(std::declval<const S&>().movesParticle(std::size_t())))
SPH_SCENE_MEMBER(HasSlides, bool(std::declval<const S&>().slidesParticle(std::size_t())))
SPH_SCENE_MEMBER(HasEvolvesDensity, bool(std::declval<const S&>().evolvesDensity(std::size_t())))
SPH_SCENE_MEMBER(HasBeginStep, std::declval<S&>().beginStep(Real()))
SPH_SCENE_MEMBER(HasStress, std::declval<S&>().deviatoricStress()[0])
SPH_SCENE_MEMBER(HasEvolvesStress, bool(std::declval<const S&>().evolvesStress(std::size_t())))
#undef SPH_SCENE_MEMBER
} // namespace detail

template <class Scene>
constexpr bool checkIntegrable()
{
    using namespace detail;
    static_assert(HasFlags<Scene>::value,
                  "an integrated scene declares static constexpr bool hasXsph, hasTransport, hasStress");
    static_assert(HasParticles<Scene>::value, "an integrated scene provides particles()");
    static_assert(HasRates<Scene>::value, "an integrated scene provides rates() with dvdt, drhodt");
    static_assert(HasComputeRates<Scene>::value, "an integrated scene provides computeRates(time)");
    static_assert(HasPositionRate<Scene>::value, "an integrated scene provides positionRate(i)");
    static_assert(HasMoves<Scene>::value, "an integrated scene provides movesParticle(i)");
    static_assert(HasSlides<Scene>::value, "an integrated scene provides slidesParticle(i)");
    static_assert(HasEvolvesDensity<Scene>::value, "an integrated scene provides evolvesDensity(i)");
    static_assert(HasBeginStep<Scene>::value, "an integrated scene provides beginStep(dt)");
    if constexpr (HasFlags<Scene>::value)
        static_assert(!Scene::hasStress || (HasStress<Scene>::value && HasEvolvesStress<Scene>::value),
                      "a scene with hasStress provides deviatoricStress() and evolvesStress(i)");
    return true;
}

} // namespace sph::integrators
