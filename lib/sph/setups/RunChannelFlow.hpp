// runChannelFlow<Model>: the whole of couetteSPH and poiseuilleSPH once their Model is fixed:
// read the case, build the lattice, walls and terms, and run the time loop with output.
//
// Case files read: system/controlDict (RunControl), system/sphSchemes (ModelCheck,
// smoothingLengthRatio, reorderInterval, densityBand), constant/transportProperties and
// constant/equationOfState (FluidProperties), constant/channelProperties (ChannelFlow).
#pragma once

#include "sph/core/Format.hpp"
#include "sph/io/CaseFiles.hpp"
#include "sph/scene/Application.hpp"
#include "sph/scene/FluidScene.hpp"
#include "sph/scene/ModelCheck.hpp"
#include "sph/setups/ChannelFlow.hpp"
#include "sph/setups/FluidRunSettings.hpp"

#include <cstdio>
#include <iostream>

namespace sph::setups
{

template <class Model>
int runChannelFlow(int argc, char** argv, const std::string& program, ChannelDrive drive,
                   const std::string& description)
{
    return runApplication(argc, argv, program, description, [&](const io::ArgList& args) {
        io::CaseFiles files(args.caseDir());
        const auto settings = FluidRunSettings::read<Model>(files, program, false, &args);
        const auto& control = settings.control;
        const auto& schemes = *settings.schemes;
        const Real hOverDx = settings.hOverDx;
        using Ghosts = boundary::GhostWalls<2>;
        const bool noSlipGhosts = schemes.found("ghostVelocity") &&
                                  schemes.getWord("ghostVelocity", {"kinematic", "noSlip"}) == "noSlip";
        const auto& fluid = settings.fluid;
        const auto channel =
            ChannelParameters::read(files.dict("constant/channelProperties"), drive, hOverDx);
        const Real h = hOverDx * channel.dx;

        // Expected largest speed, for the Mach-number check and the log.
        const Real L = channel.width;
        const Real uRef = drive == ChannelDrive::MovingPlate
                              ? channel.wallVelocity.norm()
                              : channel.bodyForce.norm() * L * L / (8.0 * fluid.nu);
        const Real mach = uRef / fluid.c0;
        const auto& eosDict = files.dict("constant/equationOfState");
        if (mach >= 1.0)
            eosDict.fatal("c0", "c0 = " + str(fluid.c0) + " is below the flow speed " +
                                    str(uRef) + " (Mach " + str(mach) +
                                    "): the weakly-compressible model needs Mach <= 0.1");

        terms::TermContext<2> ctx;
        ctx.h = h;
        ctx.dx = channel.dx;
        ctx.rho0 = fluid.rho0;
        ctx.nu = fluid.nu;
        ctx.c0 = fluid.c0;
        ctx.bodyForce = channel.bodyForce;
        ctx.schemes = &schemes;

        FluidScene<Model> scene(channel.particles(fluid.rho0), channel.domain(),
                                typename Model::Kernel(h), fluid.tait(),
                                Model::Terms::fromCase(ctx),
                                channel.walls(noSlipGhosts ? Ghosts::GhostVelocity::NoSlip
                                                           : Ghosts::GhostVelocity::Kinematic));
        scene.sortByCell();

        TimeStepLimits limits{h, fluid.c0, fluid.nu, channel.bodyForce.norm()};
        std::printf("Model   : kernel %s, terms (%s), walls %s, integrator %s\n",
                    Model::Kernel::name, Model::Terms::names().c_str(), Model::Boundary::name,
                    integratorName<typename Model::Integrator>().c_str());
        std::printf("Channel : width %g m, length %g m, dx %g m (%d x %d = %zu particles), "
                    "h = %g dx\n",
                    channel.width, channel.length, channel.dx, channel.layersAlong,
                    channel.layersAcross, scene.particles().realCount(), hOverDx);
        std::printf("Flow    : U_ref %g m/s, Re = U_ref width / nu = %g, Mach = U_ref / c0 = %g\n",
                    uRef, uRef * L / fluid.nu, mach);
        std::printf("deltaT  : acoustic %g s, viscous %g s, body force %g s; safety factor %g\n",
                    limits.acoustic(uRef), limits.viscous(), limits.force(),
                    control.safetyFactor);
        if (mach > 0.1)
            std::printf("Warning : Mach %g > 0.1: density varies by more than about 1%%; "
                        "raise c0 in constant/equationOfState\n",
                        mach);
        if (!control.adjustTimeStep && control.deltaT > limits.stable(uRef))
            std::printf("Warning : the fixed deltaT %g is above the stability limit %g\n",
                        control.deltaT, limits.stable(uRef));

        runFluidScene<Model>(scene, settings, files, limits, {});
    });
}

} // namespace sph::setups
