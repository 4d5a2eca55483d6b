// ductCompare: measures a fluidSPH run of Poiseuille flow in a rectangular duct (tutorials/
// squareDuct) against the analytic series (analytic/RectangularDuct.hpp), from the output
// files. The duct is read from the case: the flow along x (a periodic axis of
// constant/geometryDict, driven by constant/g's x component F), its section the y-z extent of
// the geometry's one fluid region, a box; nu from constant/transportProperties. For every
// written .vtp (the -time selection) it writes a row of
//   <case>/postProcessing/ductErrors.csv   time, steady, maxError, rmsError, meanError,
//                                          transverse, tolerance, pass
// errors relative to the steady centre speed u_c: max and RMS over the fluid particles of
// |u_i - u_exact(y_i, z_i, t)|, the error of the mean speed (flow rate), the largest |v|, |w|.
// A time is 'steady' once the slowest analytic mode is below 1e-3 u_c; the steady times are
// gated by -steadyTolerance (default 0.01), the earlier ones only reported.
// Exit status: 0 every steady time within the gate, 1 one is not (or none is steady), 2 bad input.
#include "sph/analytic/RectangularDuct.hpp"
#include "sph/core/FatalError.hpp"
#include "sph/geometry/GeometryDict.hpp"
#include "sph/io/ArgList.hpp"
#include "sph/io/CaseFiles.hpp"
#include "sph/io/CsvWriter.hpp"
#include "sph/io/PvdReader.hpp"

#include <vtkDataArray.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <string>

namespace fs = std::filesystem;
using namespace sph;

namespace
{

struct Duct
{
    double y0 = 0, z0 = 0, a = 0, b = 0;  // the section [y0, y0 + a] x [z0, z0 + b]
    double F = 0, nu = 0;

    double exact(double y, double z, double t) const
    {
        return analytic::ductVelocity(y - y0, z - z0, t, a, b, F, nu);
    }
    double centreSpeed() const { return analytic::ductVelocity(0.5 * a, 0.5 * b, a, b, F, nu); }
    // The slowest mode (m = n = 1) below 1e-3 of the centre speed.
    double steadyTime() const
    {
        const double lambda = M_PI * M_PI * (1 / (a * a) + 1 / (b * b));
        const double amplitude = 16 * F / (nu * M_PI * M_PI * lambda);
        return std::log(amplitude / (1e-3 * centreSpeed())) / (nu * lambda);
    }
};

Duct readDuct(io::CaseFiles& files)
{
    Duct d;
    const auto geometry = geometry::GeometryDict::read(files.dir());
    const auto& dict = geometry.dict();
    if (geometry.dimensions() != 3) dict.fatal("dimensions", "ductCompare measures a 3D duct");
    bool alongX = false;
    for (const auto& p : geometry.periodicAxes()) alongX = alongX || p.axis == 0;
    if (!alongX) dict.fatal("periodic", "ductCompare needs the duct periodic along x");
    const auto& regions = dict.subDict("regions");
    std::string fluid;
    for (const auto& name : regions.keys())
        if (regions.subDict(name).get<std::string>("type") == "fluid")
        {
            if (!fluid.empty())
                regions.fatal(name, "ductCompare needs one fluid region (also '" + fluid + "')");
            fluid = name;
        }
    if (fluid.empty()) dict.fatal("regions", "no fluid region");
    const auto& region = regions.subDict(fluid);
    if (!region.found("box"))
        region.fatal("type", "ductCompare needs the fluid region '" + fluid + "' to be a box");
    const auto lo = region.subDict("box").get<Vec<3>>("min");
    const auto hi = region.subDict("box").get<Vec<3>>("max");
    d.y0 = lo[1], d.z0 = lo[2], d.a = hi[1] - lo[1], d.b = hi[2] - lo[2];
    const auto& g = files.dict("constant/g");
    const auto gravity = g.get<Vec<3>>("value");
    d.F = gravity[0];
    if (!(d.F > 0) || gravity[1] != 0 || gravity[2] != 0)
        g.fatal("value", "ductCompare needs the body force along +x only: (F 0 0), F > 0");
    d.nu = files.dict("constant/transportProperties").getPositive("nu");
    return d;
}

} // namespace

