// runModule<Module>: the main() of every application. An application is a Model (the physics it
// is compiled with) and a solver module of applications/modules/<scene>/ (what the scene does),
// a class whose stages read in order, as an OpenFOAM solver module's do:
//   Module(files, program, args, ...)  read and check the case: every dictionary, before any
//                                      output is touched;
//   setUp()                            build the particles, walls and terms; log the set-up;
//   run()                              the time loop with its monitors;
//   postProcess()                      what is measured once the run has ended (a summary, a
//                                      final sample).
// A module without one of the stages does not compile (the call below names it). The frame around
// them (command line, banner, a FatalError's message and exit status 1) is runApplication's; the
// case folder is locked for the whole run (io::CaseLock: a second run of it is refused).
#pragma once

#include "sph/io/ArgList.hpp"
#include "sph/io/CaseFiles.hpp"
#include "sph/io/CaseLock.hpp"
#include "sph/scene/Application.hpp"

#include <iostream>
#include <string>

namespace sph::setups
{

// 'extra': what the application passes on to the module's constructor (e.g. the channel's drive).
template <class Module, class... Extra>
int runModule(int argc, char** argv, const std::string& program, const std::string& description,
              const Extra&... extra)
{
    return runApplication(argc, argv, program, description, [&](const io::ArgList& args) {
        const io::CaseLock lock(args.caseDir(), program, std::cout);
        io::CaseFiles files(args.caseDir());
        Module module(files, program, args, extra...);
        module.setUp();
        module.run();
        module.postProcess();
    });
}

} // namespace sph::setups
