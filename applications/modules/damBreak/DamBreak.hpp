// runDamBreak<Model>: the whole of damBreakSPH once its Model is fixed: read the case, build the
// column and the tank's boundary particles, the terms (gravity as the body force), and run the
// time loop with .vtp/.pvd output, the fluid monitor and the dam-break monitor.
//
// Case files read: system/controlDict, system/sphSchemes (FluidRunSettings and each term's own
// entries), constant/transportProperties, constant/equationOfState, constant/damBreakProperties
// and constant/g (DamBreak).
#pragma once

#include "sph/functionObjects/DamBreakMonitor.hpp"
#include "sph/scene/Application.hpp"
#include "sph/scene/FluidScene.hpp"
#include "sph/setups/DamBreak.hpp"
#include "sph/setups/FluidRunSettings.hpp"

#include <cstdio>
#include <iostream>

namespace sph::setups
{

template <class Model>
int runDamBreak(int argc, char** argv, const std::string& program, const std::string& description)
{
    return runApplication(argc, argv, program, description, [&](const io::ArgList& args) {
        io::CaseFiles files(args.caseDir());
        const auto settings = FluidRunSettings::read<Model>(files, program, false, &args);
        const auto& fluid = settings.fluid;
        const auto& geometryDict = files.dict("constant/damBreakProperties");
        const Real dx = geometryDict.getPositive("dx");
        const Real h = settings.hOverDx * dx;
        const auto tank = DamBreakParameters::read(geometryDict, files.dict("constant/g"), h);
        const Real g = -tank.gravity[1];

        // Mach number against the fastest flow speed, the dam-break front's 2 sqrt(g H).
        const Real uRef = 2.0 * std::sqrt(g * tank.columnHeight);
        const Real mach = uRef / fluid.c0;
        if (mach >= 1.0)
            files.dict("constant/equationOfState")
                .fatal("c0", "c0 = " + str(fluid.c0) + " is below the front speed 2 sqrt(g H) = " +
                                 str(uRef) + ": the weakly-compressible model needs Mach <= 0.1");
        if (fluid.p0 != 0.0)
            files.dict("constant/equationOfState")
                .fatal("p0", "a free surface needs p0 = 0 (a background pressure would push the "
                             "surface particles apart)");

        const auto eos = fluid.tait();
        const typename Model::Kernel kernel(h);
        terms::TermContext<2> ctx;
        ctx.h = h;
        ctx.dx = dx;
        ctx.rho0 = fluid.rho0;
        ctx.nu = fluid.nu;
        ctx.c0 = fluid.c0;
        ctx.bodyForce = tank.gravity;
        ctx.kernelAtSpacing = kernel.value(dx);
        ctx.schemes = settings.schemes;

        FluidScene<Model> scene(tank.particles(eos), tank.domain(), kernel, eos,
                                Model::Terms::fromCase(ctx), tank.walls());
        scene.sortByCell();
        std::size_t nFluid = 0;
        for (int t : scene.particles().type) nFluid += t == static_cast<int>(ParticleType::Fluid);

        TimeStepLimits limits{h, fluid.c0, fluid.nu, g};
        std::printf("Model   : kernel %s, terms (%s), walls %s, integrator %s\n",
                    Model::Kernel::name, Model::Terms::names().c_str(), Model::Boundary::name,
                    integratorName<typename Model::Integrator>().c_str());
        std::printf("Tank    : column %g x %g m in a tank %g x %g m, dx %g m, h = %g dx; "
                    "%zu fluid + %zu boundary particles (%d wall layers)\n",
                    tank.columnWidth, tank.columnHeight, tank.tankLength, tank.tankHeight, dx,
                    settings.hOverDx, nFluid, scene.particles().realCount() - nFluid,
                    tank.wallLayers);
        std::printf("Flow    : front speed scale 2 sqrt(g H) = %g m/s, Mach %g; T = t sqrt(2 g / a), "
                    "a = %g m\n",
                    uRef, mach, tank.columnWidth);
        std::printf("deltaT  : acoustic %g s, viscous %g s, gravity %g s; safety factor %g\n",
                    limits.acoustic(uRef), limits.viscous(), limits.force(),
                    settings.control.safetyFactor);
        if (mach > 0.1)
            std::printf("Warning : Mach %g > 0.1: raise c0 in constant/equationOfState\n", mach);

        functionObjects::DamBreakMonitor damBreak(files.dir(), tank.columnWidth, dx, g,
                                                  settings.resumeAfter());
        const auto crossed = [&](const Vec<2>& x) { return scene.boundary().crossed(x); };
        if (!settings.start) damBreak.write(scene.particles(), 0.0, crossed);
        runFluidScene<Model>(scene, settings, files, limits,
                             [&](Real t) { damBreak.write(scene.particles(), t, crossed); });
    });
}

} // namespace sph::setups