int main(int argc, char** argv)
{
    try
    {
        io::ArgSpec spec;
        spec.timeSelection = true;
        spec.options = {{"steadyTolerance", "VALUE", "gate of the steady times (default 0.01)"}};
        const io::ArgList args(argc, argv, "ductCompare",
                               "Compares the velocity of a fluidSPH square-duct case (its .pvd "
                               "output at the -time\nselection, default all) with the analytic "
                               "series of the rectangular duct.\nExit status: 0 every steady "
                               "time passes, 1 one fails or none is steady, 2 bad input.",
                               spec);
        if (args.printedHelpOrVersion()) return 0;
        const fs::path caseDir = args.caseDir();
        const double tolerance = args.optionNumber("steadyTolerance", 0.01);
        io::CaseFiles files(caseDir);
        const Duct duct = readDuct(files);
        const double uc = duct.centreSpeed(), tSteady = duct.steadyTime();
        const double meanExact = analytic::ductMeanVelocity(duct.a, duct.b, duct.F, duct.nu);

        const fs::path pvd = io::casePvd(caseDir);
        const auto entries = io::readPvd(pvd);
        io::CsvWriter csv(caseDir / "postProcessing" / "ductErrors.csv",
                          {"time", "steady", "maxError", "rmsError", "meanError", "transverse",
                           "tolerance", "pass"});
        std::printf("Duct %g x %g m, F %g m/s^2, nu %g m^2/s: centre speed %g m/s, mean/centre "
                    "%.5f; steady from t = %.3g s\n",
                    duct.a, duct.b, duct.F, duct.nu, uc, meanExact / uc, tSteady);
        std::printf("%10s %8s %11s %11s %11s %11s %s\n", "time", "regime", "maxError",
                    "rmsError", "meanError", "transverse", "result");
        bool allPass = true;
        int steadyTimes = 0;
        for (const std::size_t k : args.selectTimes(io::pvdTimes(entries), pvd.string()))
        {
            const double t = entries[k].time;
            if (t <= 0) continue;
            const auto poly = io::readVtp(entries[k].file);
            vtkDataArray* U = poly->GetPointData()->GetArray("U");
            vtkDataArray* type = poly->GetPointData()->GetArray("type");
            if (!U || !type)
                throw FatalError(entries[k].file.string(), 0, "", "no U or type array");
            double maxErr = 0, sum2 = 0, sumU = 0, transverse = 0, sumExact = 0;
            std::size_t n = 0;
            for (vtkIdType i = 0; i < poly->GetNumberOfPoints(); ++i)
            {
                if (type->GetComponent(i, 0) != 0) continue;  // fluid only
                double x[3];
                poly->GetPoint(i, x);
                const double u = U->GetComponent(i, 0), exact = duct.exact(x[1], x[2], t);
                const double e = std::abs(u - exact) / uc;
                maxErr = std::max(maxErr, e);
                sum2 += e * e;
                sumU += u;
                sumExact += exact;
                transverse = std::max({transverse, std::abs(U->GetComponent(i, 1)) / uc,
                                       std::abs(U->GetComponent(i, 2)) / uc});
                ++n;
            }
            if (n == 0) throw FatalError(entries[k].file.string(), 0, "", "no fluid particle");
            // The mean error: the particles' mean against the series' mean at the same points
            // (at steady state the section's mean to the lattice's midpoint rule).
            const double meanErr = (sumU - sumExact) / (n * uc);
            const bool steady = t >= tSteady;
            const bool pass = !steady || (maxErr <= tolerance && std::isfinite(maxErr));
            allPass = allPass && pass;
            steadyTimes += steady;
            csv.row({t, double(steady), maxErr, std::sqrt(sum2 / n), meanErr, transverse,
                     tolerance, double(pass)});
            std::printf("%10.4g %8s %11.4e %11.4e %11.4e %11.4e %s\n", t,
                        steady ? "steady" : "start-up", maxErr, std::sqrt(sum2 / n), meanErr,
                        transverse, steady ? (pass ? "pass" : "FAIL") : "-");
        }
        if (steadyTimes == 0)
        {
            std::printf("FAILED: no written time is steady (t >= %.3g s)\n", tSteady);
            return 1;
        }
        std::printf("%s: the steady times' max error %s %g of the centre speed\n",
                    allPass ? "PASSED" : "FAILED", allPass ? "within" : "beyond", tolerance);
        return allPass ? 0 : 1;
    }
    catch (const FatalError& e)
    {
        std::cerr << e.what() << "\n";
        return 2;
    }
}
