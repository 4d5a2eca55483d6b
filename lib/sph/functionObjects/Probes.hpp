// Probes: p, U and rho at fixed points, by the SPH interpolant normalised by the Shepard sum
// (SphInterpolation: over the fluid and boundary particles), as OpenFOAM's 'probes' samples a
// mesh. One CSV per field under postProcessing/<name>/<startTime>/<field>.csv:
//
//   # Probe 0 (0.1 0.05)
//   # Probe 1 (0.2 0.05)
//   time,probe0,probe1                          (U: time,probe0_Ux,probe0_Uy,probe1_Ux,...)
//
// Entry (system/controlDict, functions { probe1 { ... } }):
//   type            probes;
//   fields          (p U rho);                  // any of p U rho
//   probeLocations  ((0.1 0.05) (0.2 0.05));    // [m] inside the scene's domain; 3D: (x y z)
//   particles       fluid;                      // optional: all (default) | fluid
// 'particles all' sums the fluid and the boundary particles, 'particles fluid' the fluid alone.
// A pressure gauge on a wall: the boundary particles carry the wall model's pressure (the
// interface layer keeps rho0, so p0; the wall layers are floored at p0), which an 'all' probe
// within 2h of the wall averages in and reads low. Place the gauge in front of the face and
// sample 'particles fluid', as DualSPHysics 5.0's CaseDambreak example does for this
// experiment's sensors (CaseDambreak_PointsPressure_Correct.txt: 0.0221 m = 1.5 h in front of
// the box face, fluid particles only, against _Incorrect.txt on the face).
// A probe with no particle within the kernel support (a free surface has left it, a hole)
// writes nan; the log says so the first time for each probe.
#pragma once

#include "sph/functionObjects/FunctionObject.hpp"
#include "sph/functionObjects/SphInterpolation.hpp"
#include "sph/io/CsvWriter.hpp"

#include <cstdio>
#include <iostream>
#include <limits>
#include <memory>
#include <optional>

namespace sph::functionObjects
{

template <class View>
class Probes : public FunctionObject
{
public:
    static constexpr int Dim = View::dim;
    using Kernel = typename View::KernelType;

    static std::vector<std::string> keys() { return {"fields", "probeLocations", "particles"}; }

    Probes(const FunctionObjectContext& c, const View& scene)
        : FunctionObject(c), scene_(scene), fields_(readParticleFields(c.dict, "fields")),
          locations_(c.dict.get<std::vector<Vec<Dim>>>("probeLocations")),
          sampled_(readSampled(c.dict)), folder_(c.timeFolder())
    {
        if (locations_.empty()) c.dict.fatal("probeLocations", "'probeLocations' lists no point");
        const auto& box = scene.domain;
        for (std::size_t k = 0; k < locations_.size(); ++k)
            for (int a = 0; a < Dim; ++a)
                if (!(locations_[k][a] >= box.lower[a] && locations_[k][a] <= box.upper[a]))
                    c.dict.fatal("probeLocations", "probe " + std::to_string(k) + " at " +
                                                       pointText(locations_[k]) +
                                                       " is outside the domain " +
                                                       pointText(box.lower) + " - " +
                                                       pointText(box.upper));
        std::vector<std::string> where;
        for (std::size_t k = 0; k < locations_.size(); ++k)
            where.push_back("Probe " + std::to_string(k) + " " + pointText(locations_[k]));
        for (const ParticleField f : fields_)
            files_.push_back(std::make_unique<io::CsvWriter>(folder_ / (fieldName(f) + ".csv"),
                                                             columns(f), -1.0, where));
        warned_.assign(locations_.size(), false);
    }

    std::string summary() const override
    {
        std::string fields;
        for (const ParticleField f : fields_) fields += " " + fieldName(f);
        if (sampled_ == Sampled::Fluid) fields += " (fluid particles)";
        return name() + " (probes): " + std::to_string(locations_.size()) + " point(s), fields" +
               fields + ", " + schedule().describe() + " -> " + folder_.string();
    }

protected:
    void write(const RunState& now) override
    {
        const SphInterpolation<Dim, Kernel> at(scene_.particles, scene_.domain, scene_.kernel,
                                               sampled_);
        const Real nan = std::numeric_limits<Real>::quiet_NaN();
        std::vector<std::vector<double>> rows(fields_.size(), std::vector<double>{now.time});
        for (std::size_t k = 0; k < locations_.size(); ++k)
        {
            const Vec<Dim>& x = locations_[k];
            const bool reached = at.shepardSum(x) > 0;
            if (!reached && !warned_[k])
            {
                std::cout << "probes " << name() << ": probe " << k << " at " << pointText(x)
                          << " has no particle within the kernel support at time " << now.time
                          << ": it writes nan while it has none (said once per probe)\n";
                warned_[k] = true;
            }
            for (std::size_t f = 0; f < fields_.size(); ++f)
            {
                auto& row = rows[f];
                if (fields_[f] == ParticleField::U)
                {
                    const auto u = reached ? at.velocity(x) : std::nullopt;
                    for (int a = 0; a < Dim; ++a) row.push_back(u ? (*u)[a] : nan);
                }
                else
                {
                    const auto& values =
                        fields_[f] == ParticleField::p ? scene_.particles.p : scene_.particles.rho;
                    const auto v = reached ? at.field(values, x) : std::nullopt;
                    row.push_back(v ? *v : nan);
                }
            }
        }
        for (std::size_t f = 0; f < fields_.size(); ++f) files_[f]->row(rows[f]);
    }

private:
    static Sampled readSampled(const io::Dictionary& d)
    {
        if (!d.found("particles")) return Sampled::FluidAndBoundary;
        return d.getWord("particles", {"all", "fluid"}) == "fluid" ? Sampled::Fluid
                                                                   : Sampled::FluidAndBoundary;
    }

    std::vector<std::string> columns(ParticleField f) const
    {
        static const char* axes[] = {"x", "y", "z"};
        std::vector<std::string> c{"time"};
        for (std::size_t k = 0; k < locations_.size(); ++k)
        {
            const std::string probe = "probe" + std::to_string(k);
            if (f != ParticleField::U) c.push_back(probe);
            else
                for (int a = 0; a < Dim; ++a) c.push_back(probe + "_U" + axes[a]);
        }
        return c;
    }

    const View scene_;
    std::vector<ParticleField> fields_;
    std::vector<Vec<Dim>> locations_;
    Sampled sampled_;
    std::filesystem::path folder_;
    std::vector<std::unique_ptr<io::CsvWriter>> files_;
    std::vector<bool> warned_;
};

} // namespace sph::functionObjects
