// runChannelFlow<Model>: the whole of couetteSPH and poiseuilleSPH once their Model is fixed:
// read the case, build the lattice, walls and terms, and run the time loop with output. The
// case's wallModel picks the scene compiled for that wall treatment (boundary/WallChoice):
// mirror ghosts, or boundary-particle rows behind the plates (setups/ChannelFlow).
//
// Case files read: system/controlDict (RunControl), system/sphSchemes (ModelCheck,
// smoothingLengthRatio, reorderInterval, densityBand), constant/transportProperties and
// constant/equationOfState (FluidProperties), constant/channelProperties (ChannelFlow).
#pragma once

#include "sph/boundary/WallChoice.hpp"
#include "sph/core/Format.hpp"
#include "sph/io/CaseFiles.hpp"
#include "sph/scene/Application.hpp"
#include "sph/scene/FluidScene.hpp"
#include "sph/scene/ModelCheck.hpp"
#include "sph/setups/ChannelFlow.hpp"
#include "sph/setups/FluidRunSettings.hpp"

#include <cmath>
#include <cstdio>
#include <iostream>
#include <type_traits>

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

        const std::string wallModel = schemes.template get<std::string>("wallModel");
        if (wallModel == boundary::GhostWalls<2>::name && schemes.found("noSlip") &&
            schemes.getWord("noSlip", {"wallVelocity", "extrapolated"}) == "extrapolated")
            schemes.fatal("noSlip", "'noSlip extrapolated' needs boundary-particle walls (wallModel "
                                    "boundaryParticles); ghost walls are no-slip by construction");
        boundary::withChosenWalls<Model>(wallModel, [&](auto model) {
            using M = typename decltype(model)::type;
            using Walls = typename M::Boundary;
            constexpr bool ghosts = std::is_same_v<Walls, boundary::GhostWalls<2>>;
            auto particles = channel.particles(fluid.rho0);
            const int wallRows = static_cast<int>(std::ceil(2.0 * hOverDx - 1e-9));
            Walls walls = [&] {
                if constexpr (ghosts)
                    return channel.walls(noSlipGhosts ? Ghosts::GhostVelocity::NoSlip
                                                      : Ghosts::GhostVelocity::Kinematic);
                else
                {
                    channel.addBoundaryParticles(particles, fluid.rho0, wallRows);
                    return channel.boundaryParticleWalls();
                }
            }();
            FluidScene<M> scene(std::move(particles), channel.domain(), typename M::Kernel(h),
                                fluid.tait(), M::Terms::fromCase(ctx), std::move(walls));
            if constexpr (!ghosts)
            {
                // The plates are always wetted: their particles may pull as well as push (else the
                // wall layers are repulsive wherever the pressure dips below p0, FluidScene), and
                // the upper rows slide with the plate.
                scene.allowWallSuction(true);
                scene.slideWalls(true);
            }
            scene.sortByCell();

            TimeStepLimits limits{h, fluid.c0, fluid.nu, channel.bodyForce.norm()};
            std::printf("Model   : kernel %s, terms (%s), walls %s, integrator %s\n",
                        M::Kernel::name, M::Terms::names().c_str(), Walls::name,
                        integratorName<typename M::Integrator>().c_str());
            const std::size_t nFluid = channel.layersAlong * std::size_t(channel.layersAcross);
            std::printf("Channel : width %g m, length %g m, dx %g m (%d x %d = %zu particles), "
                        "h = %g dx\n",
                        channel.width, channel.length, channel.dx, channel.layersAlong,
                        channel.layersAcross, nFluid, hOverDx);
            if constexpr (!ghosts)
                std::printf("Walls   : %zu boundary particles, %d staggered rows behind each plate\n",
                            scene.particles().realCount() - nFluid, wallRows);
            std::printf("Flow    : U_ref %g m/s, Re = U_ref width / nu = %g, Mach = U_ref / c0 = %g\n",
                        uRef, uRef * L / fluid.nu, mach);
            logTransportVelocity(scene, fluid);
            std::printf("deltaT  : acoustic %g s, viscous %g s, body force %g s; safety factor %g\n",
                        limits.acoustic(uRef), limits.viscous(), limits.force(),
                        control.safetyFactor);
            if (mach > 0.1 * (1 + 1e-9))  // not for Mach 0.1 itself (c0 = 10 U, the design rule)
                std::printf("Warning : Mach %g > 0.1: density varies by more than about 1%%; "
                            "raise c0 in constant/equationOfState\n",
                            mach);
            if (!control.adjustTimeStep && control.deltaT > limits.stable(uRef))
                std::printf("Warning : the fixed deltaT %g is above the stability limit %g\n",
                            control.deltaT, limits.stable(uRef));

            runFluidScene<M>(scene, settings, files, limits, {});
        });
    });
}

} // namespace sph::setups
