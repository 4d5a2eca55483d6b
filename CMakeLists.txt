cmake_minimum_required(VERSION 3.18)
# C is enabled because FindHDF5 test-compiles a .c file.
project(sphSuite VERSION 0.1 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE)
    set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_CXX_FLAGS_RELEASE "-O3 -DNDEBUG")

option(SPH_NATIVE "Optimise for this machine's CPU (-march=native)" OFF)
option(SPH_BUILD_TESTS "Build the Boost.Test suite" ON)
# AddressSanitizer + UndefinedBehaviorSanitizer build (bin/setup makes one in build-asan/):
# the unit tests and a few short application runs (CTest label 'sanitize') run in it.
option(SPH_SANITIZE "Build with -fsanitize=address,undefined" OFF)

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(VTK REQUIRED COMPONENTS CommonCore CommonDataModel IOXML)
find_package(HDF5 REQUIRED COMPONENTS C)
find_package(OpenMP REQUIRED)

add_compile_options(-Wall -Wextra -Wpedantic)
if(SPH_SANITIZE)
    set(SPH_SANITIZER_FLAGS -fsanitize=address,undefined -fno-sanitize-recover=all
                            -fno-omit-frame-pointer)
    add_compile_options(${SPH_SANITIZER_FLAGS})
    add_link_options(${SPH_SANITIZER_FLAGS})
    # -O1: quick to build, still fast enough; assertions (Eigen's bounds checks) stay on.
    set(CMAKE_CXX_FLAGS_RELEASE "-O1")
endif()
if(SPH_NATIVE)
    add_compile_options(-march=native)
endif()

add_subdirectory(lib)
add_subdirectory(applications)

if(SPH_BUILD_TESTS)
    find_package(Boost REQUIRED COMPONENTS unit_test_framework)
    enable_testing()
    add_subdirectory(tests)
endif()

if(NOT SPH_SANITIZE)
    add_subdirectory(benchmarks)
endif()
