// SolidEnergyMonitor: the global balance of an elastic-solid run, one row per step by default,
// in <case>/postProcessing/solidEnergy.csv:
//   kineticEnergy      sum m |v|^2 / 2
//   volumetricEnergy   sum m c0^2 (ln(rho/rho0) + rho0/rho - 1)   (compression work of eq. 12)
//   shearEnergy        sum m S:S / (4 mu rho)   (S:S with the plane-strain S_zz in 2D)
//   elasticEnergy      their sum, the elastic strain energy;  totalEnergy = kinetic + elastic
//   viscousPower       the rate at which the artificial viscosity (seed eqs. 16-17) removes
//                      kinetic energy, -sum_i m_i v_i . (dv_i/dt)_AV
//                      = 1/2 sum_ij m_i m_j Pi_ij v_ij . grad_i W_ij >= 0 (Monaghan 1992, §5)
//   viscousWork        its time integral from t = 0 (trapezoidal rule over every step, whatever
//                      the file's schedule): the energy the artificial viscosity has dissipated
//   balance            totalEnergy + viscousWork: constant for a solid whose only loss is the
//                      artificial viscosity (the artificial stress, XSPH and the time stepping
//                      make up what it is not)
//   momentumX, momentumY   sum m v (conserved to round-off by the antisymmetric pair terms);
//                      in 3D also momentumZ
//   angularMomentum    sum m (x v_y - y v_x) about the origin; in 3D the vector sum m x x v,
//                      angularMomentumX, angularMomentumY, angularMomentumZ
//   maxSpeed, rhoMin, rhoMax, pMin, pMax, maxVonMises (sqrt(3/2 S:S))
// Fixed (clamp) particles count in the energies (their density and stress change) but have v = 0.
#pragma once

#include "sph/functionObjects/FunctionObject.hpp"
#include "sph/io/CsvWriter.hpp"
#include "sph/neighbour/PairLoop.hpp"
#include "sph/terms/ArtificialViscosity.hpp"
#include "sph/terms/PairGeometry.hpp"
#include "sph/terms/Rates.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <functional>
#include <limits>
#include <type_traits>

namespace sph::functionObjects
{

// The balance in Dim dimensions; SolidEnergy is the 2D one of the plane scenes.
template <int Dim>
struct SolidEnergyOf
{
    // about the origin: a scalar (the z component) in 2D, a vector in 3D
    using Angular = std::conditional_t<Dim == 2, Real, Vec<3>>;
    Real mass = 0, kinetic = 0, volumetric = 0, shear = 0, maxSpeed = 0;
    Angular angularMomentum{};
    Vec<Dim> momentum = Vec<Dim>::Zero();
    Real rhoMin = std::numeric_limits<Real>::max(), rhoMax = std::numeric_limits<Real>::lowest();
    Real pMin = std::numeric_limits<Real>::max(), pMax = std::numeric_limits<Real>::lowest();
    Real maxVonMises = 0;
    Real viscousPower = 0, viscousWork = 0;  // filled in by ViscousWork

    Real elastic() const { return volumetric + shear; }
    Real total() const { return kinetic + elastic(); }
    Real balance() const { return total() + viscousWork; }

    template <class Scene>
    static SolidEnergyOf of(const Scene& scene, Real shearModulus)
    {
        static_assert(Scene::Dim == Dim, "the scene's dimension");
        SolidEnergyOf e;
        if constexpr (Dim == 3) e.angularMomentum = Vec<3>::Zero();
        const auto& ps = scene.particles();
        for (std::size_t i = 0; i < ps.realCount(); ++i)
        {
            const Real m = ps.m[i], rho = ps.rho[i];
            const Vec<Dim>& v = ps.v[i];
            const Real ss = scene.deviatoricSquared(i);
            e.mass += m;
            e.kinetic += 0.5 * m * v.squaredNorm();
            e.volumetric += m * scene.eos().energyPerMass(rho);
            e.shear += m * ss / (4.0 * shearModulus * rho);
            e.momentum += m * v;
            if constexpr (Dim == 2)
                e.angularMomentum += m * (ps.x[i][0] * v[1] - ps.x[i][1] * v[0]);
            else
                e.angularMomentum += m * ps.x[i].cross(v);
            e.maxSpeed = std::max(e.maxSpeed, v.norm());
            e.rhoMin = std::min(e.rhoMin, rho);
            e.rhoMax = std::max(e.rhoMax, rho);
            e.pMin = std::min(e.pMin, ps.p[i]);
            e.pMax = std::max(e.pMax, ps.p[i]);
            e.maxVonMises = std::max(e.maxVonMises, std::sqrt(1.5 * ss));
        }
        return e;
    }
};
using SolidEnergy = SolidEnergyOf<2>;

// The power the artificial viscosity takes from the particles' motion in the scene's present
// state, -sum_i m_i v_i . (dv_i/dt)_AV over the particles that move, by the scene's own term in
// a pass of its own (the pair loop sums all terms into one acceleration); 0 for a Model without
// the term or a case with it off. Each particle's share is summed in index order, so the figure
// does not depend on the thread count.
template <class Scene>
Real artificialViscosityPower(const Scene& scene)
{
    constexpr int Dim = Scene::Dim;
    using Terms = typename Scene::Terms;
    if constexpr (!Terms::template has<terms::ArtificialViscosity>()) return 0;
    else
    {
        const auto& viscosity = scene.terms().template get<terms::ArtificialViscosity>();
        if (!viscosity.active()) return 0;
        const auto& ps = scene.particles();
        const auto f = scene.material().fieldView(ps);
        const auto& kernel = scene.kernel();
        CellList<Dim, 2> cells;
        cells.build(ps.x, ps.size(), scene.domain(), kernel.support());
        const Real support2 = kernel.support() * kernel.support();
        std::vector<Real> share(ps.realCount(), 0.0);
        forEachNeighbourhood(cells, ps.realCount(), [&](std::size_t i, const auto& near) {
            if (!scene.movesParticle(i)) return;
            const terms::Rates<Dim> r = near.sumWithin(
                ps.x.data(), scene.domain(), ps.x[i], support2, terms::Rates<Dim>{},
                [&](terms::Rates<Dim>& sum, std::size_t j, const Vec<Dim>& rij, Real r2) {
                    terms::PairGeometry<Dim> g;
                    g.rij = rij;
                    g.r2 = r2;
                    g.r = std::sqrt(r2);
                    g.gradW = kernel.gradient(g.rij, g.r);
                    viscosity.pair(f, i, j, g, sum);
                });
            share[i] = -ps.m[i] * ps.v[i].dot(r.dvdt);
        });
        Real power = 0;
        for (const Real p : share) power += p;
        return power;
    }
}

// The artificial viscosity's work since t = 0: the power, sampled every 'interval' steps,
// integrated by the trapezoidal rule over the time between samples; its running figures go into
// the checkpoint (state()/restore()). The power needs a neighbour pass of its own (with a cell
// list of the new positions), a third of a predictor-corrector step: sampled every step it
// slowed the solids by a quarter. The power changes on the time scale of the impact and of the
// vibration, hundreds of steps or more, so sampling every 10 steps moves the work by far less
// than the energy balance's tolerance (validation/ringCollision/README.md).
class ViscousWork
{
public:
    explicit ViscousWork(long interval = 1) : interval_(interval) {}

