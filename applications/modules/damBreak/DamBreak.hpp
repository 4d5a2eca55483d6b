// modules::DamBreak<Model>: the solver module of damBreakSPH. Its stages (setups/SolverModule):
//   read the case   system/controlDict, system/sphSchemes (FluidRunSettings and each term's own
//                   entries), constant/transportProperties, constant/equationOfState,
//                   constant/damBreakProperties and constant/g (DamBreakParameters); the Mach
//                   number against the front speed, and p0 = 0 for the free surface;
//   setUp           the column and the tank's boundary particles, the terms (gravity as the body
//                   force), the log;
//   run             the time loop with .vtp/.pvd output and the function objects: the fluid
//                   monitor and the dam-break monitor (the type damBreakFront, default entry
//                   'damBreak': postProcessing/damBreak.csv);
//   postProcess     nothing more.
// With -parallel (setups/DecomposableModule.hpp) the case's system/decomposeParDict is read
// with the rest, setUp distributes the sorted set over the processes (Scene::distributeOver),
// and run also writes postProcessing/decomposition.csv (particles per process, imbalance).
#pragma once

#include "modules/damBreak/DamBreakMonitor.hpp"
#include "modules/damBreak/DamBreakParameters.hpp"
#include "sph/io/ArgList.hpp"
#include "sph/io/CaseFiles.hpp"
#include "sph/io/CsvWriter.hpp"
#include "sph/setups/DecomposableModule.hpp"
#include "sph/scene/FluidScene.hpp"
#include "sph/setups/FluidRunSettings.hpp"
#include "sph/setups/SceneSetUp.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <functional>
#include <memory>
#include <optional>
#include <string>

namespace sph::modules
{

template <class Model>
class DamBreak
{
public:
    DamBreak(io::CaseFiles& files, const std::string& program, const io::ArgList& args)
        : files_(files),
          settings_(setups::FluidRunSettings::read<Model>(files, program, false, &args))
    {
        const auto& fluid = settings_.fluid;
        const auto& geometryDict = files.dict("constant/damBreakProperties");
        dx_ = geometryDict.getPositive("dx");
        h_ = settings_.hOverDx * dx_;
        tank_ = DamBreakParameters::read(geometryDict, files.dict("constant/g"), h_);
        g_ = -tank_.gravity[1];

        // Mach number against the fastest flow speed, the dam-break front's 2 sqrt(g H).
        uRef_ = 2.0 * std::sqrt(g_ * tank_.columnHeight);
        const auto& eosDict = files.dict("constant/equationOfState");
        mach_ = setups::checkedMach(eosDict, fluid.c0, uRef_,
                                    "the front speed 2 sqrt(g H) = " + str(uRef_));
        if (fluid.p0 != 0.0)
            eosDict.fatal("p0", "a free surface needs p0 = 0 (a background pressure would push the "
                                "surface particles apart)");
        if (args.parallel())
            decomposition_ = setups::readDecomposition(files, Model::dim);
    }

    void setUp()
    {
        const auto& fluid = settings_.fluid;
        const auto eos = fluid.tait();
        const typename Model::Kernel kernel(h_);
        const auto ctx =
            setups::fluidTermContext(settings_, h_, dx_, tank_.gravity, kernel.value(dx_));
        scene_.emplace(tank_.particles(eos), tank_.domain(), kernel, eos,
                       Model::Terms::fromCase(ctx), tank_.walls());
        auto& scene = *scene_;
        // The guard: through a wall once more than dx/2 behind its surface (BoundaryParticles).
        scene.boundary().tolerateDepth(0.5 * dx_);
        if (!decomposition_) scene.sortByCell();
        std::size_t nFluid = 0;
        for (int t : scene.particles().type) nFluid += t == static_cast<int>(ParticleType::Fluid);

        limits_ = setups::timeStepLimits(h_, fluid.c0, fluid.nu, g_, scene.terms());
        setups::logModel<Model>(scene.terms(), settings_.timeIntegration);
        std::printf("Tank    : column %g x %g m in a tank %g x %g m, dx %g m, h = %g dx; "
                    "%zu fluid + %zu boundary particles (%d wall layers)\n",
                    tank_.columnWidth, tank_.columnHeight, tank_.tankLength, tank_.tankHeight, dx_,
                    settings_.hOverDx, nFluid, scene.particles().realCount() - nFluid,
                    tank_.wallLayers);
        std::printf("Flow    : front speed scale 2 sqrt(g H) = %g m/s, Mach %g; T = t sqrt(2 g / a), "
                    "a = %g m\n",
                    uRef_, mach_, tank_.columnWidth);
        setups::logTimeStepLimits(limits_, uRef_, "the front speed scale",
                                  settings_.control.safetyFactor);
        setups::warnIfMachAbove01(mach_);
        if (decomposition_) setups::distributeScene(scene, *decomposition_, distribution_);
    }

    void run()
    {
        auto& scene = *scene_;
        using Table = functionObjects::FunctionObjectTableOf<FluidScene<Model>>;
        using View = functionObjects::SceneViewOf<FluidScene<Model>>;
        const auto addMonitors = [&](Table& table) {
            using Monitor = DamBreakMonitor<typename Model::Boundary>;
            table.add("damBreakFront", Monitor::keys(),
                      [&](const functionObjects::FunctionObjectContext& c, const View& view) {
                          return std::make_unique<Monitor>(c, view.particles, scene.boundary(),
                                                           tank_.columnWidth, dx_, g_);
                      });
            table.addDefault("damBreak", "damBreakFront");
        };
        setups::runFluidScene<Model>(scene, settings_, files_, limits_, decompositionMonitor(),
                                     {}, {}, {}, {}, addMonitors);
    }

    void postProcess() {}

private:
    // -parallel: postProcessing/decomposition.csv, every 'every' steps the particles each
    // process owns and the imbalance max/mean (rank 0 writes; a serial run has no such file).
    std::function<void(Real)> decompositionMonitor()
    {
        if (!distribution_) return {};
        const auto& comm = distribution_->communicator();
        std::vector<std::string> columns{"time", "maxOverMean"};
        for (int r = 0; r < comm.size(); ++r) columns.push_back("process" + std::to_string(r));
        if (comm.master())
            decompositionCsv_.emplace(files_.dir() / "postProcessing" / "decomposition.csv",
                                      columns);
        return [this, &comm, calls = 0L](Real t) mutable {
            constexpr long every = 50;
            if (calls++ % every != 0) return;
            const auto counts = comm.allGather(static_cast<long>(scene_->particles().realCount()));
            if (!decompositionCsv_) return;
            long total = 0, most = 0;
            for (long n : counts) total += n, most = std::max(most, n);
            std::vector<double> row{t, static_cast<double>(most) * comm.size() / total};
            for (long n : counts) row.push_back(static_cast<double>(n));
            decompositionCsv_->row(row);
        };
    }

    io::CaseFiles& files_;
    setups::FluidRunSettings settings_;
    Real dx_ = 0, h_ = 0, g_ = 0;
    DamBreakParameters tank_;
    Real uRef_ = 0, mach_ = 0;  // the front speed scale and its Mach number
    std::optional<FluidScene<Model>> scene_;
    TimeStepLimits limits_;
    std::optional<parallel::Decomposition> decomposition_;  // -parallel only
    std::optional<typename FluidScene<Model>::Distribution> distribution_;
    std::optional<io::CsvWriter> decompositionCsv_;
};

} // namespace sph::modules
