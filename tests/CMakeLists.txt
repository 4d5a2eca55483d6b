# Boost.Test suites, one executable per family, registered with CTest under labels:
#   unit (seconds), smoke (every tutorial for a few steps), validation (coarse gates).
function(sph_unit_test name)
    add_executable(${name} ${ARGN})
    target_link_libraries(${name} PRIVATE sphModules Boost::unit_test_framework)
    target_compile_definitions(${name} PRIVATE BOOST_TEST_DYN_LINK)
    set_target_properties(${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/tests)
    add_test(NAME ${name} COMMAND ${name})
    set_tests_properties(${name} PROPERTIES LABELS "unit;sanitize")
    set_property(GLOBAL APPEND PROPERTY SPH_UNIT_TEST_TARGETS ${name})
endfunction()

file(GLOB UNIT_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/unit/*/*.cpp)
foreach(src ${UNIT_TEST_SOURCES})
    get_filename_component(stem ${src} NAME_WE)
    sph_unit_test(${stem} ${src})
endforeach()
# testGeometry and testInsideWalls read the dam-break tutorial and tests/data/geometry.
target_compile_definitions(testGeometry PRIVATE SPH_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_compile_definitions(testInsideWalls PRIVATE SPH_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

set(SPH_TEST_WORK ${CMAKE_BINARY_DIR}/testRuns)

if(SPH_SANITIZE)
    # Under ASan + UBSan: the unit tests (above) and two short application runs, one of them a
    # restart; any report aborts the program (-fno-sanitize-recover) and fails the test.
    add_test(NAME sanitize_smoke_damBreak
             COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/smoke/smokeTutorial.sh ${CMAKE_BINARY_DIR}/bin
                     ${PROJECT_SOURCE_DIR}/tutorials/damBreak ${SPH_TEST_WORK}/smoke 0.0005)
    add_test(NAME sanitize_restart_couette
             COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/regression/restartExact.sh ${CMAKE_BINARY_DIR}/bin
                     ${PROJECT_SOURCE_DIR}/tutorials/couette ${SPH_TEST_WORK}/restart 0.1 restart)
    add_test(NAME sanitize_blowUp
             COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/regression/blowUp.sh ${CMAKE_BINARY_DIR}/bin
                     ${PROJECT_SOURCE_DIR}/tutorials ${SPH_TEST_WORK}/blowUp)
    set_tests_properties(sanitize_smoke_damBreak sanitize_restart_couette sanitize_blowUp
                         PROPERTIES LABELS sanitize ENVIRONMENT
                         "ASAN_OPTIONS=detect_leaks=1:abort_on_error=1;UBSAN_OPTIONS=print_stacktrace=1")
    # What bin/setup builds here: the unit tests and the two applications these runs use.
    get_property(units GLOBAL PROPERTY SPH_UNIT_TEST_TARGETS)
    add_custom_target(sanitizeBuild DEPENDS ${units} couetteSPH damBreakSPH)
    return()  # the rest (smoke, regression, validation) runs in the Release build only
endif()

# The MPI domain decomposition: unit tests, and the distributed pair sums under mpirun.
add_subdirectory(parallel)

# Sanitizers and fuzzing (builds made by bin/setup): the unit tests and short runs under
# ASan + UBSan in build-asan/, and the dictionary fuzzer for SPH_FUZZ_SECONDS (default 60).
set(SPH_FUZZ_SECONDS 60 CACHE STRING "Budget of the dictionary fuzzer in CTest, seconds")
add_test(NAME sanitizers
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/sanitize/runSanitized.sh ${PROJECT_SOURCE_DIR}/build-asan)
set_tests_properties(sanitizers PROPERTIES LABELS sanitize TIMEOUT 900)
add_test(NAME fuzzDictionary
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/fuzz/runFuzz.sh ${PROJECT_SOURCE_DIR}/build-fuzz/fuzzDictionary
                 ${PROJECT_SOURCE_DIR}/tutorials ${SPH_TEST_WORK}/fuzz ${SPH_FUZZ_SECONDS})
set_tests_properties(fuzzDictionary PROPERTIES LABELS fuzz TIMEOUT 600)

# The table of scenes (tutorials/scenes): SPH_SCENES lists the scene names in the table's order,
# SPH_SCENE_<name>_<column> holds each value. Editing the table re-configures.
set(SPH_SCENE_TABLE ${PROJECT_SOURCE_DIR}/tutorials/scenes)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${SPH_SCENE_TABLE})
file(STRINGS ${SPH_SCENE_TABLE} sceneLines)
set(SPH_SCENES "")
set(sceneColumns "")
foreach(line IN LISTS sceneLines)
    if(line MATCHES "^[ \t]*(#|$)")
        continue()
    endif()
    string(STRIP "${line}" line)
    string(REGEX REPLACE "[ \t]+" ";" words "${line}")
    list(LENGTH words nWords)
    if(NOT sceneColumns)
        set(sceneColumns ${words})
        list(LENGTH sceneColumns nColumns)
        foreach(required name application tutorial smokeEnd restartEnd restartMode restartEdits)
            if(NOT required IN_LIST sceneColumns)
                message(FATAL_ERROR "${SPH_SCENE_TABLE}: the header line has no column '${required}'")
            endif()
        endforeach()
        continue()
    endif()
    if(NOT nWords EQUAL nColumns)
        message(FATAL_ERROR "${SPH_SCENE_TABLE}: the row '${line}' has ${nWords} words, "
                            "the header names ${nColumns} columns")
    endif()
    list(FIND sceneColumns name nameIndex)
    list(GET words ${nameIndex} scene)
    if(scene IN_LIST SPH_SCENES)
        message(FATAL_ERROR "${SPH_SCENE_TABLE}: the scene '${scene}' has two rows")
    endif()
    list(APPEND SPH_SCENES ${scene})
    foreach(column IN LISTS sceneColumns)
        list(FIND sceneColumns ${column} index)
        list(GET words ${index} SPH_SCENE_${scene}_${column})
    endforeach()
    if(DEFINED SPH_SCENE_${scene}_validation AND NOT SPH_SCENE_${scene}_validation STREQUAL "-"
       AND NOT IS_DIRECTORY ${PROJECT_SOURCE_DIR}/validation/${SPH_SCENE_${scene}_validation})
        message(FATAL_ERROR "${SPH_SCENE_TABLE}: scene '${scene}': no folder "
                            "validation/${SPH_SCENE_${scene}_validation}")
    endif()
    # the table's application must be the one the tutorial's controlDict names
    set(controlDict ${PROJECT_SOURCE_DIR}/${SPH_SCENE_${scene}_tutorial}/system/controlDict)
    if(NOT EXISTS ${controlDict})
        message(FATAL_ERROR "${SPH_SCENE_TABLE}: scene '${scene}': no ${controlDict}")
    endif()
    file(STRINGS ${controlDict} application REGEX "^[ \t]*application[ \t]")
    string(REGEX REPLACE "^[ \t]*application[ \t]+([A-Za-z0-9_.-]+).*" "\\1" application "${application}")
    if(NOT application STREQUAL SPH_SCENE_${scene}_application)
        message(FATAL_ERROR "${SPH_SCENE_TABLE}: scene '${scene}' has application "
                            "'${SPH_SCENE_${scene}_application}', ${controlDict} says '${application}'")
    endif()
endforeach()

# Smoke: every scene for a short physical time (its own dictionaries otherwise unchanged), and
# the same run on 1 and 2 threads byte for byte; the table's column smokeEnd.
foreach(tutorial IN LISTS SPH_SCENES)
    set(tutorialDir ${PROJECT_SOURCE_DIR}/${SPH_SCENE_${tutorial}_tutorial})
    set(smokeEnd ${SPH_SCENE_${tutorial}_smokeEnd})
    add_test(NAME smoke_${tutorial}
             COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/smoke/smokeTutorial.sh ${CMAKE_BINARY_DIR}/bin
                     ${tutorialDir} ${SPH_TEST_WORK}/smoke ${smokeEnd})
    set_tests_properties(smoke_${tutorial} PROPERTIES LABELS smoke)
    add_test(NAME threadsIdentical_${tutorial}
             COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/smoke/threadsIdentical.sh ${CMAKE_BINARY_DIR}/bin
                     ${tutorialDir} ${SPH_TEST_WORK}/threads ${smokeEnd})
    set_tests_properties(threadsIdentical_${tutorial} PROPERTIES LABELS smoke)
endforeach()

# The run log (tests/smoke/runLog.sh): the Model line lists only the terms that are on, with
# their coefficients; progress lines name the limit that set deltaT and come by wall clock.
add_test(NAME smoke_runLog
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/smoke/runLog.sh ${CMAKE_BINARY_DIR}/bin
                 ${PROJECT_SOURCE_DIR}/tutorials/couette ${SPH_TEST_WORK}/runLog)
set_tests_properties(smoke_runLog PROPERTIES LABELS smoke)

# Restart: 0 -> T equals 0 -> T/2 + restart -> T byte for byte (each app, one restart mode each);
# a truncated checkpoint is refused and the previous one restarts.
# The dam break runs at a/25 to t = 0.04 s, long enough for particles to change cells between
# re-sorts (a restart that re-sorted at other steps than the uninterrupted run would differ).
# The solids run coarse: the rings at dx = 2 mm (in contact throughout); a plate of half the
# length at H/dx = 4 (period 0.09 s), restarted after the tip's first zero crossing and
# stopping early once the period is measured (the monitor's crossings must survive the restart).
# The table's columns restartEnd, restartMode and restartEdits (FILE:KEY=VALUE,... run as
# sph_set in both copies).
foreach(tutorial IN LISTS SPH_SCENES)
    set(restartEnd ${SPH_SCENE_${tutorial}_restartEnd})
    if(restartEnd STREQUAL "-")
        continue()
    endif()
    set(restartMode ${SPH_SCENE_${tutorial}_restartMode})
    set(edit true)
    if(NOT SPH_SCENE_${tutorial}_restartEdits STREQUAL "-")
        set(edit "")
        string(REPLACE "," ";" edits "${SPH_SCENE_${tutorial}_restartEdits}")
        foreach(e IN LISTS edits)
            if(NOT e MATCHES "^([^:]+):([^=]+)=(.+)$")
                message(FATAL_ERROR "${SPH_SCENE_TABLE}: scene '${tutorial}': restart edit '${e}' "
                                    "is not FILE:KEY=VALUE")
            endif()
            if(NOT edit STREQUAL "")
                string(APPEND edit " && ")
            endif()
            string(APPEND edit "sph_set ${CMAKE_MATCH_1} ${CMAKE_MATCH_2} ${CMAKE_MATCH_3}")
        endforeach()
    endif()
    add_test(NAME restartExact_${tutorial}
             COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/regression/restartExact.sh ${CMAKE_BINARY_DIR}/bin
                     ${PROJECT_SOURCE_DIR}/${SPH_SCENE_${tutorial}_tutorial} ${SPH_TEST_WORK}/restart
                     ${restartEnd} ${restartMode} ${edit})
    set_tests_properties(restartExact_${tutorial} PROPERTIES LABELS regression)
endforeach()

# The plate with the seed's updated-Lagrangian solid (the tutorial's is total-Lagrangian): the
# same restart, its stress re-sorted with the particles every 7 steps.
add_test(NAME restartExact_oscillatingPlateUpdatedLagrangian
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/regression/restartExact.sh ${CMAKE_BINARY_DIR}/bin
                 ${PROJECT_SOURCE_DIR}/tutorials/oscillatingPlate ${SPH_TEST_WORK}/restartUL 0.1 restartFrom
                 "cp ${PROJECT_SOURCE_DIR}/validation/oscillatingPlate/updatedLagrangian/system/sphSchemes system/sphSchemes && sph_set constant/plateProperties dx 0.005 && sph_set constant/plateProperties length 0.1")
set_tests_properties(restartExact_oscillatingPlateUpdatedLagrangian PROPERTIES LABELS regression)

# The leapfrog keeps the rates of its last evaluation between steps: they go into the
# checkpoint and move with the particles when they are re-sorted (every 7 steps here).
add_test(NAME restartExact_damBreakLeapfrog
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/regression/restartExact.sh ${CMAKE_BINARY_DIR}/bin
                 ${PROJECT_SOURCE_DIR}/tutorials/damBreak ${SPH_TEST_WORK}/restartLeapfrog 0.04 restart
                 "sph_set constant/damBreakProperties dx 2.286e-3 && sph_set constant/damBreakProperties tankHeight 0.17145 && sph_set system/sphSchemes timeIntegration leapfrog")
set_tests_properties(restartExact_damBreakLeapfrog PROPERTIES LABELS regression)

# Blow-up: deliberately unstable runs stop within a few steps with the diagnosis and the last
# good state (blowUp.pvd, checkpoints/blowUp_lastGood.h5).
add_test(NAME blowUp
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/regression/blowUp.sh ${CMAKE_BINARY_DIR}/bin
                 ${PROJECT_SOURCE_DIR}/tutorials ${SPH_TEST_WORK}/blowUp)
set_tests_properties(blowUp PROPERTIES LABELS regression)

# The 3D dam break (SPHERIC Test 2, tutorials/damBreak3D through fluidSPH) at dx = 0.1 m to
# t = 0.05 s: its height and pressure gauges written and sane (tests/smoke/damBreak3D.sh).
add_test(NAME smoke_damBreak3D
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/smoke/damBreak3D.sh ${CMAKE_BINARY_DIR}/bin
                 ${PROJECT_SOURCE_DIR}/tutorials/damBreak3D ${SPH_TEST_WORK}/smoke3D)
set_tests_properties(smoke_damBreak3D PROPERTIES LABELS smoke TIMEOUT 120)

# sphParticles: the particles of a geometryDict (2D dam break, 3D), the .vtp read back, bad input.
add_test(NAME sphParticles
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/regression/sphParticles.sh ${CMAKE_BINARY_DIR}/bin
                 ${CMAKE_CURRENT_SOURCE_DIR}/data/geometry ${SPH_TEST_WORK}/sphParticles)
set_tests_properties(sphParticles PROPERTIES LABELS regression)

# fluidSPH: the geometryDict dam break against damBreakSPH, 3D, restart, bad input, -parallel.
add_subdirectory(fluidSPH)
# solidSPH: the geometryDict rings against ringCollisionSPH, the 3D spheres, bad input.
add_subdirectory(solidSPH)

# Output integrity: SIGKILL at random moments never leaves a half-written .pvd/.vtp/CSV and the
# continued run equals the uninterrupted one; a full disk; SIGTERM writes a checkpoint.
add_test(NAME outputIntegrity
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/regression/outputIntegrity.sh ${CMAKE_BINARY_DIR}/bin
                 ${PROJECT_SOURCE_DIR}/tutorials ${SPH_TEST_WORK}/outputIntegrity)
set_tests_properties(outputIntegrity PROPERTIES LABELS regression TIMEOUT 300)

# Function objects end to end: probes at mid-channel of the Couette tutorial against the
# analytic start-up, fieldMinMax, the thinned fluid monitor, a restart into a new time folder;
# the solid run tail (oscillating plate) with probes, fieldMinMax and solidEnergy.
add_test(NAME functionObjects
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/regression/functionObjects.sh ${CMAKE_BINARY_DIR}/bin
                 ${PROJECT_SOURCE_DIR}/tutorials ${SPH_TEST_WORK}/functionObjects)
set_tests_properties(functionObjects PROPERTIES LABELS regression)

# Run hygiene: every tutorial's Allclean removes all a run writes (checkpoints included); a
# restart drops (and names) listed .vtp files that were removed; one run per case folder (the
# lock: refusal naming the running pid, removal on SIGTERM and FatalError, stale takeover).
add_test(NAME runHygiene
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/regression/runHygiene.sh ${CMAKE_BINARY_DIR}/bin
                 ${PROJECT_SOURCE_DIR} ${SPH_TEST_WORK}/runHygiene)
set_tests_properties(runHygiene PROPERTIES LABELS regression TIMEOUT 600)

# The controlDict's writeFormat and writePrecision in the .vtp, and stopAt writeNow, noWriteNow
# and an invalid word edited into a running case.
add_test(NAME controlDictEntries
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/regression/controlDictEntries.sh ${CMAKE_BINARY_DIR}/bin
                 ${PROJECT_SOURCE_DIR}/tutorials ${SPH_TEST_WORK}/controlDictEntries)
set_tests_properties(controlDictEntries PROPERTIES LABELS regression TIMEOUT 600)

# ParaView itself opens the output (tests/paraview/): Debian's pvbatch under xvfb-run, with
# ParaView's Python modules from build/paraview-python (bin/setup unpacks python3-paraview there:
# the package conflicts with python3-vtk9, on which libvtk9-dev depends). Without pvbatch the
# test is still registered and fails, saying what is missing.
add_test(NAME paraviewOpens
         COMMAND ${CMAKE_COMMAND} -E env SPH_PARAVIEW_PYTHON=${CMAKE_BINARY_DIR}/paraview-python
                 ${CMAKE_CURRENT_SOURCE_DIR}/paraview/paraviewOpens.sh ${CMAKE_BINARY_DIR}/bin
                 ${PROJECT_SOURCE_DIR}/tutorials ${SPH_TEST_WORK}/paraviewOpens)
set_tests_properties(paraviewOpens PROPERTIES LABELS "regression;paraview" TIMEOUT 900)

# A user's workflow outside the repository: cmake --install into a prefix, a copied tutorial's
# Allrun from PREFIX/etc/bashrc alone (passing, refused over its logs, a failing comparison
# failing it), and an application of one's own built with find_package(sphSuite).
add_test(NAME installedWorkflow
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/install/installedWorkflow.sh ${CMAKE_BINARY_DIR}
                 ${PROJECT_SOURCE_DIR} ${SPH_TEST_WORK}/installedWorkflow)
set_tests_properties(installedWorkflow PROPERTIES LABELS regression TIMEOUT 900)

# Regression: every bad input gives its clear error and exit code 1. The foreign HDF5 files of
# its restart cases are written by a small program on the HDF5 C library (tests/writeForeignHdf5).
add_executable(writeForeignHdf5 regression/writeForeignHdf5.c)
target_include_directories(writeForeignHdf5 PRIVATE ${HDF5_C_INCLUDE_DIRS})
target_compile_definitions(writeForeignHdf5 PRIVATE ${HDF5_C_DEFINITIONS})
target_link_libraries(writeForeignHdf5 PRIVATE ${HDF5_C_LIBRARIES})
set_target_properties(writeForeignHdf5 PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/tests)
add_test(NAME badInputs
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/regression/badInputs.sh ${CMAKE_BINARY_DIR}/bin
                 ${PROJECT_SOURCE_DIR}/tutorials ${SPH_TEST_WORK}/badInputs)
set_tests_properties(badInputs PROPERTIES LABELS regression)

# Validation gates at the resolution the issue gates (40 particles across); the full
# three-resolution studies are ./Allrun (validation/*/Allrun without arguments).
# Couette and Poiseuille (ghost walls) also at 20 across: the two-resolution convergence gate of
# validation/bin/channelStudy (observed order >= 1.2 while the near-wall lattice is unsheared).
add_test(NAME validation_couette COMMAND ${PROJECT_SOURCE_DIR}/validation/couette/Allrun 20 40)
add_test(NAME validation_poiseuille COMMAND ${PROJECT_SOURCE_DIR}/validation/poiseuille/Allrun "20 40")
# ... and with the boundary-particle walls of tutorials/poiseuilleRe50 (the high-Re cure)
add_test(NAME validation_poiseuilleBoundaryParticles
         COMMAND ${CMAKE_COMMAND} -E env WALLS=boundaryParticles OMP_NUM_THREADS=1
                 ${PROJECT_SOURCE_DIR}/validation/poiseuille/Allrun 40)
set_tests_properties(validation_couette validation_poiseuille validation_poiseuilleBoundaryParticles PROPERTIES
                     LABELS validation ENVIRONMENT "SPH_BIN=${CMAKE_BINARY_DIR}/bin" TIMEOUT 1500)
add_test(NAME validation_editedCases COMMAND ${PROJECT_SOURCE_DIR}/validation/editedCases/Allrun)
set_tests_properties(validation_editedCases PROPERTIES
                     LABELS validation ENVIRONMENT "SPH_BIN=${CMAKE_BINARY_DIR}/bin" TIMEOUT 900)
# a/25 and a/50: the gate at a/50 and the front difference falling from a/25 to a/50
add_test(NAME validation_damBreak COMMAND ${PROJECT_SOURCE_DIR}/validation/damBreak/Allrun 25 50)
set_tests_properties(validation_damBreak PROPERTIES
                     LABELS validation ENVIRONMENT "SPH_BIN=${CMAKE_BINARY_DIR}/bin" TIMEOUT 1500)
add_test(NAME validation_periodicHillWalls COMMAND ${PROJECT_SOURCE_DIR}/validation/periodicHill/checkWalls 10)
set_tests_properties(validation_periodicHillWalls PROPERTIES
                     LABELS validation ENVIRONMENT "SPH_BIN=${CMAKE_BINARY_DIR}/bin" TIMEOUT 900)
# Elastic solids (issue 5): the coarse ring collision (dx = 2 mm: intact rebound, momentum) and
# the coarse plate (H/dx = 5: period against the committed study figure; error reported).
add_test(NAME validation_ringCollision COMMAND ${PROJECT_SOURCE_DIR}/validation/ringCollision/Allrun coarse)
add_test(NAME validation_oscillatingPlate COMMAND ${PROJECT_SOURCE_DIR}/validation/oscillatingPlate/Allrun 5)
# The plate with the total-Lagrangian solid (issue 16) at H/dx = 10: a physics gate (period
# against the plane-strain continuum, energy never rising, loss = artificial viscosity's work).
add_test(NAME validation_oscillatingPlateTL COMMAND ${PROJECT_SOURCE_DIR}/validation/oscillatingPlate/AllrunTotalLagrangian 10)
set_tests_properties(validation_ringCollision validation_oscillatingPlate validation_oscillatingPlateTL PROPERTIES
                     LABELS validation ENVIRONMENT "SPH_BIN=${CMAKE_BINARY_DIR}/bin;OMP_NUM_THREADS=1" TIMEOUT 600)

# The term contract at compile time (tests/contract/termContract.cpp): the well-formed terms
# compile (built with everything); each broken case must fail with a message naming its hook.
add_library(contract_wellFormed OBJECT contract/termContract.cpp)
target_link_libraries(contract_wellFormed PRIVATE sph)
foreach(entry "misspeltPair:declares hook::pair but has no pair"
              "undeclaredPair:has a pair[(][.][.][.][)] hook but does not declare hook::pair"
              "misspeltParticle:declares hook::finish but has no finish"
              "undeclaredParticle:has a particle[(][.][.][.][)] hook but does not declare hook::particle")
    string(FIND "${entry}" ":" colon)
    string(SUBSTRING "${entry}" 0 ${colon} case)
    math(EXPR start "${colon} + 1")
    string(SUBSTRING "${entry}" ${start} -1 message)
    add_library(contract_${case} OBJECT EXCLUDE_FROM_ALL contract/termContract.cpp)
    target_link_libraries(contract_${case} PRIVATE sph)
    target_compile_definitions(contract_${case} PRIVATE CONTRACT_CASE_${case})
    add_test(NAME contract_${case}
             COMMAND ${CMAKE_COMMAND} --build ${CMAKE_BINARY_DIR} --target contract_${case})
    set_tests_properties(contract_${case} PROPERTIES LABELS unit PASS_REGULAR_EXPRESSION "${message}")
endforeach()

# The README's example application (tests/examples/dragChannelSPH.cpp: a new Model with the
# example term LinearDrag on the channel-flow module), run end to end against poiseuilleSPH.
add_executable(dragChannelSPH examples/dragChannelSPH.cpp)
target_link_libraries(dragChannelSPH PRIVATE sphModules)
set_target_properties(dragChannelSPH PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/tests)
add_test(NAME example_dragChannel
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/examples/dragChannel.sh ${CMAKE_BINARY_DIR}
                 ${PROJECT_SOURCE_DIR}/tutorials/poiseuille ${SPH_TEST_WORK}/exampleDragChannel)
set_tests_properties(example_dragChannel PROPERTIES LABELS smoke)

# Gates that can fail (issue 16): every validation gate's check mode fed the committed figures
# and wrong ones (tests/gates/gateChecks.sh), and channelCompare on a flow along -x
# (tests/gates/channelCompareSign.sh); no solver runs.
add_test(NAME gates_wrongFigures
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/gates/gateChecks.sh ${PROJECT_SOURCE_DIR}
                 ${SPH_TEST_WORK}/gateChecks)
add_test(NAME gates_channelCompareSign
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/gates/channelCompareSign.sh ${CMAKE_BINARY_DIR}/bin
                 ${PROJECT_SOURCE_DIR} ${SPH_TEST_WORK}/channelCompareSign)
set_tests_properties(gates_wrongFigures gates_channelCompareSign PROPERTIES LABELS regression)

# The post-processing tools (issue 18): sphDictionary, sphListTimes, sphProbe, vtpToCsv and
# channelCompare's -time, the .vtp metadata and the Python module (python/sphsuite) on a couette
# run to t = 0.2 and the dam break at t = 0. Debian's python3 (where python3-vtk9 or
# python3-paraview and python3-numpy install their modules) is preferred to one on PATH.
find_program(SPH_PYTHON3 python3 PATHS /usr/bin NO_DEFAULT_PATH)
find_program(SPH_PYTHON3 python3)
add_test(NAME postProcessingTools
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/regression/postProcessingTools.sh ${CMAKE_BINARY_DIR}/bin
                 ${PROJECT_SOURCE_DIR}/tutorials ${SPH_TEST_WORK}/postProcessingTools
                 ${SPH_PYTHON3} ${PROJECT_SOURCE_DIR}/python)
set_tests_properties(postProcessingTools PROPERTIES LABELS regression)
# controlDict outputName and writeGhosts, sphListTimes -particles (tests/regression/outputOptions.sh)
add_test(NAME outputOptions
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/regression/outputOptions.sh ${CMAKE_BINARY_DIR}/bin
                 ${PROJECT_SOURCE_DIR}/tutorials ${SPH_TEST_WORK}/outputOptions
                 ${SPH_PYTHON3} ${PROJECT_SOURCE_DIR}/python)
set_tests_properties(outputOptions PROPERTIES LABELS regression)