    template <class Scene>
    void start(const Scene& scene)
    {
        power_ = artificialViscosityPower(scene);
        work_ = 0;
        pending_ = 0;
        steps_ = 0;
    }
    template <class Scene>
    void afterStep(const Scene& scene, Real dt)
    {
        pending_ += dt;
        if (++steps_ % interval_ != 0) return;
        const Real power = artificialViscosityPower(scene);
        work_ += 0.5 * (power_ + power) * pending_;
        power_ = power;
        pending_ = 0;
    }
    template <int Dim>
    void fill(SolidEnergyOf<Dim>& e) const
    {
        e.viscousPower = power_;
        e.viscousWork = work_;
    }
    // power, work, the time since the last sample and the steps counted (a restart samples at the
    // same steps as the run it continues)
    std::vector<double> state() const { return {power_, work_, pending_, double(steps_)}; }
    void restore(const std::vector<double>& s)
    {
        power_ = s[0];
        work_ = s[1];
        pending_ = s[2];
        steps_ = static_cast<long>(s[3]);
    }

private:
    long interval_;
    Real power_ = 0, work_ = 0, pending_ = 0;
    long steps_ = 0;
};

// The function object 'solidEnergy' (on by default in every solid application: an entry
// 'solidEnergy { type solidEnergy; enabled no; }' switches it off, writeControl and
// writeInterval thin it out). It writes postProcessing/<name>.csv, one file for the whole run: a
// restart keeps the rows up to the restart time and appends (CsvWriter's resumeAfter). The
// energies come from 'energies' (the run computes them once a step for this file and for the
// application's own monitors).
template <int Dim = 2>
class SolidEnergyMonitor : public FunctionObject
{
public:
    static std::vector<std::string> keys() { return {}; }

    SolidEnergyMonitor(const FunctionObjectContext& c,
                       std::function<SolidEnergyOf<Dim>()> energies)
        : FunctionObject(c),
          csv_(c.caseDir / "postProcessing" / (c.name + ".csv"), columns(), c.resumeAfter),
          energies_(std::move(energies))
    {
    }

    std::string summary() const override
    {
        return name() + " (solidEnergy): kinetic and elastic energy, artificial-viscosity "
                        "work, momentum, ranges, " +
               schedule().describe() + " -> " + csv_.path().string();
    }

protected:
    void write(const RunState& now) override
    {
        const SolidEnergyOf<Dim> e = energies_();
        std::vector<double> row{now.time, double(now.step), now.deltaT, e.mass, e.kinetic,
                                e.volumetric, e.shear, e.elastic(), e.total()};
        for (int k = 0; k < Dim; ++k) row.push_back(e.momentum[k]);
        if constexpr (Dim == 2) row.push_back(e.angularMomentum);
        else
            for (int k = 0; k < 3; ++k) row.push_back(e.angularMomentum[k]);
        row.insert(row.end(), {e.maxSpeed, e.rhoMin, e.rhoMax, e.pMin, e.pMax, e.maxVonMises,
                               e.viscousPower, e.viscousWork, e.balance()});
        csv_.row(row);
    }

private:
    static std::vector<std::string> columns()
    {
        std::vector<std::string> c{"time", "step", "deltaT", "mass", "kineticEnergy",
                                   "volumetricEnergy", "shearEnergy", "elasticEnergy",
                                   "totalEnergy", "momentumX", "momentumY"};
        if constexpr (Dim == 2) c.push_back("angularMomentum");
        else
            c.insert(c.end(), {"momentumZ", "angularMomentumX", "angularMomentumY",
                               "angularMomentumZ"});
        c.insert(c.end(), {"maxSpeed", "rhoMin", "rhoMax", "pMin", "pMax", "maxVonMises",
                           "viscousPower", "viscousWork", "balance"});
        return c;
    }

    io::CsvWriter csv_;
    std::function<SolidEnergyOf<Dim>()> energies_;
};

} // namespace sph::functionObjects
