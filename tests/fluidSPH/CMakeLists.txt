# fluidSPH (applications/fluidSPH): the dam break through a geometryDict against damBreakSPH,
# 3D (-dryRun, a run, the exact restart), bad input, -parallel against the serial run, smoke,
# 1 against 2 threads; the square duct's gates and its CI subset.
set(fluidWork ${SPH_TEST_WORK}/fluidSPH)
add_test(NAME fluidSPH_damBreakEquivalent
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/damBreakEquivalent.sh ${CMAKE_BINARY_DIR}/bin
                 ${PROJECT_SOURCE_DIR}/tutorials ${fluidWork}/equivalent 0.01)
add_test(NAME fluidSPH_3D
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/fluidSPH3D.sh ${CMAKE_BINARY_DIR}/bin
                 ${CMAKE_CURRENT_SOURCE_DIR}/damBreak3D ${fluidWork}/3D 0.04)
add_test(NAME fluidSPH_restart3D
         COMMAND ${PROJECT_SOURCE_DIR}/tests/regression/restartExact.sh ${CMAKE_BINARY_DIR}/bin
                 ${CMAKE_CURRENT_SOURCE_DIR}/damBreak3D ${fluidWork}/restart 0.04 restart)
add_test(NAME fluidSPH_badInput
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/badInputs.sh ${CMAKE_BINARY_DIR}/bin
                 ${PROJECT_SOURCE_DIR}/tutorials ${CMAKE_CURRENT_SOURCE_DIR}/damBreak3D
                 ${fluidWork}/badInput)
# openSides: fluid leaving an open tank is removed (the guard stops it without), the output and
# log agree, bad input; and a restart between two removals continues bit-identically.
add_test(NAME fluidSPH_openSides
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/openSides.sh ${CMAKE_BINARY_DIR}/bin
                 ${PROJECT_SOURCE_DIR}/tutorials ${fluidWork}/openSides)
if(SPH_WITH_MPI)
    set_tests_properties(fluidSPH_openSides PROPERTIES ENVIRONMENT "SPH_TEST_MPI=1")
endif()
add_test(NAME fluidSPH_openSidesRestart
         COMMAND ${PROJECT_SOURCE_DIR}/tests/regression/restartExact.sh ${CMAKE_BINARY_DIR}/bin
                 ${PROJECT_SOURCE_DIR}/tutorials/fluidDamBreak2D ${fluidWork}/openSidesRestart 0.12
                 restart "${CMAKE_CURRENT_SOURCE_DIR}/openTopCase.sh open")
add_test(NAME fluidSPH_openSidesRestartXsph
         COMMAND ${PROJECT_SOURCE_DIR}/tests/regression/restartExact.sh ${CMAKE_BINARY_DIR}/bin
                 ${PROJECT_SOURCE_DIR}/tutorials/fluidDamBreak2D ${fluidWork}/openSidesRestartXsph
                 0.12 restart "${CMAKE_CURRENT_SOURCE_DIR}/openTopCase.sh open xsph")
set_tests_properties(fluidSPH_damBreakEquivalent fluidSPH_3D fluidSPH_restart3D fluidSPH_badInput
                     fluidSPH_openSides fluidSPH_openSidesRestart fluidSPH_openSidesRestartXsph
                     PROPERTIES LABELS regression TIMEOUT 300)
# -parallel: byte-identical to the serial run on 1, 2 and 3 processes (tests/parallel's script),
# the 2D tutorial and the 3D case, recursive bisection.
if(SPH_WITH_MPI)
    add_test(NAME fluidSPH_parallelIdentical2D
             COMMAND ${PROJECT_SOURCE_DIR}/tests/parallel/parallelIdentical.sh ${CMAKE_BINARY_DIR}/bin
                     ${PROJECT_SOURCE_DIR}/tutorials/fluidDamBreak2D ${fluidWork}/parallel2D
                     0.002 ${MPIEXEC_EXECUTABLE} fluidSPH "bisection bisection bisection")
    add_test(NAME fluidSPH_parallelIdentical3D
             COMMAND ${PROJECT_SOURCE_DIR}/tests/parallel/parallelIdentical.sh ${CMAKE_BINARY_DIR}/bin
                     ${CMAKE_CURRENT_SOURCE_DIR}/damBreak3D ${fluidWork}/parallel3D
                     0.01 ${MPIEXEC_EXECUTABLE} fluidSPH "bisection bisection bisection")
    # the square duct: a periodic axis and the wall distances of 'noSlip extrapolated'
    add_test(NAME fluidSPH_parallelIdenticalDuct
             COMMAND ${PROJECT_SOURCE_DIR}/tests/parallel/parallelIdentical.sh ${CMAKE_BINARY_DIR}/bin
                     ${PROJECT_SOURCE_DIR}/tutorials/squareDuct ${fluidWork}/parallelDuct
                     0.01 ${MPIEXEC_EXECUTABLE} fluidSPH "bisection bisection bisection")
    set_tests_properties(fluidSPH_parallelIdentical2D fluidSPH_parallelIdentical3D
                         fluidSPH_parallelIdenticalDuct PROPERTIES LABELS parallel TIMEOUT 300)
endif()
# The tutorial and the 3D case for a few steps (smoke), and on 1 and 2 threads byte for byte.
foreach(fluidCase ${PROJECT_SOURCE_DIR}/tutorials/fluidDamBreak2D
                  ${CMAKE_CURRENT_SOURCE_DIR}/damBreak3D)
    get_filename_component(caseName ${fluidCase} NAME)
    add_test(NAME smoke_fluidSPH_${caseName}
             COMMAND ${PROJECT_SOURCE_DIR}/tests/smoke/smokeTutorial.sh ${CMAKE_BINARY_DIR}/bin
                     ${fluidCase} ${fluidWork}/smoke 0.002)
    add_test(NAME threadsIdentical_fluidSPH_${caseName}
             COMMAND ${PROJECT_SOURCE_DIR}/tests/smoke/threadsIdentical.sh ${CMAKE_BINARY_DIR}/bin
                     ${fluidCase} ${fluidWork}/threads 0.002)
    set_tests_properties(smoke_fluidSPH_${caseName} threadsIdentical_fluidSPH_${caseName}
                         PROPERTIES LABELS smoke)
endforeach()
# The square duct (tutorials/squareDuct, validation/squareDuct): its gates fed wrong figures
# (no run), and the CI subset, 10 particles across against the analytic series.
add_test(NAME fluidSPH_squareDuctGates
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/squareDuctGates.sh ${PROJECT_SOURCE_DIR}
                 ${fluidWork}/squareDuctGates)
set_tests_properties(fluidSPH_squareDuctGates PROPERTIES LABELS regression)
add_test(NAME validation_squareDuct COMMAND ${PROJECT_SOURCE_DIR}/validation/squareDuct/Allrun ci)
set_tests_properties(validation_squareDuct PROPERTIES LABELS validation
                     ENVIRONMENT "SPH_BIN=${CMAKE_BINARY_DIR}/bin;OMP_NUM_THREADS=1" TIMEOUT 600)
