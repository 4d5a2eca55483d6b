// TotalLagrangianPlate: the oscillating plate with 'solidFormulation totalLagrangian;' in
// system/sphSchemes: the elastic solid of solid/TotalLagrangianSolid.hpp (reference-
// configuration neighbours and kernel-corrected gradient, St Venant-Kirchhoff with the case's
// E and nu, plane strain; Monaghan's artificial viscosity when the case switches it on) stepped
// by kick-drift-kick ('timeIntegration leapfrog;'). It has no tensile instability and no
// density or stress to integrate, so the case must not ask for artificial stress, XSPH or a
// velocity-gradient scheme (refused, as are the controlDict entries this loop does not honour:
// function objects, checkpoints, restarts). Writes what the updated-Lagrangian run writes:
// the .vtp/.pvd series (U, rho = rho0 / det F, p = -tr(sigma) / 3, the Cauchy stress
// components, von Mises), postProcessing/plateTip.csv every step, and
// postProcessing/solidEnergy.csv every step: time, step, deltaT, mass, kineticEnergy,
// viscousWork (the artificial viscosity's work so far, <= 0), energyPlusDissipated
// (totalEnergy - viscousWork, constant for an exact time integration), elasticEnergy (the
// discrete strain energy sum_i V0_i psi(F_i)), totalEnergy, momentumX, momentumY.
#pragma once

#include "sph/core/Format.hpp"
#include "sph/io/CaseFiles.hpp"
#include "sph/io/CsvWriter.hpp"
#include "sph/io/RunControl.hpp"
#include "sph/io/VtpWriter.hpp"
#include "sph/kernels/CubicSpline.hpp"
#include "sph/particles/ParticleSet.hpp"
#include "sph/scene/TimeStepLimits.hpp"
#include "sph/solid/ElasticMaterial.hpp"
#include "sph/solid/TotalLagrangianSolid.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <functional>
#include <string>
#include <vector>

namespace sph::modules
{

class TotalLagrangianPlate
{
public:
    using Kernel = kernels::CubicSpline<2>;
    using Solid = solid::TotalLagrangianSolid<Kernel>;
    // Called every step (and at t = 0): time, step, total energy, the tip (y, v_y, x).
    using Monitor = std::function<void(Real, long, Real, const Vec<3>&)>;

    // What system/sphSchemes and system/controlDict may hold with this formulation.
    static void checkCase(io::CaseFiles& files, const io::RunControl& control)
    {
        const auto& s = files.dict("system/sphSchemes");
        const std::string why = " is a term of the updated-Lagrangian solid; the total-Lagrangian "
                                "solid (solidFormulation totalLagrangian) ";
        if (s.found("artificialStress"))
            s.fatal("artificialStress", "artificialStress" + why + "has no tensile instability "
                                        "to stabilise: remove the entry");
        if (s.found("xsph"))
            s.fatal("xsph", "xsph" + why + "moves particles with their own velocity only: "
                            "remove the entry");
        if (s.found("velocityGradient"))
            s.fatal("velocityGradient", "velocityGradient" + why + "always uses the reference "
                                        "configuration's kernel-corrected gradient: remove it");
        if (s.found("reorderInterval"))
            s.fatal("reorderInterval", "reorderInterval: the total-Lagrangian solid keeps its "
                                       "reference neighbour lists and never re-sorts");
        if (s.get<std::string>("timeIntegration") != "leapfrog")
            s.fatal("timeIntegration", "the total-Lagrangian solid is stepped by kick-drift-kick: "
                                       "use 'timeIntegration leapfrog;'");
        const auto& c = files.dict("system/controlDict");
        const std::vector<std::string> honoured{
            "application",  "startTime",    "endTime",     "adjustTimeStep", "safetyFactor",
            "deltaT",       "maxDeltaT",    "writeControl", "writeInterval", "logInterval",
            "writeFormat",  "writePrecision", "outputName", "stopAt"};
        for (const auto& key : c.keys())
            if (std::find(honoured.begin(), honoured.end(), key) == honoured.end())
                control.refuse(key, key + " is not available with solidFormulation "
                                          "totalLagrangian (its run loop honours: application "
                                          "startTime endTime adjustTimeStep safetyFactor deltaT "
                                          "maxDeltaT writeControl writeInterval logInterval "
                                          "writeFormat writePrecision outputName stopAt endTime)");
        if (control.adjustTimeStep && c.found("deltaT"))
            control.refuse("deltaT", "with adjustTimeStep yes the total-Lagrangian plate takes "
                                     "every step from the stability limits: remove deltaT (or "
                                     "set adjustTimeStep no)");
        if (control.startTime != 0)
            control.refuse("startTime", "the total-Lagrangian plate starts at t = 0");
        if (control.stopAt != io::RunControl::StopAt::EndTime)
            control.refuse("stopAt", "the total-Lagrangian plate runs to endTime (stopAt endTime)");
    }

