// checkModelSchemes: system/sphSchemes against a compiled Model. Each entry must be one the
// Model's scene, walls or terms read (a fold over the term list: a new term brings its own
// keywords), and each scheme word the case gives (kernel, wallModel, timeIntegration, viscosity)
// must be the one the program was built with.
#pragma once

#include "sph/boundary/WallChoice.hpp"
#include "sph/integrators/IntegratorNames.hpp"
#include "sph/scene/SchemeCheck.hpp"
#include "sph/terms/MorrisViscosity.hpp"

#include <algorithm>
#include <string>
#include <type_traits>
#include <vector>

namespace sph
{

namespace detail
{
template <class M, class = void>
struct HasModelKeywords : std::false_type {};
template <class M>
struct HasModelKeywords<M, std::void_t<decltype(M::keywords())>> : std::true_type {};
} // namespace detail

// The entries of system/sphSchemes a program built from Model reads: the scene's own (kernel,
// wall treatment, time integration, re-sorting, the blow-up guard's density band), its walls',
// each listed term's (their keywords()) and the Model's own, where it declares keywords() (a
// choice its application makes, e.g. oscillatingPlateSPH's solidFormulation). Nothing else is
// accepted.
template <class Model>
std::vector<std::string> modelSchemesKeywords()
{
    std::vector<std::string> keys{"kernel",          "smoothingLengthRatio", "wallModel",
                                  "timeIntegration", "reorderInterval",      "densityBand"};
    for (const auto& k : Model::Boundary::keywords()) keys.push_back(k);
    if constexpr (detail::HasModelKeywords<Model>::value)
        for (const auto& k : Model::keywords()) keys.push_back(k);
    for (const auto& k : Model::Terms::keywords())
        if (std::find(keys.begin(), keys.end(), k) == keys.end()) keys.push_back(k);
    return keys;
}

template <class Model>
void checkModelSchemes(const io::Dictionary& schemes, const std::string& program)
{
    const auto keys = modelSchemesKeywords<Model>();
    for (const auto& key : schemes.keys())
    {
        if (std::find(keys.begin(), keys.end(), key) != keys.end()) continue;
        // A near miss of a valid keyword is a misspelling; anything else belongs to a term (or
        // walls) this program was not built with.
        std::string closest;
        int best = 3;
        for (const auto& k : keys)
            if (const int d = io::editDistance(key, k); d < best) best = d, closest = k;
        if (!closest.empty())
            schemes.fatal(key, "unknown keyword '" + key + "' in system/sphSchemes; did you mean '" +
                                   closest + "'?");
        std::string valid;
        for (const auto& k : keys) valid += (valid.empty() ? "" : " ") + k;
        schemes.fatal(key, program + " was compiled without " + key + " (no term of its model (" +
                               Model::Terms::names() + ") nor its walls read it); remove the entry "
                               "or use an application whose model has it. Valid: (" + valid + ")");
    }
    checkSchemeWord(schemes, program, "kernel", {Model::Kernel::name});
    checkSchemeWord(schemes, program, "wallModel",
                    boundary::wallModelNames<typename Model::Boundary>());
    checkSchemeWord(schemes, program, "timeIntegration", integratorNames<typename Model::Integrator>());
    if constexpr (Model::Terms::template has<terms::MorrisViscosity>())
        checkSchemeWord(schemes, program, "viscosity", {terms::MorrisViscosity::name});
}

} // namespace sph
