// TotalLagrangianScene<Kernel>: the total-Lagrangian elastic solid (TotalLagrangianSolid.hpp)
// as a scene the library's run tail drives (setups::runSolidScene: TimeLoop, Checkpointer, the
// function objects, the blow-up guard, the log), so a total-Lagrangian run has what an
// updated-Lagrangian one has. The ParticleSet is a copy of the solid's state, brought up to date
// after every step: positions, velocities, rho = rho0 / det F and p = -tr(sigma) / 3 (in 2D
// with the plane-strain sigma_zz = S_zz / det F, S_zz = lambda tr E); probes, fieldMinMax, the
// .vtp output and the blow-up guard read it. The stress arrays of the .vtp are the Cauchy stress
// and its deviator (solidArrays). energies() is the solidEnergy file's balance with the solid's
// own strain energy, St Venant-Kirchhoff psi = lambda/2 tr(E)^2 + mu E:E split as
//   volumetricEnergy  sum V0 K/2 tr(E)^2,   shearEnergy  sum V0 mu |dev E|^2
// (dev in three dimensions; E_zz = 0 in plane strain; K = lambda + 2 mu / 3), and the
// artificial viscosity's power and exact work of every kick-drift-kick step (no sampling).
// A checkpoint holds the particles and, besides, the accelerations of the step that reached
// them (their viscous part used the half-step velocity) and the viscous work, so a restart
// continues bit-identically. The reference neighbour lists are never re-sorted.
#pragma once

#include "sph/core/MemoryUse.hpp"
#include "sph/functionObjects/SolidEnergyMonitor.hpp"
#include "sph/io/Checkpoint.hpp"
#include "sph/neighbour/Domain.hpp"
#include "sph/parallel/ParticleDistribution.hpp"
#include "sph/particles/ParticleSet.hpp"
#include "sph/solid/ElasticMaterial.hpp"
#include "sph/solid/TotalLagrangianSolid.hpp"

#include <Eigen/Geometry>  // the 3D angular momentum x cross v

#include <algorithm>
#include <cmath>
#include <string>
#include <utility>
#include <vector>

namespace sph::solid
{

template <class Kernel>
class TotalLagrangianScene
{
public:
    static constexpr int Dim = Kernel::dim;
    using Solid = TotalLagrangianSolid<Kernel>;
    using V = Vec<Dim>;
    using T = Tensor<Dim>;
    // What TimeLoop reads of the rates: the acceleration, for the force limit.
    struct Rate
    {
        V dvdt = V::Zero();
    };
    // A solid body of its own has no walls to cross.
    struct NoWalls
    {
        bool crossed(const V&) const { return false; }
    };

    // ps: the bodies at t = 0 (SolidFixed particles are held in place), body: each particle's
    // body label (the .vtp array), zeta1, zeta2: Monaghan's artificial viscosity (0 0: off).
    TotalLagrangianScene(ParticleSet<Dim> ps, std::vector<int> body, Domain<Dim> domain,
                         const Kernel& kernel, const ElasticMaterial& mat, Real zeta1,
                         Real zeta2)
        : ps_(std::move(ps)), body_(std::move(body)), domain_(std::move(domain)),
          kernel_(kernel), mat_(mat), solid_(build(ps_, kernel, mat, zeta1, zeta2))
    {
        sync();
    }

    // Lame's constants of the case's E and nu (in 2D those of plane strain: the 3D ones).
    static Real lambda(const ElasticMaterial& mat)
    {
        return mat.bulkModulus() - 2.0 * mat.shearModulus() / 3.0;
    }

    // One kick-drift-kick step of length dt (the integrator's whole work).
    void step(Real dt)
    {
        viscousWork_ += dt * solid_.step(dt);
        sync();
    }

