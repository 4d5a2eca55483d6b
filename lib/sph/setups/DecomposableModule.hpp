// setups::runDecomposableModule<Module>: the main() of an application that can run decomposed
// (parallel/). Without
// -parallel it is setups::runModule (the serial run, unchanged). With -parallel (under
// mpirun -np N) every process reads the case and builds the scene; the module distributes it
// (readDecomposition, distributeScene) and runs its time loop with its output gathered
// on rank 0 (parallel/GatheredOutput.hpp). Rank 0 alone prints the log, locks the case and
// writes; the other processes' standard output goes to /dev/null.
//
// Errors are reported once: a bad case fails on every process alike, rank 0 prints it and
// every process exits 1 (the others quietly, two seconds later, so that rank 0's exit ends the
// job and its message is printed: a blow-up, a stop signal or a function object's error that
// rank 0 reports reaches them as ReportedByMaster). An error met by one process other than rank 0
// (rank 0 waiting in a collective call) is printed by that process, prefixed with its rank,
// two seconds later, unless rank 0's exit has ended the job first; mpirun then ends the job.
//
// Usage (system/decomposeParDict: parallel/Decomposition.hpp):
//   mpirun -np 3 damBreakSPH -parallel -case DIR
#pragma once

#include "sph/core/FatalError.hpp"
#include "sph/io/ArgList.hpp"
#include "sph/io/CaseFiles.hpp"
#include "sph/io/CaseLock.hpp"
#include "sph/parallel/Communicator.hpp"
#include "sph/parallel/Decomposition.hpp"
#include "sph/parallel/GatheredOutput.hpp"
#include "sph/scene/Application.hpp"
#include "sph/setups/RunSettings.hpp"
#include "sph/setups/SolverModule.hpp"

#include <chrono>
#include <cstdio>
#include <cstring>
#include <iostream>
#include <optional>
#include <string>
#include <thread>

namespace sph::setups
{

// system/decomposeParDict for a 'dim'-dimensional run on this job's processes.
inline parallel::Decomposition readDecomposition(io::CaseFiles& files, int dim)
{
    const parallel::Communicator& comm = parallel::Communicator::world();
    return parallel::Decomposition::read(files.dict("system/decomposeParDict"), dim, comm.size());
}

// -parallel, at set-up: every process built the whole set; each keeps its own cells' particles
// (Scene::distributeOver), and the log names the decomposition and each process's count.
template <class Scene>
void distributeScene(Scene& scene, typename Scene::Distribution& distribution)
{
    scene.distributeOver(distribution);
    std::string counts;
    for (long n : distribution.communicator().allGather(
             static_cast<long>(scene.particles().realCount())))
        counts += " " + std::to_string(n);
    std::printf("Decomposition: %s; particles per process:%s\n",
                distribution.decomposition().summary().c_str(), counts.c_str());
}

// The same, making the distribution over all processes for 'decomposition' first.
template <class Scene>
void distributeScene(Scene& scene, const parallel::Decomposition& decomposition,
                     std::optional<typename Scene::Distribution>& distribution)
{
    distribution.emplace(parallel::Communicator::world(), decomposition);
    distributeScene(scene, *distribution);
}

template <class Module, class... Extra>
int runDecomposableModule(int argc, char** argv, const std::string& program,
                          const std::string& description, const Extra&... extra)
{
    io::ArgList::allowParallel();
    bool parallel = false;
    for (int k = 1; k < argc; ++k) parallel = parallel || std::strcmp(argv[k], "-parallel") == 0;
    if (!parallel) return runModule<Module>(argc, argv, program, description, extra...);

    try
    {
        parallel::Communicator::initialise(argc, argv);
    }
    catch (const FatalError& e)
    {
        std::cerr << "\n" << e.what() << "\n\n" << program << " exiting\n";
        return 1;
    }
    const parallel::Communicator& comm = parallel::Communicator::world();
    const auto body = [&](const io::ArgList& args) {
        std::optional<io::CaseLock> lock;
        if (comm.master()) lock.emplace(args.caseDir(), program, std::cout);
        std::printf("Processes: %d (MPI, -parallel)\n", comm.size());
        io::CaseFiles files(args.caseDir());
        Module module(files, program, args, extra...);
        module.setUp();
        module.run();
        module.postProcess();
    };
    if (comm.master())
    {
        const int status = runApplication(argc, argv, program, description, body);
        if (status != 0) return status;  // mpirun ends the others, waiting in collective calls
        parallel::Communicator::finalise();
        return 0;
    }
    if (!std::freopen("/dev/null", "w", stdout)) return 1;
    try
    {
        const io::ArgList args(argc, argv, program, description);
        if (!args.helpRequested() && !args.versionRequested()) body(args);
        parallel::Communicator::finalise();
        return 0;
    }
    catch (const parallel::ReportedByMaster&)
    {
        // Rank 0 is printing why; an earlier exit here would have mpirun end the job first.
        std::this_thread::sleep_for(std::chrono::seconds(2));
        return 1;
    }
    catch (const std::exception& e)
    {
        std::this_thread::sleep_for(std::chrono::seconds(2));
        std::cerr << "\n[process " << comm.rank() << "] " << e.what() << "\n\n"
                  << program << " exiting\n";
        comm.abort(1);
    }
}

} // namespace sph::setups