    // ps: the plate's particles at t = 0 (SolidFixed ones are the clamp).
    TotalLagrangianPlate(ParticleSet<2> ps, const Kernel& kernel,
                         const solid::ElasticMaterial& mat, Real zeta1, Real zeta2)
        : ps_(std::move(ps)), solid_(build(ps_, kernel, mat, zeta1, zeta2)), mat_(mat),
          kernelH_(kernel.h())
    {
    }

    const Solid& solid() const { return solid_; }

    // The tip: mean y, v_y and x of the particles for which 'isTip' holds.
    template <class IsTip>
    Vec<3> tip(const IsTip& isTip) const
    {
        Real y = 0, vy = 0, x = 0;
        int count = 0;
        for (std::size_t i = 0; i < solid_.size(); ++i)
            if (isTip(ps_.id[i]))
            {
                y += solid_.positions()[i][1];
                vy += solid_.velocities()[i][1];
                x += solid_.positions()[i][0];
                ++count;
            }
        return Vec<3>(y / count, vy / count, x / count);
    }

    // Run to endTime or until 'stop' answers a reason.
    template <class IsTip>
    void run(io::CaseFiles& files, const io::RunControl& control, const TimeStepLimits& limits,
             Vec<2> densityBand, const IsTip& isTip, const Monitor& monitor,
             const std::function<std::string()>& stop)
    {
        const auto dir = files.dir();
        io::CsvWriter tipCsv(dir / "postProcessing" / "plateTip.csv",
                             {"time", "tipDisplacement", "tipVelocity", "tipX"}, -1);
        io::CsvWriter energyCsv(dir / "postProcessing" / "solidEnergy.csv",
                                {"time", "step", "deltaT", "mass", "kineticEnergy", "viscousWork",
                                 "energyPlusDissipated", "elasticEnergy", "totalEnergy",
                                 "momentumX", "momentumY"},
                                -1);
        io::VtpWriter writer(dir, control.outputNameOr(files.name()),
                             {control.asciiOutput, control.writePrecision});
        writer.setSmoothingLength(kernelH_);
        Real t = 0, dt = 0;
        long step = 0;
        const auto record = [&]() {
            const Vec<3> s = tip(isTip);
            tipCsv.row({t, s[0], s[1], s[2]});
            const Real K = solid_.kineticEnergy(), U = solid_.strainEnergy();
            Vec<2> P = Vec<2>::Zero();
            Real mass = 0;
            for (std::size_t i = 0; i < solid_.size(); ++i)
            {
                P += ps_.m[i] * solid_.velocities()[i];
                mass += ps_.m[i];
            }
            energyCsv.row({t, Real(step), dt, mass, K, viscousWork_, K + U - viscousWork_, U,
                           K + U, P[0], P[1]});
            monitor(t, step, K + U, s);
        };
        const auto write = [&]() {
            syncParticles();
            writer.write(ps_, t, stressArrays());
        };
        const bool byTime = control.writeControl == io::RunControl::WriteControl::AdjustableRunTime;
        Real nextWrite = control.writeInterval;
        record();
        write();
        std::string reason;
        while (t < control.endTime * (1 - 1e-12))
        {
            Real vmax = 0, amax = 0;
            for (std::size_t i = 0; i < solid_.size(); ++i)
                if (solid_.moves(i))
                {
                    vmax = std::max(vmax, solid_.velocities()[i].norm());
                    amax = std::max(amax, solid_.accelerations()[i].norm());
                }
            dt = control.adjustTimeStep ? control.safetyFactor * limits.stable({vmax, 0, amax})
                                        : control.deltaT;
            if (control.maxDeltaT > 0) dt = std::min(dt, control.maxDeltaT);
            dt = std::min(dt, control.endTime - t);
            if (byTime && control.writeInterval > 0) dt = std::min(dt, nextWrite - t);
            viscousWork_ += dt * solid_.step(dt);
            t += dt;
            ++step;
            checkDensity(densityBand, t);
            record();
            const bool due = byTime ? control.writeInterval > 0 && t >= nextWrite * (1 - 1e-12)
                                    : step % std::max(1L, long(control.writeInterval)) == 0;
            if (due)
            {
                write();
                if (byTime) nextWrite += control.writeInterval;
            }
            if (control.logInterval > 0 && step % control.logInterval == 0)
                std::printf("Step %ld  t = %.6g s  dt = %.4g s  E = %.6g J/m  viscous work "
                            "%.4g J/m\n", step, t, dt, solid_.kineticEnergy() +
                            solid_.strainEnergy(), viscousWork_);
            if (stop && !(reason = stop()).empty()) break;
        }
        if (!(writer.written().back().first == t)) write();
        std::printf("End: t = %.6g s after %ld steps%s%s\n", t, step, reason.empty() ? "" : ": ",
                    reason.c_str());
        std::printf("Wrote %zu time(s) to %s.pvd\n", writer.written().size(),
                    (dir / writer.name()).string().c_str());
    }

