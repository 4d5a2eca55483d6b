# Benchmarks: programs that print figures (not timed unit tests).
add_subdirectory(stability)

add_executable(channelThroughput channelThroughput.cpp)
target_link_libraries(channelThroughput PRIVATE sph)
set_target_properties(channelThroughput PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
if(SPH_BUILD_TESTS)
    # A tiny smoke run, so the benchmark keeps working; its figures mean nothing.
    add_test(NAME benchmark_smoke COMMAND channelThroughput -steps 5 -repeats 1 -sizes 20 -threads 1,2)
    set_tests_properties(benchmark_smoke PROPERTIES LABELS smoke)
    # The stability sweeps (benchmarks/stability/run) at one or two short points per scene.
    add_test(NAME stability_smoke
             COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/stability/run -quick -work ${CMAKE_CURRENT_BINARY_DIR}/stabilitySmoke)
    set_tests_properties(stability_smoke PROPERTIES LABELS smoke TIMEOUT 60
                         ENVIRONMENT "SPH_BIN=${CMAKE_BINARY_DIR}/bin")
endif()
