// WeaklyCompressibleFluid<Model>: the material of a fluid scene (seed paper §2.1): the pressure
// from the density by the Model's equation of state (Tait, eq. 4) before every evaluation, with
// the wall particles' floor; which particles move (fluid) and which evolve their density (fluid,
// wall layers, and the wall surface where the case asks for it). Scene<Model> asks its material
// for these and names no fluid concept itself.
#pragma once

#include "sph/core/MemoryUse.hpp"
#include "sph/neighbour/Domain.hpp"
#include "sph/particles/ParticleSet.hpp"
#include "sph/terms/FieldView.hpp"

#include <algorithm>
#include <cstddef>

namespace sph::materials
{

// Which pair sums a particle needs: all listed terms, only those that change the density (a
// wall layer, which does not move), or none (a wall surface at fixed density).
enum class PairSums
{
    All,
    DensityOnly,
    None
};

template <class Model>
class WeaklyCompressibleFluid
{
public:
    static constexpr int Dim = Model::dim;
    using Eos = typename Model::Eos;
    using FieldView = terms::FieldView<Dim>;
    static constexpr int cellReach = 2;
    static constexpr bool hasStress = false;
    static constexpr const char* name = "weaklyCompressibleFluid";

    explicit WeaklyCompressibleFluid(const Eos& eos) : eos_(eos) {}

    // Pressure from density. A boundary particle (wall layer or, with 'interfaceDensity
    // evolving', wall surface) can push but never pull: its pressure is not allowed below p0.
    // Otherwise a wall layer that fluid drains away from (density below rho0 by continuity)
    // attracts the fluid and a film stays glued to the wall (seen in the dam break; DualSPHysics
    // bounds its boundary density below by rho0 for the same reason). A surface particle at its
    // fixed rho0 has p0 either way.
    template <class Terms>
    void updateState(ParticleSet<Dim>& ps, const Terms&)
    {
        const std::size_t n = ps.realCount();
        const int wall = static_cast<int>(ParticleType::Wall);
        const int surface = static_cast<int>(ParticleType::WallInterface);
#pragma omp parallel for schedule(static)
        for (std::size_t i = 0; i < n; ++i)
        {
            const Real p = eos_.pressure(ps.rho[i]);
            const bool floored = (ps.type[i] == wall || ps.type[i] == surface) && !wallSuction_;
            ps.p[i] = floored ? std::max(p, eos_.p0()) : p;
        }
    }

    // 'wallDensityFloor yes': at the start of every step a boundary particle's density is
    // raised to rho0 where continuity took it below. The pressure floor above keeps a drained
    // wall layer from pulling, but its density deficit stays, and when the fluid returns
    // (run-up, sloshing) the layer must first be compressed back to rho0 before it pushes: the
    // wall is soft. DualSPHysics bounds its boundary density the same way (its dynamic
    // boundary, Crespo et al. 2007). Done at the step's start, before the integrator keeps its
    // start-of-step state, so that state and the particles agree.
    void beginStep(ParticleSet<Dim>& ps)
    {
        if (!densityFloor_) return;
        const std::size_t n = ps.realCount();
        const Real rho0 = eos_.rho0();
        const int wall = static_cast<int>(ParticleType::Wall);
        const int surface = static_cast<int>(ParticleType::WallInterface);
#pragma omp parallel for schedule(static)
        for (std::size_t i = 0; i < n; ++i)
            if ((ps.type[i] == wall || ps.type[i] == surface) && ps.rho[i] < rho0) ps.rho[i] = rho0;
    }

    FieldView fieldView(const ParticleSet<Dim>& ps) const { return FieldView(ps); }

    // A fluid has no pass before the pair loop.
    template <class Cells, class Kernel>
    void beforePairs(const ParticleSet<Dim>&, const Cells&, const sph::Domain<Dim>&, const Kernel&,
                     FieldView&)
    {
    }

    bool moves(const ParticleSet<Dim>& ps, std::size_t i) const
    {
        return ps.type[i] == static_cast<int>(ParticleType::Fluid);
    }
    // Fluid and wall-layer particles evolve their density by continuity; interface particles
    // on the wall surface keep rho0 (seed §4.2) unless 'interfaceDensity evolving'.
    bool evolvesDensity(const ParticleSet<Dim>& ps, std::size_t i) const
    {
        const int t = ps.type[i];
        return t == static_cast<int>(ParticleType::Fluid) ||
               t == static_cast<int>(ParticleType::Wall) ||
               (interfaceEvolves_ && t == static_cast<int>(ParticleType::WallInterface));
    }
    // A boundary particle does not move: of its rates only d rho/dt is used, and none at all if
    // its density is fixed.
    PairSums pairSums(const ParticleSet<Dim>& ps, std::size_t i) const
    {
        if (moves(ps, i)) return PairSums::All;
        return evolvesDensity(ps, i) ? PairSums::DensityOnly : PairSums::None;
    }

    // Nothing of its own to reorder, remove, checkpoint or report.
    void permute(const std::vector<std::size_t>&) {}
    void truncate(std::size_t) {}
    void addMemoryUse(MemoryUse&) const {}

    const Eos& eos() const { return eos_; }

    // A scene whose walls are always wetted (internal flow, the periodic hill) lets its wall
    // particles pull as well: there the floor above would make walls repulsive wherever the
    // flow's pressure dips below p0, opening a gap along the wall.
    void allowWallSuction(bool allow) { wallSuction_ = allow; }
    bool wallsMayPull() const { return wallSuction_; }
    // 'wallDensityFloor yes' (beginStep above); not with walls that may pull.
    void floorWallDensity(bool floor) { densityFloor_ = floor; }
    // 'interfaceDensity evolving': the interface particles on the wall surface evolve their
    // density by continuity too (as all boundary particles of DualSPHysics' dynamic boundary
    // do), instead of keeping rho0 (seed §4.2). Then the surface itself pushes back on fluid
    // that comes close, not only the layers behind it: on the periodic hill's flanks fluid
    // particles otherwise crept onto the interface line (dx = h/10 and h/20, within one flow
    // time).
    void evolveInterfaceDensity(bool evolve) { interfaceEvolves_ = evolve; }

private:
    Eos eos_;
    bool wallSuction_ = false;
    bool interfaceEvolves_ = false;
    bool densityFloor_ = false;
};

} // namespace sph::materials