    Real viscousWork() const { return viscousWork_; }

private:
    static Solid build(const ParticleSet<2>& ps, const Kernel& kernel,
                       const solid::ElasticMaterial& mat, Real zeta1, Real zeta2)
    {
        std::vector<Vec<2>> X, v;
        std::vector<Real> V0;
        std::vector<char> moves;
        for (std::size_t i = 0; i < ps.realCount(); ++i)
        {
            X.push_back(ps.x[i]);
            v.push_back(ps.v[i]);
            V0.push_back(ps.m[i] / mat.rho0);
            moves.push_back(ps.type[i] == static_cast<int>(ParticleType::Solid));
        }
        Solid::Properties p;
        p.rho0 = mat.rho0;
        p.mu = mat.shearModulus();
        p.lambda = mat.bulkModulus() - 2.0 * p.mu / 3.0;  // plane strain: the 3D Lame constant
        p.zeta1 = zeta1;
        p.zeta2 = zeta2;
        p.c0 = mat.c0();  // the speed terms/ArtificialViscosity uses
        return Solid(X, v, V0, moves, kernel, p);
    }

    // The out-of-plane Cauchy stress of plane strain (F_zz = 1, E_zz = 0): S_zz / det F.
    Real sigmaZZ(std::size_t i) const
    {
        const Tensor<2>& F = solid_.deformationGradient(i);
        const Tensor<2> E = 0.5 * (F.transpose() * F - Tensor<2>::Identity());
        const Real lambda = mat_.bulkModulus() - 2.0 * mat_.shearModulus() / 3.0;
        return lambda * E.trace() / F.determinant();
    }

    void syncParticles()
    {
        for (std::size_t i = 0; i < solid_.size(); ++i)
        {
            ps_.x[i] = solid_.positions()[i];
            ps_.v[i] = solid_.velocities()[i];
            ps_.rho[i] = solid_.density(i);
            ps_.p[i] = -(solid_.cauchyStress(i).trace() + sigmaZZ(i)) / 3.0;
        }
    }

    // The arrays solidArrays writes for the updated-Lagrangian solid.
    std::vector<io::PointArray> stressArrays() const
    {
        const std::size_t n = solid_.size();
        io::PointArray xx{"sigmaXX", 1, {}}, yy{"sigmaYY", 1, {}}, xy{"sigmaXY", 1, {}},
            zz{"sigmaZZ", 1, {}}, vm{"vonMises", 1, {}}, body{"body", 1, {}};
        for (auto* a : {&xx, &yy, &xy, &zz, &vm, &body}) a->values.resize(n);
        for (std::size_t i = 0; i < n; ++i)
        {
            const Tensor<2> s = solid_.cauchyStress(i);
            const Real szz = sigmaZZ(i), mean = (s.trace() + szz) / 3.0;
            const Real d2 = (s - mean * Tensor<2>::Identity()).squaredNorm() +
                            (szz - mean) * (szz - mean);
            xx.values[i] = s(0, 0);
            yy.values[i] = s(1, 1);
            xy.values[i] = s(0, 1);
            zz.values[i] = szz;
            vm.values[i] = std::sqrt(1.5 * d2);
            body.values[i] = 0;
        }
        return {xx, yy, xy, zz, vm, body};
    }

    // The blow-up guard of the updated-Lagrangian run: rho0 / det F within densityBand rho0.
    void checkDensity(const Vec<2>& band, Real t) const
    {
        for (std::size_t i = 0; i < solid_.size(); ++i)
        {
            const Real r = solid_.density(i) / mat_.rho0;
            if (!(r > band[0] && r < band[1]))
                throw FatalError("particle " + std::to_string(ps_.id[i]) + " at t = " + str(t) +
                                 " s has rho / rho0 = " + str(r) + ", outside densityBand (" +
                                 str(band[0]) + " " + str(band[1]) + "): the solid broke up "
                                 "or folded (det F <= 0); a smaller safetyFactor may help");
        }
    }

    ParticleSet<2> ps_;
    Solid solid_;
    solid::ElasticMaterial mat_;
    Real kernelH_ = 0;
    Real viscousWork_ = 0;
};

} // namespace sph::modules
