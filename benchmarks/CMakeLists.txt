# Benchmarks: programs that print figures (not timed unit tests).
add_executable(channelThroughput channelThroughput.cpp)
target_link_libraries(channelThroughput PRIVATE sph)
set_target_properties(channelThroughput PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
if(SPH_BUILD_TESTS)
    # A tiny smoke run, so the benchmark keeps working; its figures mean nothing.
    add_test(NAME benchmark_smoke COMMAND channelThroughput -steps 5 -repeats 1 -sizes 20 -threads 1,2)
    set_tests_properties(benchmark_smoke PROPERTIES LABELS smoke)
    # accuracyCost/run -quick: couette at 12 particles across (about 1 s), its CSV row checked
    add_test(NAME accuracyCost_smoke
             COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/accuracyCost/smoke ${CMAKE_CURRENT_BINARY_DIR}/accuracyCostSmoke)
    set_tests_properties(accuracyCost_smoke PROPERTIES LABELS smoke TIMEOUT 60
                         ENVIRONMENT "SPH_BIN=${CMAKE_BINARY_DIR}/bin")
endif()