    const Solid& solid() const { return solid_; }
    ParticleSet<Dim>& particles() { return ps_; }
    const ParticleSet<Dim>& particles() const { return ps_; }
    const Domain<Dim>& domain() const { return domain_; }
    const Kernel& kernel() const { return kernel_; }
    NoWalls& boundary() { return walls_; }
    const std::vector<Rate>& rates() const { return rates_; }
    bool movesParticle(std::size_t i) const { return solid_.moves(i); }
    const std::vector<int>& body() const { return body_; }
    // The reference neighbour lists stay as built: nothing to re-sort.
    void sortByCell() {}
    // It runs on one process only (-parallel is refused): the run tail's decomposition hooks are
    // those of a serial scene.
    using Distribution = parallel::ParticleDistribution<Dim, 2>;
    const Distribution* distribution() const { return nullptr; }
    void migrate() {}
    void keepOwnParticles() {}

    // The Cauchy stress, its deviator (2D: the in-plane part of the 3D deviator) and S:S.
    T stress(std::size_t i) const { return sigma_[i]; }
    const std::vector<T>& deviatoricStress() const { return deviator_; }
    Real deviatoricSquared(std::size_t i) const { return deviatorSquared_[i]; }

    // The artificial viscosity's work since t = 0 (<= 0: energy it removed).
    Real viscousWork() const { return viscousWork_; }

    functionObjects::SolidEnergyOf<Dim> energies() const
    {
        functionObjects::SolidEnergyOf<Dim> e;
        if constexpr (Dim == 3) e.angularMomentum = Vec<3>::Zero();
        const Real K = mat_.bulkModulus(), mu = mat_.shearModulus();
        for (std::size_t i = 0; i < ps_.realCount(); ++i)
        {
            const Real m = ps_.m[i];
            const V& v = ps_.v[i];
            const T F = solid_.deformationGradient(i);
            const T E = 0.5 * (F.transpose() * F - T::Identity());
            const Real tr = E.trace(), V0 = solid_.volume(i);
            e.mass += m;
            e.kinetic += 0.5 * m * v.squaredNorm();
            e.volumetric += V0 * 0.5 * K * tr * tr;
            e.shear += V0 * mu * (E.squaredNorm() - tr * tr / 3.0);
            e.momentum += m * v;
            if constexpr (Dim == 2)
                e.angularMomentum += m * (ps_.x[i][0] * v[1] - ps_.x[i][1] * v[0]);
            else
                e.angularMomentum += m * ps_.x[i].cross(v);
            e.maxSpeed = std::max(e.maxSpeed, v.norm());
            e.rhoMin = std::min(e.rhoMin, ps_.rho[i]);
            e.rhoMax = std::max(e.rhoMax, ps_.rho[i]);
            e.pMin = std::min(e.pMin, ps_.p[i]);
            e.pMax = std::max(e.pMax, ps_.p[i]);
            e.maxVonMises = std::max(e.maxVonMises, std::sqrt(1.5 * deviatorSquared_[i]));
        }
        // (0 - x, not -x: +0 at rest, as the updated-Lagrangian files write it)
        e.viscousPower = 0.0 - solid_.viscousPower();
        e.viscousWork = 0.0 - viscousWork_;
        return e;
    }

    io::StateMap saveState() const
    {
        return {{accelerationKey, flatten(solid_.accelerations())},
                {viscousAccelerationKey, flatten(solid_.viscousAccelerations())},
                {viscousWorkKey, {viscousWork_}}};
    }
    void restoreState(const io::CheckpointState& c)
    {
        const std::size_t n = solid_.size();
        std::vector<V> x(ps_.x.begin(), ps_.x.begin() + n), v(ps_.v.begin(), ps_.v.begin() + n);
        solid_.restore(std::move(x), std::move(v), unflatten(c.get(accelerationKey, Dim * n)),
                       unflatten(c.get(viscousAccelerationKey, Dim * n)));
        viscousWork_ = c.get(viscousWorkKey, 1)[0];
        sync();
    }

    MemoryUse memoryUse() const
    {
        MemoryGroup own = solid_.memoryUse();
        own.add("sigma", sigma_);
        own.add("deviator", deviator_);
        own.add("deviatorSquared", deviatorSquared_);
        own.add("rates", rates_);
        return {ps_.memoryUse(), own};
    }

private:
    static constexpr const char* accelerationKey = "totalLagrangian.acceleration";
    static constexpr const char* viscousAccelerationKey = "totalLagrangian.viscousAcceleration";
    static constexpr const char* viscousWorkKey = "totalLagrangian.viscousWork";

