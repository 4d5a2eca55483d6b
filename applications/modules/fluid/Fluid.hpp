// modules::Fluid<Model>: the solver module of fluidSPH, a weakly-compressible fluid whose
// particles come from constant/geometryDict (lib/sph/geometry). Its stages (setups/SolverModule):
//   read the case   system/controlDict, system/sphSchemes (FluidRunSettings and each term's own
//                   entries), constant/transportProperties, constant/equationOfState, constant/g,
//                   constant/geometryDict (its dimensions, at least one fluid region, no solid
//                   region, each hydrostatic gravity equal to constant/g); the Mach number
//                   against the speed scale (below);
//   setUp           the particles of the geometry (walls as boundary particles, seed §4.2; the
//                   wall layers under a hydrostatic fluid at its pressure: HydrostaticWalls.hpp),
//                   the terms (gravity as the body force), the log; with -dryRun the particles
//                   are written (<case>/sphParticles/) and the run ends there;
//   run             the time loop with .vtp/.pvd output, checkpoints and the function objects of
//                   controlDict (fluidMonitor on by default, probes, fieldMinMax);
//   postProcess     nothing more.
// Speed scale for the Mach check: the largest initial speed, or the dam-break front speed
// 2 sqrt(|g| H) of the fluid's height H along gravity, whichever is larger.
// With -parallel (setups/DecomposableModule.hpp) the case's system/decomposeParDict is read with
// the rest and setUp distributes the sorted set over the processes (Scene::distributeOver).
// The blow-up guard stops the run when a fluid particle is more than dx inside a wall
// region's shape (GeometryDict::insideWalls; not for walls made of STL surfaces, which the log
// names), leaves the density band, or is farther than the particles' initial bounding box's
// size outside it.
// Periodic axes are the geometryDict's (the domain is periodic along them); with 'noSlip
// extrapolated' the particles carry their wall distances (the geometry's wall depths and its
// wallDistance for the fluid, refreshed by the walls); 'wallSuction yes' lets the wall layers
// pull (GeometryWalls.hpp). README.md of applications/fluidSPH has the entries.
// FluidInDimension<ModelOf> holds Fluid<ModelOf<2>> or Fluid<ModelOf<3>>, as the geometryDict's
// 'dimensions' asks: one binary runs both.
#pragma once

