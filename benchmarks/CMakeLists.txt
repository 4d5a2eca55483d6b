# Benchmarks: programs that print figures (not timed unit tests).
add_subdirectory(stability)

# The MPI decomposition past this machine: halo and message sizes counted for 2-1024 processes,
# the efficiency from a stated interconnect model (parallelModel/parallelModel.cpp).
add_executable(parallelModel parallelModel/parallelModel.cpp)
target_link_libraries(parallelModel PRIVATE sph)
set_target_properties(parallelModel PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)

add_executable(channelThroughput channelThroughput.cpp)
target_link_libraries(channelThroughput PRIVATE sphModules)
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
    # accuracyCost/run -quick: couette at 12 particles across (about 1 s), its CSV row checked
    add_test(NAME accuracyCost_smoke
             COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/accuracyCost/smoke ${CMAKE_CURRENT_BINARY_DIR}/accuracyCostSmoke)
    set_tests_properties(accuracyCost_smoke PROPERTIES LABELS smoke TIMEOUT 60
                         ENVIRONMENT "SPH_BIN=${CMAKE_BINARY_DIR}/bin")
endif()
if(SPH_BUILD_TESTS)
    # modelCost on the couette tutorial, one run a variant: the table must list the Model's terms
    # and the fields it allocates (the log's "Memory" line), with a finite cost per particle-step.
    add_test(NAME modelCost_smoke
             COMMAND bash -c "rm -rf modelCost && ${CMAKE_CURRENT_SOURCE_DIR}/modelCost/run -repeats 1 -out modelCost couette && grep -q 'terms (continuity densityDiffusion pressure Morris xsph transportVelocity)' modelCost/results/modelCost.md && grep -Eq '^\\| the high-Re cure[^|]*\\| 920 \\|' modelCost/results/modelCost.md && grep -Eq '^Fields \\(tutorial\\): [0-9.]+ bytes per particle: particles ' modelCost/results/modelCost.md && grep -Eq '^\\| leapfrog \\| 800 \\| [0-9]+ \\| [0-9]+ \\|' modelCost/results/modelCost.md")
    set_tests_properties(modelCost_smoke PROPERTIES LABELS smoke)
endif()
if(SPH_BUILD_TESTS)
    # The 3D yardstick (benchmarks/damBreak3D): its case keeps DualSPHysics' particle counts,
    # ./front reads the start right, ./scaling runs a 3,000-particle case (about 20 s).
    add_test(NAME damBreak3D_smoke
             COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/damBreak3D/smoke ${CMAKE_CURRENT_BINARY_DIR}/damBreak3DSmoke)
    set_tests_properties(damBreak3D_smoke PROPERTIES LABELS smoke TIMEOUT 120
                         ENVIRONMENT "SPH_BIN=${CMAKE_BINARY_DIR}/bin")
endif()
