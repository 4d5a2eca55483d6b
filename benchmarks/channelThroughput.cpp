// channelThroughput: particle-steps per second of the poiseuilleSPH physics (continuity,
// pressure, Morris viscosity, body force, ghost walls, predictor-corrector: two force
// evaluations per step) on channels of growing size, on 1 and 2 OpenMP threads.
// Each configuration is run 'repeats' times; the median wall time is reported.
//
//   channelThroughput [-steps 200] [-repeats 3] [-sizes 20,40,80,160,320] [-threads 1,2]
// 'sizes' are particles across the channel; the channel is as long as it is wide
// (N x N particles), so the largest default case has 102,400 fluid particles.
#include "../applications/poiseuilleSPH/PoiseuilleModel.hpp"

#include "modules/channelFlow/ChannelParameters.hpp"
#include "sph/scene/FluidScene.hpp"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <omp.h>
#include <sstream>
#include <string>
#include <unistd.h>
#include <vector>

using namespace sph;

namespace
{

// The seed's Poiseuille physics only: the tutorial's terms (poiseuilleSPH also lists optional
// terms, off in its tutorial) with mirror-ghost walls, so the figures stay those of the seed's
// scheme and comparable from stop to stop.
struct ScalingModel : PoiseuilleModel
{
    using Terms = terms::TermList<terms::ContinuityEquation, terms::PressureGradient,
                                  terms::MorrisViscosity, terms::BodyForce<2>>;
    using Boundary = boundary::GhostWalls<2>;
};
std::vector<int> parseList(const std::string& s)
{
    std::vector<int> out;
    std::stringstream in(s);
    std::string item;
    while (std::getline(in, item, ','))
        if (!item.empty()) out.push_back(std::atoi(item.c_str()));
    return out;
}

// Resident memory of this process [bytes] (/proc/self/statm).
double residentBytes()
{
    long pages = 0, resident = 0;
    if (FILE* f = std::fopen("/proc/self/statm", "r"))
    {
        if (std::fscanf(f, "%ld %ld", &pages, &resident) != 2) resident = 0;
        std::fclose(f);
    }
    return double(resident) * double(sysconf(_SC_PAGESIZE));
}

// Wall seconds of 'steps' steps of a Poiseuille channel N particles across and N along;
// 'bytes': the memory the scene and integrator hold at the end (resident growth over the run).
double runOnce(int N, int steps, std::size_t& particles, std::size_t& ghosts, double& bytes)
{
    const double before = residentBytes();
    modules::ChannelParameters ch;
    ch.width = 4e-3;
    ch.length = 4e-3;
    ch.dx = ch.width / N;
    ch.layersAcross = N;
    ch.layersAlong = N;
    ch.bodyForce = Vec<2>(6.25e-3, 0.0);  // Re 50
    const double rho0 = 1000, nu = 1e-6, c0 = 0.125, h = 1.3 * ch.dx;
    auto ps = ch.particles(rho0);
    // A developed parabolic profile, so particles really move and re-sort.
    for (std::size_t i = 0; i < ps.realCount(); ++i)
        ps.v[i][0] = ch.bodyForce[0] / (2 * nu) * ps.x[i][1] * (ch.width - ps.x[i][1]);
    ScalingModel::Terms terms(terms::ContinuityEquation{}, terms::PressureGradient{},
                                 terms::MorrisViscosity(rho0 * nu, h),
                                 terms::BodyForce<2>(ch.bodyForce));
    FluidScene<ScalingModel> scene(std::move(ps), ch.domain(), kernels::CubicSpline<2>(h),
                                      eos::Tait(rho0, c0, 7, 0), terms,
                                      ch.walls(boundary::GhostWalls<2>::GhostVelocity::Kinematic));
    scene.sortByCell();
    ScalingModel::Integrator integrator;
    const double dt = 0.25 * h / (c0 + 0.0125);
    const auto t0 = std::chrono::steady_clock::now();
    for (int s = 0; s < steps; ++s)
    {
        integrator.step(scene, s * dt, dt);
        if ((s + 1) % 100 == 0) scene.sortByCell();
    }
    const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    bytes = residentBytes() - before;
    particles = scene.particles().realCount();
    scene.computeRates(steps * dt);  // untimed: only to count the ghosts of the final state
    ghosts = scene.particles().ghostCount();
    return wall;
}
} // namespace

int main(int argc, char** argv)
{
    int steps = 200, repeats = 3;
    std::vector<int> sizes{20, 40, 80, 160, 320}, threads{1, 2};
    for (int k = 1; k + 1 < argc; k += 2)
    {
        const std::string a = argv[k];
        if (a == "-steps") steps = std::atoi(argv[k + 1]);
        else if (a == "-repeats") repeats = std::atoi(argv[k + 1]);
        else if (a == "-sizes") sizes = parseList(argv[k + 1]);
        else if (a == "-threads") threads = parseList(argv[k + 1]);
        else
        {
            std::fprintf(stderr, "unknown option %s\n", a.c_str());
            return 2;
        }
    }
    if (steps < 1 || repeats < 1 || sizes.empty() || threads.empty())
    {
        std::fprintf(stderr, "steps, repeats, sizes and threads must be positive\n");
        return 2;
    }
    std::printf("# poiseuilleSPH physics, %d steps (2 force evaluations each), median of %d runs\n",
                steps, repeats);
    std::printf("# bytes/particle: resident memory the run added, over real particles (ghosts and\n"
                "# integrator included); efficiency: wall(1 thread) / (threads x wall), same size\n");
    std::printf("%10s %8s %8s %7s %12s %16s %14s %14s %10s\n", "particles", "ghosts", "threads",
                "steps", "wallSeconds", "particleSteps/s", "ns/particleStep", "bytes/particle",
                "efficiency");
    for (int n : sizes)
    {
        double oneThread = 0;
        for (int t : threads)
        {
            omp_set_num_threads(t);
            std::vector<double> walls;
            std::size_t particles = 0, ghosts = 0;
            double bytes = 0, maxBytes = 0;
            for (int r = 0; r < repeats; ++r)
            {
                walls.push_back(runOnce(n, steps, particles, ghosts, bytes));
                maxBytes = std::max(maxBytes, bytes);
            }
            std::sort(walls.begin(), walls.end());
            const double median = walls[walls.size() / 2];
            const double rate = double(particles) * steps / median;
            if (t == 1) oneThread = median;
            char efficiency[16] = "-";
            if (t > 1 && oneThread > 0)
                std::snprintf(efficiency, sizeof efficiency, "%.2f", oneThread / (t * median));
            std::printf("%10zu %8zu %8d %7d %12.4f %16.4g %14.1f %14.0f %10s\n", particles, ghosts,
                        t, steps, median, rate, 1e9 / rate, maxBytes / double(particles),
                        efficiency);
            std::fflush(stdout);
        }
    }
    return 0;
}
