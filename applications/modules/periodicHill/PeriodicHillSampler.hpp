// PeriodicHillSampler: what the periodic-hill literature compares, sampled from the particles by
// SPH interpolation (SphInterpolation: seed eq. (1) with Shepard normalisation), written by the
// function object 'hillSample' of periodicHillSPH (HillSample below; its default entry 'sample':
// at every write time and the final state) as <case>/postProcessing/<name>/<time>/, so
// postProcessing/sample/<time>/:
//   profiles.csv      xh,yh,u,v: u/U_b and v/U_b on vertical lines at the ten stations x/h =
//                     0.05 0.5 1 2 3 4 5 6 7 8, 'profilePoints' points uniformly from the lower
//                     wall to the top wall (the wall points are the no-slip values 0), the same
//                     lines and format as the OpenFOAM reference (validation/periodicHill);
//   lowerWall.csv     xh,yh,ut,tauw: (at the wall point x/h, y_w/h) the tangential velocity u_t/U_b at the normal distance
//                     'wallDistance' dx above the lower wall at 'wallStations' stations, and the
//                     wall shear it implies, tau_w/(rho U_b^2) ~ nu u_t / (delta U_b^2);
//   separation.csv    separationXh,reattachmentXh: where u_t changes sign, + to - after the
//                     crest and back (linear interpolation between stations).
// The crest bulk velocity (mean u over the crest section, y from h to 3.035h) is measured the
// same way for the run's monitor.
//
// Usage (constant/periodicHillProperties):
//   sampling { profilePoints 101; wallStations 360; wallDistance 1; }
// and, to sample at other times or not at all (system/controlDict):
//   functions { sample { type hillSample; writeInterval 2; } }   // or: enabled no;
#pragma once

#include "sph/core/Format.hpp"
#include "sph/functionObjects/FunctionObject.hpp"
#include "sph/functionObjects/SphInterpolation.hpp"
#include "modules/periodicHill/HillProfile.hpp"
#include "sph/io/CsvWriter.hpp"

#include <array>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <optional>
#include <vector>

namespace sph::modules
{

struct SeparationPoints
{
    std::optional<Real> separation, reattachment;  // in units of h
};

// The primary recirculation bubble: separation is the first + to - sign change of the near-wall
// velocity downstream of the crest, reattachment the last - to + change, after which the flow
// stays attached up to the next crest. (Taking the last, not the next, change keeps sampling
// noise where the velocity inside the bubble is close to 0 from ending the bubble early.)
// 'xh' ascending over one period from the crest.
inline SeparationPoints findSeparation(const std::vector<Real>& xh, const std::vector<Real>& ut)
{
    SeparationPoints s;
    const auto crossing = [&](std::size_t k) {
        return xh[k] + (xh[k + 1] - xh[k]) * ut[k] / (ut[k] - ut[k + 1]);
    };
    std::size_t first = 0;
    for (; first + 1 < xh.size(); ++first)
        if (ut[first] > 0 && ut[first + 1] <= 0)
        {
            s.separation = crossing(first);
            break;
        }
    for (std::size_t k = xh.size() - 1; s.separation && k-- > first + 1;)
        if (ut[k] < 0 && ut[k + 1] >= 0)
        {
            s.reattachment = crossing(k);
            break;
        }
    return s;
}

struct HillSamplingSettings
{
    int profilePoints = 101;
    int wallStations = 360;
    Real wallDistance = 1.0;  // in dx
};

template <class Kernel>
class PeriodicHillSampler
{
public:
    static constexpr std::array<Real, 10> stations{0.05, 0.5, 1, 2, 3, 4, 5, 6, 7, 8};

    PeriodicHillSampler(HillProfile hill, Real bulkVelocity, Real nu, Real dx,
                        HillSamplingSettings settings)
        : hill_(hill), ub_(bulkVelocity), nu_(nu), dx_(dx), s_(settings)
    {
    }
    Real bulkVelocity() const { return ub_; }

    // Mean u over the crest section x = 0, y from h to 3.035h (trapezoidal rule).
    Real crestBulkVelocity(const functionObjects::SphInterpolation<2, Kernel>& probe) const
    {
        const Real y0 = hill_.height(0.0), y1 = hill_.top();
        const int n = s_.profilePoints - 1;
        Real sum = 0;
        for (int k = 1; k < n; ++k)  // the wall ends contribute u = 0
        {
            const auto u = probe.velocity(Vec<2>(0.0, y0 + (y1 - y0) * k / n));
            sum += u ? (*u)[0] : 0.0;
        }
        return sum / n;
    }

