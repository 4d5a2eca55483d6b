// checkModelSchemes: system/sphSchemes against a compiled Model. Each scheme word the case
// gives (kernel, wallModel, timeIntegration, viscosity) must be the one the program was built
// with, and an optional term the Model does not list must not be switched on.
#pragma once

#include "sph/boundary/WallChoice.hpp"
#include "sph/integrators/IntegratorNames.hpp"
#include "sph/scene/SchemeCheck.hpp"
#include "sph/terms/ArtificialStress.hpp"
#include "sph/terms/ArtificialViscosity.hpp"
#include "sph/terms/DensityDiffusion.hpp"
#include "sph/terms/MorrisViscosity.hpp"
#include "sph/terms/SolidArtificialStress.hpp"
#include "sph/terms/TransportVelocity.hpp"
#include "sph/terms/VelocityGradient.hpp"
#include "sph/terms/XsphCorrection.hpp"

namespace sph
{

// Every keyword any sphSuite application understands in system/sphSchemes; a key outside
// this list is a misspelling (reported with a suggestion).
inline const std::vector<std::string>& sphSchemesKeywords()
{
    static const std::vector<std::string> keys{
        "kernel",          "smoothingLengthRatio", "viscosity",        "wallModel",
        "timeIntegration", "artificialViscosity",  "artificialStress", "xsph",
        "reorderInterval", "densityBand",         "densityDiffusion",
        "ghostVelocity",   "noSlip",               "interfaceDensity",
        "velocityGradient", "transportVelocity"};
    return keys;
}

template <class Model>
void checkModelSchemes(const io::Dictionary& schemes, const std::string& program)
{
    schemes.allowKeys(sphSchemesKeywords());
    checkSchemeWord(schemes, program, "kernel", {Model::Kernel::name});
    checkSchemeWord(schemes, program, "wallModel",
                    boundary::wallModelNames<typename Model::Boundary>());
    checkSchemeWord(schemes, program, "timeIntegration", integratorNames<typename Model::Integrator>());
    if constexpr (Model::Terms::template has<terms::MorrisViscosity>())
        checkSchemeWord(schemes, program, "viscosity", {terms::MorrisViscosity::name});
    else
        checkTermAbsent(schemes, program, "viscosity");
    if constexpr (!Model::Terms::template has<terms::DensityDiffusion>())
        checkTermAbsent(schemes, program, "densityDiffusion");
    if constexpr (!Model::Terms::template has<terms::ArtificialViscosity>())
        checkTermAbsent(schemes, program, "artificialViscosity");
    if constexpr (!Model::Terms::template has<terms::ArtificialStress>() &&
                  !Model::Terms::template has<terms::SolidArtificialStress>())
        checkTermAbsent(schemes, program, "artificialStress");
    if constexpr (!Model::Terms::template has<terms::XsphCorrection>())
        checkTermAbsent(schemes, program, "xsph");
    if constexpr (!Model::Terms::template has<terms::TransportVelocity>())
        checkTermAbsent(schemes, program, "transportVelocity");
    if constexpr (!Model::Terms::template has<terms::VelocityGradient>())
        if (schemes.found("velocityGradient"))
            schemes.fatal("velocityGradient", program + " has no velocity gradient (it is not an "
                                                        "elastic-solid application); remove the entry");
}

} // namespace sph
