// WallChoice<Walls...>: a Model's wall treatments, one chosen per case by 'wallModel <name>;' in
// system/sphSchemes (the first is the default when a checkpoint or tool asks for none). Unlike
// IntegratorChoice, which dispatches once a step, the walls decide the scene's particle set
// (ghosts rebuilt every evaluation, or fixed boundary particles laid once), so each treatment
// is compiled as its own scene, WithWalls<Model, W>, and the application picks one at start-up:
// the time loop of either runs with no dispatch at all.
//
//   using Boundary = WallChoice<GhostWalls<2>, BoundaryParticles<2>>;   // in the Model
//   withChosenWalls<Model>(schemes.getWord("wallModel", ...), [&](auto model) {
//       using M = typename decltype(model)::type;  ... FluidScene<M> ... });
#pragma once

#include "sph/core/FatalError.hpp"

#include <string>
#include <type_traits>
#include <vector>

namespace sph::boundary
{

template <class... Walls>
struct WallChoice
{
    static std::vector<std::string> names() { return {Walls::name...}; }
    // The entries any of the treatments reads (the one chosen checks they fit it).
    static std::vector<std::string> keywords()
    {
        std::vector<std::string> all;
        const auto append = [&all](const std::vector<std::string>& keys) {
            all.insert(all.end(), keys.begin(), keys.end());
        };
        (append(Walls::keywords()), ...);
        return all;
    }
};

// The Model with its Boundary fixed to one wall treatment.
template <class Model, class Walls>
struct WithWalls : Model
{
    using Boundary = Walls;
};

template <class T>
struct TypeTag
{
    using type = T;
};

template <class B>
struct IsWallChoice : std::false_type {};
template <class... Walls>
struct IsWallChoice<WallChoice<Walls...>> : std::true_type {};

// The wallModel words a Model's program accepts.
template <class Boundary>
std::vector<std::string> wallModelNames()
{
    if constexpr (IsWallChoice<Boundary>::value) return Boundary::names();
    else return {Boundary::name};
}

namespace detail
{
template <class Model, class F>
void callWithWalls(const std::string& name, F&, WallChoice<>*)
{
    throw FatalError("wallModel: no wall treatment '" + name + "' in this program");
}
template <class Model, class F, class First, class... Rest>
void callWithWalls(const std::string& name, F& f, WallChoice<First, Rest...>*)
{
    if (name == First::name) f(TypeTag<WithWalls<Model, First>>{});
    else callWithWalls<Model>(name, f, static_cast<WallChoice<Rest...>*>(nullptr));
}
} // namespace detail

// Call f(TypeTag<M>{}) with M the Model whose walls are the treatment 'name' (checked against
// wallModelNames by checkModelSchemes before); a Model with one wall treatment is passed as is.
template <class Model, class F>
void withChosenWalls(const std::string& name, F&& f)
{
    using B = typename Model::Boundary;
    if constexpr (IsWallChoice<B>::value)
        detail::callWithWalls<Model>(name, f, static_cast<B*>(nullptr));
    else
    {
        if (name != B::name) throw FatalError("wallModel: no wall treatment '" + name + "' in this program");
        f(TypeTag<Model>{});
    }
}

} // namespace sph::boundary