    // Write the three files into the folder 'dir'; returns the separation points found.
    SeparationPoints write(const functionObjects::SphInterpolation<2, Kernel>& probe,
                           const std::filesystem::path& dir) const
    {
        const Real h = hill_.hillHeight();
        {
            io::CsvWriter csv(dir / "profiles.csv", {"xh", "yh", "u", "v"});
            for (Real xs : stations)
            {
                const Real x = xs * h, yw = hill_.height(x), yt = hill_.top();
                const int n = s_.profilePoints - 1;
                for (int k = 0; k <= n; ++k)
                {
                    const Real y = yw + (yt - yw) * k / n;
                    Vec<2> u = Vec<2>::Zero();
                    if (k > 0 && k < n)
                        if (const auto v = probe.velocity(Vec<2>(x, y))) u = *v;
                    csv.row({xs, y / h, u[0] / ub_, u[1] / ub_});
                }
            }
        }
        std::vector<Real> xh, ut;
        {
            io::CsvWriter csv(dir / "lowerWall.csv", {"xh", "yh", "ut", "tauw"});
            const Real delta = s_.wallDistance * dx_;
            for (int k = 0; k < s_.wallStations; ++k)
            {
                const Real x = hill_.length() * (k + 0.5) / s_.wallStations;
                const Real slope = hill_.slope(x);
                const Vec<2> tangent = Vec<2>(1.0, slope).normalized();
                const Vec<2> normal(-tangent[1], tangent[0]);
                const Vec<2> probeAt = Vec<2>(x, hill_.height(x)) + delta * normal;
                const auto u = probe.velocity(probeAt);
                const Real t = u ? u->dot(tangent) / ub_ : 0.0;
                xh.push_back(x / h);
                ut.push_back(t);
                csv.row({x / h, hill_.height(x) / h, t, nu_ * t / (delta * ub_)});
            }
        }
        const auto points = findSeparation(xh, ut);
        io::CsvWriter csv(dir / "separation.csv", {"separationXh", "reattachmentXh"});
        csv.row({points.separation.value_or(NAN), points.reattachment.value_or(NAN)});
        return points;
    }

private:
    HillProfile hill_;
    Real ub_, nu_, dx_;
    HillSamplingSettings s_;
};

// The function object 'hillSample': the sampler's files at every writeInterval-th write time
// by default (and the final state), in <case>/postProcessing/<name>/<time>/, with a line in the
// log. Nothing of the run reads them (the steady-state test has its own samples), so a case
// may sample at other times or switch it off.
template <class View>
class HillSample : public functionObjects::FunctionObject
{
public:
    using Sampler = PeriodicHillSampler<typename View::KernelType>;

    static std::vector<std::string> keys() { return {}; }

    HillSample(const functionObjects::FunctionObjectContext& c, const View& scene,
               const Sampler& sampler)
        : FunctionObject(c, "writeTime", 1), scene_(scene), sampler_(sampler),
          dir_(c.caseDir / "postProcessing" / c.name)
    {
    }

    std::string summary() const override
    {
        return name() + " (hillSample): velocity profiles, lower-wall shear, separation, " +
               schedule().describe() + " -> " + (dir_ / "<time>").string();
    }

protected:
    void write(const functionObjects::RunState& now) override
    {
        const functionObjects::SphInterpolation<2, typename View::KernelType> probe(
            scene_.particles, scene_.domain, scene_.kernel);
        const auto s = sampler_.write(probe, dir_ / str(now.time));
        std::printf("Sampled : time %g: lower-wall separation x/h = %s, reattachment x/h = %s, "
                    "crest bulk velocity %.5g U_b\n",
                    now.time, s.separation ? str(*s.separation).c_str() : "none",
                    s.reattachment ? str(*s.reattachment).c_str() : "none",
                    sampler_.crestBulkVelocity(probe) / sampler_.bulkVelocity());
    }

private:
    View scene_;
    const Sampler& sampler_;
    std::filesystem::path dir_;
};

} // namespace sph::modules
