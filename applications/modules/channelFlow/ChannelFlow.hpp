// modules::ChannelFlow<Model>: the solver module of couetteSPH and poiseuilleSPH (and of the
// stability study's channel programs, benchmarks/stability), the drive (a sliding plate or a
// body force) given by the application. Its stages (setups/SolverModule):
//   read the case   system/controlDict (RunControl), system/sphSchemes (ModelCheck,
//                   smoothingLengthRatio, reorderInterval, densityBand, wallModel, ghostVelocity,
//                   noSlip), constant/transportProperties and constant/equationOfState
//                   (FluidProperties), constant/channelProperties (ChannelParameters); the Mach
//                   number of the expected largest speed;
//   setUp           the case's wallModel picks the scene compiled for that wall treatment
//                   (boundary/WallChoice): mirror ghosts, or boundary-particle rows behind the
//                   plates (ChannelParameters); the lattice, walls and terms; the log;
//   run             the time loop with .vtp/.pvd output and the fluid monitor;
//   postProcess     nothing more (channelCompare measures the run against the analytic series).
// With -parallel (setups/DecomposableModule.hpp) the case's system/decomposeParDict is read
// with the rest and setUp distributes the set over the processes (Scene::distributeOver): the
// ghost walls' images, the periodic axis and the sliding plate across subdomain edges are the
// distribution's (parallel/ParticleDistribution.hpp).
#pragma once

#include "modules/channelFlow/ChannelParameters.hpp"
#include "sph/boundary/WallChoice.hpp"
#include "sph/core/Format.hpp"
#include "sph/io/ArgList.hpp"
#include "sph/io/CaseFiles.hpp"
#include "sph/parallel/Communicator.hpp"
#include "sph/parallel/Decomposition.hpp"
#include "sph/scene/FluidScene.hpp"
#include "sph/setups/DecomposableModule.hpp"
#include "sph/setups/FluidRunSettings.hpp"
#include "sph/setups/SceneSetUp.hpp"

#include <cmath>
#include <cstdio>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <type_traits>

namespace sph::modules
{

template <class Model>
class ChannelFlow
{
public:
    ChannelFlow(io::CaseFiles& files, const std::string& program, const io::ArgList& args,
                ChannelDrive drive)
        : files_(files),
          settings_(setups::FluidRunSettings::read<Model>(files, program, false, &args))
    {
        const auto& schemes = *settings_.schemes;
        noSlipGhosts_ = schemes.found("ghostVelocity") &&
                        schemes.getWord("ghostVelocity", {"kinematic", "noSlip"}) == "noSlip";
        const auto& fluid = settings_.fluid;
        channel_ = ChannelParameters::read(files.dict("constant/channelProperties"), drive,
                                           settings_.hOverDx);
        h_ = settings_.hOverDx * channel_.dx;

        // Expected largest speed, for the Mach-number check and the log.
        const Real L = channel_.width;
        uRef_ = drive == ChannelDrive::MovingPlate
                    ? channel_.wallVelocity.norm()
                    : channel_.bodyForce.norm() * L * L / (8.0 * fluid.nu);
        mach_ = setups::checkedMach(files.dict("constant/equationOfState"), fluid.c0, uRef_,
                                    "the flow speed " + str(uRef_) + " (Mach " +
                                        str(uRef_ / fluid.c0) + ")");

        wallModel_ = schemes.template get<std::string>("wallModel");
        if (wallModel_ == boundary::GhostWalls<2>::name && schemes.found("noSlip") &&
            schemes.getWord("noSlip", {"wallVelocity", "extrapolated"}) == "extrapolated")
            schemes.fatal("noSlip", "'noSlip extrapolated' needs boundary-particle walls (wallModel "
                                    "boundaryParticles); ghost walls are no-slip by construction");
        if (args.parallel())
            decomposition_ = setups::readDecomposition(files, Model::dim);
    }

    // The scene's type depends on the case's wallModel: it is built here, for the Model with
    // those walls, and the run stage bound to it.
    void setUp()
    {
        boundary::withChosenWalls<Model>(wallModel_, [&](auto model) {
            using M = typename decltype(model)::type;
            setUpWith<M>();
        });
    }

    void run() { run_(); }

