// SceneSetUp: what the set-up stage of every application module (applications/modules) does the
// same way, written once: the context a fluid's terms build themselves from, the Mach-number
// check of a weakly-compressible fluid and its warning, and the log's "Model" line.
#pragma once

#include "sph/core/Format.hpp"
#include "sph/integrators/IntegratorNames.hpp"
#include "sph/io/Dictionary.hpp"
#include "sph/setups/FluidRunSettings.hpp"
#include "sph/terms/TermContext.hpp"

#include <cstdio>
#include <string>

namespace sph::setups
{

// The context a fluid's terms build themselves from: smoothing length h, initial spacing dx, the
// fluid's properties, the body force (gravity, a driving force, or 0) and system/sphSchemes.
// 'kernelAtSpacing' W(dx, h) is what the artificial stress divides by; a scene whose Model lists
// no artificial stress may leave it 0. The dimension is the body force's.
template <int Dim>
terms::TermContext<Dim> fluidTermContext(const FluidRunSettings& settings, Real h, Real dx,
                                         const Vec<Dim>& bodyForce, Real kernelAtSpacing)
{
    terms::TermContext<Dim> c;
    c.h = h;
    c.dx = dx;
    c.rho0 = settings.fluid.rho0;
    c.nu = settings.fluid.nu;
    c.c0 = settings.fluid.c0;
    c.bodyForce = bodyForce;
    c.kernelAtSpacing = kernelAtSpacing;
    c.schemes = settings.schemes;
    return c;
}

// The Mach number uRef / c0 of the fastest expected flow; at or above 1 the case is refused,
// naming c0 in constant/equationOfState ('eosDict'). 'speed' says which speed uRef is, e.g.
// "the front speed 2 sqrt(g H) = 2.1".
inline Real checkedMach(const io::Dictionary& eosDict, Real c0, Real uRef, const std::string& speed)
{
    const Real mach = uRef / c0;
    if (mach >= 1.0)
        eosDict.fatal("c0", "c0 = " + str(c0) + " is below " + speed +
                                ": the weakly-compressible model needs Mach <= 0.1");
    return mach;
}

// The log's warning above the weakly-compressible design rule Mach 0.1 (not for Mach 0.1 itself,
// c0 = 10 U_ref, up to round-off).
inline void warnIfMachAbove01(Real mach)
{
    if (mach > 0.1 * (1 + 1e-9))
        std::printf("Warning : Mach %g > 0.1: density varies by more than about 1%%; "
                    "raise c0 in constant/equationOfState\n",
                    mach);
}

// The log's first line of a scene: what the program was compiled with.
template <class Model>
void logModel()
{
    std::printf("Model   : kernel %s, terms (%s), walls %s, integrator %s\n", Model::Kernel::name,
                Model::Terms::names().c_str(), Model::Boundary::name,
                integratorName<typename Model::Integrator>().c_str());
}

} // namespace sph::setups
