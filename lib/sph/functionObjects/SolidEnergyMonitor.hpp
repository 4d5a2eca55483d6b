// SolidEnergyMonitor: the global balance of an elastic-solid run, one row per step by default,
// in <case>/postProcessing/solidEnergy.csv:
//   kineticEnergy      sum m |v|^2 / 2
//   volumetricEnergy   sum m c0^2 (ln(rho/rho0) + rho0/rho - 1)   (compression work of eq. 12)
//   shearEnergy        sum m S:S / (4 mu rho)   (S:S with the plane-strain S_zz in 2D)
//   elasticEnergy      their sum, the elastic strain energy;  totalEnergy = kinetic + elastic
//   momentumX, momentumY   sum m v (conserved to round-off by the antisymmetric pair terms)
//   angularMomentum    sum m (x v_y - y v_x) about the origin
//   maxSpeed, rhoMin, rhoMax, pMin, pMax, maxVonMises (sqrt(3/2 S:S))
// Fixed (clamp) particles count in the energies (their density and stress change) but have v = 0.
#pragma once

#include "sph/functionObjects/FunctionObject.hpp"
#include "sph/io/CsvWriter.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <functional>
#include <limits>

namespace sph::functionObjects
{

struct SolidEnergy
{
    Real mass = 0, kinetic = 0, volumetric = 0, shear = 0, angularMomentum = 0, maxSpeed = 0;
    Vec<2> momentum = Vec<2>::Zero();
    Real rhoMin = std::numeric_limits<Real>::max(), rhoMax = std::numeric_limits<Real>::lowest();
    Real pMin = std::numeric_limits<Real>::max(), pMax = std::numeric_limits<Real>::lowest();
    Real maxVonMises = 0;

    Real elastic() const { return volumetric + shear; }
    Real total() const { return kinetic + elastic(); }

    template <class Scene>
    static SolidEnergy of(const Scene& scene, Real shearModulus)
    {
        SolidEnergy e;
        const auto& ps = scene.particles();
        for (std::size_t i = 0; i < ps.realCount(); ++i)
        {
            const Real m = ps.m[i], rho = ps.rho[i];
            const Vec<2>& v = ps.v[i];
            const Real ss = scene.deviatoricSquared(i);
            e.mass += m;
            e.kinetic += 0.5 * m * v.squaredNorm();
            e.volumetric += m * scene.eos().energyPerMass(rho);
            e.shear += m * ss / (4.0 * shearModulus * rho);
            e.momentum += m * v;
            e.angularMomentum += m * (ps.x[i][0] * v[1] - ps.x[i][1] * v[0]);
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

// The function object 'solidEnergy' (on by default in every solid application: an entry
// 'solidEnergy { type solidEnergy; enabled no; }' switches it off, writeControl and
// writeInterval thin it out). It writes postProcessing/<name>.csv, one file for the whole run: a
// restart keeps the rows up to the restart time and appends (CsvWriter's resumeAfter). The
// energies come from 'energies' (the run computes them once a step for this file and for the
// application's own monitors).
class SolidEnergyMonitor : public FunctionObject
{
public:
    static std::vector<std::string> keys() { return {}; }

    SolidEnergyMonitor(const FunctionObjectContext& c, std::function<SolidEnergy()> energies)
        : FunctionObject(c),
          csv_(c.caseDir / "postProcessing" / (c.name + ".csv"),
               {"time", "step", "deltaT", "mass", "kineticEnergy", "volumetricEnergy",
                "shearEnergy", "elasticEnergy", "totalEnergy", "momentumX", "momentumY",
                "angularMomentum", "maxSpeed", "rhoMin", "rhoMax", "pMin", "pMax",
                "maxVonMises"},
               c.resumeAfter),
          energies_(std::move(energies))
    {
    }

    std::string summary() const override
    {
        return name() + " (solidEnergy): kinetic and elastic energy, momentum, ranges, " +
               schedule().describe() + " -> " + csv_.path().string();
    }

protected:
    void write(const RunState& now) override
    {
        const SolidEnergy e = energies_();
        csv_.row({now.time, double(now.step), now.deltaT, e.mass, e.kinetic, e.volumetric,
                  e.shear, e.elastic(), e.total(), e.momentum[0], e.momentum[1],
                  e.angularMomentum, e.maxSpeed, e.rhoMin, e.rhoMax, e.pMin, e.pMax,
                  e.maxVonMises});
    }

private:
    io::CsvWriter csv_;
    std::function<SolidEnergy()> energies_;
};

} // namespace sph::functionObjects
