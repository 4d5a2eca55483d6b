// runApplication: the frame every sphSuite program shares: parse the command line, print the
// banner, run the body, and turn a FatalError into its message and a non-zero exit code
// (1 for a case error or a blow-up; 2 for anything unexpected), never a crash.
#pragma once

#include "sph/core/FatalError.hpp"
#include "sph/core/Version.hpp"
#include "sph/io/ArgList.hpp"

#include <exception>
#include <filesystem>
#include <functional>
#include <iostream>
#include <omp.h>
#include <string>

namespace sph
{

inline int runApplication(int argc, char** argv, const std::string& program,
                          const std::string& description,
                          const std::function<void(const io::ArgList&)>& body)
{
    try
    {
        io::ArgList args(argc, argv, program, description);
        if (args.helpRequested())
        {
            std::cout << args.usage();
            return 0;
        }
        if (args.versionRequested())
        {
            std::cout << args.versionLine() << "\n";
            return 0;
        }
        std::cout << "/*---------------------------------------------------------------------------*\\\n"
                  << "  sphSuite " << version() << ": smoothed-particle hydrodynamics | " << program
                  << "\n"
                  << "\\*---------------------------------------------------------------------------*/\n"
                  << "Case    : " << std::filesystem::absolute(args.caseDir()).lexically_normal().string()
                  << "\nThreads : " << omp_get_max_threads() << " (OpenMP; set OMP_NUM_THREADS)\n\n";
        body(args);
        return 0;
    }
    catch (const FatalError& e)
    {
        std::cout << std::flush;
        std::cerr << "\n" << e.what() << "\n\n" << program << " exiting\n";
        return 1;
    }
    catch (const std::exception& e)
    {
        std::cout << std::flush;
        std::cerr << "\n--> sphSuite UNEXPECTED ERROR: " << e.what() << "\n\n" << program
                  << " exiting\n";
        return 2;
    }
}

} // namespace sph
