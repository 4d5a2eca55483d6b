# The dictionary fuzzer, a project of its own (clang with libFuzzer, ASan and UBSan; only the
# parser's sources). Configured by bin/setup into build-fuzz/:
#   CXX=clang++ cmake -S tests/fuzz -B build-fuzz && cmake --build build-fuzz
cmake_minimum_required(VERSION 3.18)
project(sphFuzz LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "the fuzzer needs clang (libFuzzer): CXX=clang++ cmake -S tests/fuzz ...")
endif()
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
set(top ${CMAKE_CURRENT_SOURCE_DIR}/../..)
add_executable(fuzzDictionary fuzzDictionary.cpp ${top}/lib/sph/io/Dictionary.cpp
               ${top}/lib/sph/io/RunControl.cpp ${top}/lib/sph/core/FatalError.cpp)
target_include_directories(fuzzDictionary PRIVATE ${top}/lib)
target_link_libraries(fuzzDictionary PRIVATE Eigen3::Eigen)
set(flags -g -O1 -fno-omit-frame-pointer -fsanitize=fuzzer,address,undefined
          -fno-sanitize-recover=all)
target_compile_options(fuzzDictionary PRIVATE ${flags})
target_link_options(fuzzDictionary PRIVATE ${flags})