    static Solid build(const ParticleSet<Dim>& ps, const Kernel& kernel,
                       const ElasticMaterial& mat, Real zeta1, Real zeta2)
    {
        std::vector<V> X, v;
        std::vector<Real> V0;
        std::vector<char> moves;
        for (std::size_t i = 0; i < ps.realCount(); ++i)
        {
            X.push_back(ps.x[i]);
            v.push_back(ps.v[i]);
            V0.push_back(ps.m[i] / mat.rho0);
            moves.push_back(ps.type[i] == static_cast<int>(ParticleType::Solid));
        }
        typename Solid::Properties p;
        p.rho0 = mat.rho0;
        p.mu = mat.shearModulus();
        p.lambda = lambda(mat);
        p.zeta1 = zeta1;
        p.zeta2 = zeta2;
        p.c0 = mat.c0();  // the speed terms/ArtificialViscosity uses
        return Solid(X, v, V0, moves, kernel, p);
    }

    // The particles and the stress arrays from the solid's state.
    void sync()
    {
        const std::size_t n = solid_.size();
        sigma_.resize(n);
        deviator_.resize(n);
        deviatorSquared_.resize(n);
        rates_.resize(n);
        for (std::size_t i = 0; i < n; ++i)
        {
            const T s = solid_.cauchyStress(i);
            Real szz = 0;  // plane strain (F_zz = 1, E_zz = 0): sigma_zz = S_zz / det F
            if constexpr (Dim == 2)
            {
                const T& F = solid_.deformationGradient(i);
                szz = lambda(mat_) * 0.5 * (F.squaredNorm() - Dim) / F.determinant();
            }
            const Real p = -(s.trace() + szz) / 3.0;
            deviator_[i] = s + p * T::Identity();
            deviatorSquared_[i] = deviator_[i].squaredNorm() + (Dim == 2 ? (szz + p) * (szz + p)
                                                                         : 0.0);
            sigma_[i] = s;
            ps_.x[i] = solid_.positions()[i];
            ps_.v[i] = solid_.velocities()[i];
            ps_.rho[i] = solid_.density(i);
            ps_.p[i] = p;
            rates_[i].dvdt = solid_.accelerations()[i];
        }
    }

    static std::vector<double> flatten(const std::vector<V>& a)
    {
        std::vector<double> f;
        f.reserve(Dim * a.size());
        for (const V& x : a)
            for (int k = 0; k < Dim; ++k) f.push_back(x[k]);
        return f;
    }
    static std::vector<V> unflatten(const std::vector<double>& f)
    {
        std::vector<V> a(f.size() / Dim);
        for (std::size_t i = 0; i < a.size(); ++i)
            for (int k = 0; k < Dim; ++k) a[i][k] = f[Dim * i + k];
        return a;
    }

    ParticleSet<Dim> ps_;
    std::vector<int> body_;
    Domain<Dim> domain_;
    Kernel kernel_;
    ElasticMaterial mat_;
    Solid solid_;
    NoWalls walls_;
    std::vector<T> sigma_, deviator_;
    std::vector<Real> deviatorSquared_;
    std::vector<Rate> rates_;
    Real viscousWork_ = 0;
};

// The integrator the time loop steps a TotalLagrangianScene with: the solid's own
// kick-drift-kick ('timeIntegration leapfrog;'); it carries no state between steps.
struct KickDriftKick
{
    static constexpr const char* name = "leapfrog";
    template <class Scene>
    void step(Scene& scene, Real /*time*/, Real dt)
    {
        scene.step(dt);
    }
    MemoryGroup memoryUse() const { return {"kickDriftKick", {}}; }
};

// What setups::runSolidScene asks of a Model: its integrator.
struct TotalLagrangianModel
{
    using Integrator = KickDriftKick;
};

} // namespace sph::solid