#include "modules/fluid/HydrostaticWalls.hpp"
#include "sph/core/FatalError.hpp"
#include "sph/core/Format.hpp"
#include "sph/geometry/GeometryDict.hpp"
#include "sph/io/ArgList.hpp"
#include "sph/io/CaseFiles.hpp"
#include "sph/scene/FluidScene.hpp"
#include "sph/setups/DecomposableModule.hpp"
#include "sph/setups/FluidRunSettings.hpp"
#include "sph/setups/SceneSetUp.hpp"
#include "sph/terms/MorrisViscosity.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace sph::modules
{

template <class Model>
class Fluid
{
public:
    static constexpr int Dim = Model::dim;

    Fluid(io::CaseFiles& files, const std::string& program, const io::ArgList& args,
          geometry::GeometryDict geometry)
        : files_(files), geometry_(std::move(geometry)), dryRun_(args.dryRun()),
          settings_(setups::FluidRunSettings::read<Model>(files, program, false, &args))
    {
        if (dryRun_ && args.parallel())
            throw FatalError("-dryRun writes the particles from one process: run it without "
                             "-parallel (and mpirun)");
        const io::Dictionary& g = files.dict("constant/g");
        g.allowKeys({"value"});
        gravity_ = g.get<Vec<Dim>>("value");
        if (!gravity_.allFinite()) g.fatal("value", "gravity must be finite");
        checkRegions();
        dx_ = geometry_.dx();
        h_ = settings_.hOverDx * dx_;
        const io::Dictionary& schemes = *settings_.schemes;
        wallSuction_ = schemes.found("wallSuction") && schemes.get<bool>("wallSuction");
        // The minimum image needs each period to hold two kernel supports (4 h).
        for (const auto& a : geometry_.periodicAxes())
            if (a.length() < 4.0 * h_ * (1 - 1e-12))
                geometry_.dict().subDict("periodic").fatal(
                    std::string(1, "xyz"[a.axis]),
                    "the period " + str(a.length()) + " is shorter than two kernel supports "
                    "(4 h = " + str(4.0 * h_) + "): make it longer or dx smaller");
        if (args.parallel())
            decomposition_ = setups::readDecomposition(files, Dim);
    }

    void setUp()
    {
        const auto& fluid = settings_.fluid;
        const auto eos = fluid.tait();
        const auto generated = geometry_.template generate<Dim>();
        auto particles = geometry::toParticleSet(generated, eos);
        setHydrostaticWallLayers(generated, hydrostaticRegions<Dim>(geometry_.dict()), eos,
                                 particles);
        std::printf("Particles (constant/geometryDict):\n%s",
                    geometry::regionSummary(generated).c_str());
        if (dryRun_)
        {
            const auto vtp = geometry::writeParticles(files_.dir(), files_.name(), generated,
                                                      particles);
            std::printf("-dryRun: wrote %s; no time step taken\n", vtp.string().c_str());
            return;
        }

        // Mach number against the fastest expected speed (the module's header). Gravity splits
        // into its part across the periodic axes (a free fall: the dam-break front) and its part
        // along them (a body force driving a flow between walls: the plane channel's centre).
        const Real gNorm = gravity_.norm();
        Vec<Dim> gAlong = Vec<Dim>::Zero();
        for (const auto& a : geometry_.periodicAxes()) gAlong[a.axis] = gravity_[a.axis];
        const Vec<Dim> gAcross = gravity_ - gAlong;
        Real speed = 0, top = -1e300, bottom = 1e300;
        Vec<Dim> lo = Vec<Dim>::Constant(1e300), hi = Vec<Dim>::Constant(-1e300);
        for (std::size_t n = 0; n < generated.size(); ++n)
        {
            if (generated.type[n] != ParticleType::Fluid) continue;
            speed = std::max(speed, generated.v[n].norm());
            lo = lo.cwiseMin(generated.x[n]), hi = hi.cwiseMax(generated.x[n]);
            if (gAcross.norm() > 0)
            {
                const Real up = generated.x[n].dot(-gAcross / gAcross.norm());
                top = std::max(top, up + 0.5 * dx_);
                bottom = std::min(bottom, up - 0.5 * dx_);
            }
        }
        const Real front = gAcross.norm() > 0 ? 2.0 * std::sqrt(gAcross.norm() * (top - bottom))
                                              : 0.0;
        const Real channel = channelSpeed(gAlong.norm(), hi - lo, fluid.nu);
        uRef_ = std::max({speed, front, channel});
        mach_ = setups::checkedMach(files_.dict("constant/equationOfState"), fluid.c0, uRef_,
                                    "the speed scale " + str(uRef_) + " m/s");

        const typename Model::Kernel kernel(h_);
        const auto ctx = setups::fluidTermContext(settings_, h_, dx_, gravity_, kernel.value(dx_));
        Domain<Dim> domain = periodicBox(particles);
        std::vector<std::string> untested;  // walls the blow-up guard cannot test
        // Crossed: deeper than dx inside a wall's shape, where its first wall layer is. A wall's
        // particles stand on the lattice's nodes, up to dx/2 inside a face that is not on the
        // lattice, and a fluid particle pressed onto a wall settles between the interface
        // particles (in 3D into the holes of their square lattice: 0.38 dx below a floor in
        // tutorials/damBreak3D) without having gone through it.
        typename Model::Boundary walls({}, geometry_.template insideWalls<Dim>(&untested, dx_));
        auto terms = Model::Terms::fromCase(ctx);
        if (terms.template get<terms::MorrisViscosity>().extrapolatesAtWalls())
            setWallDistances(generated, particles, walls);
        scene_.emplace(std::move(particles), domain, kernel, eos, std::move(terms),
                       std::move(walls));
        auto& scene = *scene_;
        scene.allowWallSuction(wallSuction_);
        if (!decomposition_) scene.sortByCell();

        limits_ = setups::timeStepLimits(h_, fluid.c0, fluid.nu, gNorm, scene.terms());
        setups::logModel<Model>(scene.terms(), settings_.timeIntegration);
        std::printf("Fluid   : %dD, dx %g m, h = %g dx; speed scale %g m/s (%s), Mach %g\n", Dim,
                    dx_, settings_.hOverDx, uRef_,
                    channel > 0 && channel >= std::max(speed, front)
                        ? "g D^2 / (8 nu), g along the periodic axes, D the narrowest width across"
                    : front >= speed ? "2 sqrt(|g| H), H the fluid's height"
                                     : "initial velocity",
                    mach_);
        for (const auto& a : geometry_.periodicAxes())
            std::printf("Periodic: %c in [%g, %g), %g dx\n", "xyz"[a.axis], a.lower, a.upper,
                        std::round(a.length() / dx_));
        if (wallSuction_) std::printf("Walls   : wallSuction yes (wall layers may pull)\n");
        setups::logTimeStepLimits(limits_, uRef_, "the speed scale",
                                  settings_.control.safetyFactor);
        setups::warnIfMachAbove01(mach_);
        for (const auto& name : untested)
            std::printf("Warning : wall region '%s' is an STL surface: the blow-up guard does not "
                        "test whether particles crossed it\n",
                        name.c_str());
        if (decomposition_) setups::distributeScene(scene, *decomposition_, distribution_);
    }

    void run()
    {
        if (dryRun_) return;
        setups::runFluidScene<Model>(*scene_, settings_, files_, limits_, {});
    }

    void postProcess() {}

private:
    // The geometry fluidSPH can run: at least one fluid region, no solid (solidSPH's), and each
    // hydrostatic region's gravity that of constant/g (the fluid falls under constant/g).
    void checkRegions() const
    {
        const io::Dictionary& regions = geometry_.dict().subDict("regions");
        bool anyFluid = false;
        for (const auto& name : regions.keys())
        {
            const io::Dictionary& region = regions.subDict(name);
            const std::string type = region.get<std::string>("type");
            if (type == "solid")
                region.fatal("type", "region '" + name + "' is a solid: fluidSPH runs fluid "
                                     "and wall regions only");
            anyFluid = anyFluid || type == "fluid";
            if (type != "fluid" || !region.found("hydrostatic")) continue;
            const io::Dictionary& h = region.subDict("hydrostatic");
            if (h.get<Vec<Dim>>("gravity") != gravity_)
                h.fatal("gravity", "the hydrostatic gravity of region '" + name +
                                       "' differs from constant/g's value " + vec(gravity_));
        }
        if (!anyFluid)
            geometry_.dict().fatal("regions", "no fluid region: fluidSPH needs at least one "
                                              "region with 'type fluid;'");
    }

    static std::string vec(const Vec<Dim>& v)
    {
        std::string s;
        for (int k = 0; k < Dim; ++k) s += (k ? " " : "") + str(v[k]);
        return "(" + s + ")";
    }

    // The scene's domain: along the geometryDict's periodic axes their period (positions wrap,
    // pairs see the minimum image), along the others the particles' bounding box, which the
    // blow-up guard uses (a particle farther than a box length outside it has left the flow).
    Domain<Dim> periodicBox(const ParticleSet<Dim>& ps) const
    {
        Vec<Dim> lo = ps.x[0], hi = ps.x[0];
        for (const auto& x : ps.x) lo = lo.cwiseMin(x), hi = hi.cwiseMax(x);
        std::array<bool, Dim> periodic{};
        for (const auto& a : geometry_.periodicAxes())
        {
            periodic[a.axis] = true;
            lo[a.axis] = a.lower;
            hi[a.axis] = a.upper;
        }
        return Domain<Dim>::box(lo, hi, periodic);
    }

    // Speed scale of a flow driven along the periodic axes by gAlong between walls: the plane
    // channel's centre speed gAlong D^2 / (8 nu), D the fluid's narrowest extent across them
    // (an upper bound: a square duct of side D reaches 0.59 of it).
    Real channelSpeed(Real gAlong, const Vec<Dim>& extent, Real nu) const
    {
        if (!(gAlong > 0)) return 0.0;
        Real width = 1e300;
        for (int k = 0; k < Dim; ++k)
        {
            bool periodic = false;
            for (const auto& a : geometry_.periodicAxes()) periodic = periodic || a.axis == k;
            if (!periodic) width = std::min(width, extent[k] + dx_);
        }
        return width < 1e300 ? gAlong * width * width / (8.0 * nu) : 0.0;
    }

    // 'noSlip extrapolated' (MorrisViscosity): each particle's distance from the walls, the
    // boundary particles' depth behind the wetted surface (from the geometry) and the fluid's
    // distance from the nearest wall surface, refreshed by the walls at every evaluation.
    void setWallDistances(const geometry::GeneratedParticles<Dim>& generated,
                          ParticleSet<Dim>& particles, typename Model::Boundary& walls) const
    {
        std::vector<std::string> stl;
        auto distance = geometry_.template wallDistance<Dim>(&stl);
        const io::Dictionary& schemes = *settings_.schemes;
        if (!stl.empty())
            schemes.fatal("noSlip", "'noSlip extrapolated' needs every fluid particle's distance "
                                    "from the walls at every step: wall region '" + stl.front() +
                                    "' is an STL surface, whose distance visits every triangle; "
                                    "use 'noSlip wallVelocity' or build the wall from primitives");
        if (!distance)
            schemes.fatal("noSlip", "'noSlip extrapolated' extrapolates the velocity into the "
                                    "walls: constant/geometryDict has no wall region");
        particles.wallDistance.resize(particles.realCount());
        for (std::size_t n = 0; n < particles.realCount(); ++n)
            particles.wallDistance[n] = generated.type[n] == ParticleType::Fluid
                                            ? distance(particles.x[n])
                                            : generated.wallDepth[n];
        walls.setWallDistance(std::move(distance));
    }

    io::CaseFiles& files_;
    geometry::GeometryDict geometry_;
    bool dryRun_ = false;
    setups::FluidRunSettings settings_;
    Vec<Dim> gravity_ = Vec<Dim>::Zero();
    Real dx_ = 0, h_ = 0;
    Real uRef_ = 0, mach_ = 0;  // the speed scale and its Mach number
    bool wallSuction_ = false;  // system/sphSchemes wallSuction (GeometryWalls)
    std::optional<FluidScene<Model>> scene_;
    TimeStepLimits limits_;
    std::optional<parallel::Decomposition> decomposition_;  // -parallel only
    std::optional<typename FluidScene<Model>::Distribution> distribution_;
};

// The module fluidSPH runs: Fluid<ModelOf<2>> or Fluid<ModelOf<3>>, as constant/geometryDict's
// 'dimensions' says.
template <template <int> class ModelOf>
class FluidInDimension
{
public:
    FluidInDimension(io::CaseFiles& files, const std::string& program, const io::ArgList& args)
    {
        auto geometry = geometry::GeometryDict::read(files.dir());
        if (geometry.dimensions() == 2) two_.emplace(files, program, args, std::move(geometry));
        else three_.emplace(files, program, args, std::move(geometry));
    }

    void setUp() { two_ ? two_->setUp() : three_->setUp(); }
    void run() { two_ ? two_->run() : three_->run(); }
    void postProcess() { two_ ? two_->postProcess() : three_->postProcess(); }

private:
    std::optional<Fluid<ModelOf<2>>> two_;
    std::optional<Fluid<ModelOf<3>>> three_;
};

} // namespace sph::modules