    void postProcess() {}

private:
    template <class M>
    void setUpWith()
    {
        using Walls = typename M::Boundary;
        using Ghosts = boundary::GhostWalls<2>;
        constexpr bool ghosts = std::is_same_v<Walls, Ghosts>;
        const auto& fluid = settings_.fluid;
        const auto& channel = channel_;
        const Real hOverDx = settings_.hOverDx;
        // The channels' Models list no artificial stress: W(dx) is not given to the terms.
        const auto ctx =
            setups::fluidTermContext(settings_, h_, channel.dx, channel.bodyForce, 0.0);

        auto particles = channel.particles(fluid.rho0);
        const int wallRows = static_cast<int>(std::ceil(2.0 * hOverDx - 1e-9));
        Walls walls = [&] {
            if constexpr (ghosts)
                return channel.walls(noSlipGhosts_ ? Ghosts::GhostVelocity::NoSlip
                                                   : Ghosts::GhostVelocity::Kinematic);
            else
            {
                channel.addBoundaryParticles(particles, fluid.rho0, wallRows);
                return channel.boundaryParticleWalls();
            }
        }();
        auto scene = std::make_shared<FluidScene<M>>(
            std::move(particles), channel.domain(), typename M::Kernel(h_), fluid.tait(),
            M::Terms::fromCase(ctx), std::move(walls));
        if constexpr (!ghosts)
        {
            // The plates are always wetted: their particles may pull as well as push (else the
            // wall layers are repulsive wherever the pressure dips below p0, FluidScene), and
            // the upper rows slide with the plate.
            scene->allowWallSuction(true);
            scene->slideWalls(true);
        }
        if (!decomposition_) scene->sortByCell();

        const TimeStepLimits limits =
            setups::timeStepLimits(h_, fluid.c0, fluid.nu, channel.bodyForce.norm(),
                                   scene->terms());
        setups::logModel<M>(scene->terms(), settings_.timeIntegration);
        const std::size_t nFluid = channel.layersAlong * std::size_t(channel.layersAcross);
        std::printf("Channel : width %g m, length %g m, dx %g m (%d x %d = %zu particles), "
                    "h = %g dx\n",
                    channel.width, channel.length, channel.dx, channel.layersAlong,
                    channel.layersAcross, nFluid, hOverDx);
        if constexpr (!ghosts)
            std::printf("Walls   : %zu boundary particles, %d staggered rows behind each plate\n",
                        scene->particles().realCount() - nFluid, wallRows);
        std::printf("Flow    : U_ref %g m/s, Re = U_ref width / nu = %g, Mach = U_ref / c0 = %g\n",
                    uRef_, uRef_ * channel.width / fluid.nu, mach_);
        setups::logTransportVelocity(*scene, fluid);
        const auto& control = settings_.control;
        std::printf("deltaT  : acoustic %g s, viscous %g s, body force %g s; safety factor %g\n",
                    limits.acoustic(uRef_), limits.viscous(), limits.force(), control.safetyFactor);
        setups::warnIfMachAbove01(mach_);
        if (!control.adjustTimeStep && control.deltaT > limits.stable(uRef_))
            std::printf("Warning : the fixed deltaT %g is above the stability limit %g\n",
                        control.deltaT, limits.stable(uRef_));

        std::shared_ptr<typename FluidScene<M>::Distribution> distribution;
        if (decomposition_)
        {
            distribution = std::make_shared<typename FluidScene<M>::Distribution>(
                parallel::Communicator::world(), *decomposition_);
            setups::distributeScene(*scene, *distribution);
        }

        run_ = [this, scene, limits, distribution] {
            setups::runFluidScene<M>(*scene, settings_, files_, limits, {});
        };
    }

    io::CaseFiles& files_;
    setups::FluidRunSettings settings_;
    bool noSlipGhosts_ = false;  // ghostVelocity noSlip (else kinematic)
    ChannelParameters channel_;
    Real h_ = 0;
    Real uRef_ = 0, mach_ = 0;   // the expected largest speed and its Mach number
    std::string wallModel_;
    std::optional<parallel::Decomposition> decomposition_;  // -parallel only
    std::function<void()> run_;  // the run stage, bound to the scene setUp built
};

} // namespace sph::modules
