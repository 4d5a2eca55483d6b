# The domain decomposition (lib/sph/parallel): the decomposeParDict reader and the cell owners
# (one process), and the halo, migration and parallel sort against the serial run under mpirun
# on 1, 2 and 3 processes (each with a timeout: a deadlock fails, it does not hang).
sph_unit_test(testDecomposition ${CMAKE_CURRENT_SOURCE_DIR}/testDecomposition.cpp)

add_executable(testDistribution ${CMAKE_CURRENT_SOURCE_DIR}/testDistribution.cpp)
target_link_libraries(testDistribution PRIVATE sph)
set_target_properties(testDistribution PROPERTIES
                      RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/tests)
if(SPH_WITH_MPI)
    # As root mpirun needs to be told; --oversubscribe: 3 processes on this 2-core machine.
    set(SPH_MPIRUN ${MPIEXEC_EXECUTABLE} --oversubscribe)
    set(SPH_MPI_ENVIRONMENT OMP_NUM_THREADS=1 OMPI_ALLOW_RUN_AS_ROOT=1
                            OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1)
    foreach(np 1 2 3)
        add_test(NAME parallel_distribution_np${np}
                 COMMAND ${SPH_MPIRUN} ${MPIEXEC_NUMPROC_FLAG} ${np}
                         $<TARGET_FILE:testDistribution>)
        set_tests_properties(parallel_distribution_np${np} PROPERTIES LABELS "unit;parallel"
                             TIMEOUT 120 ENVIRONMENT "${SPH_MPI_ENVIRONMENT}")
    endforeach()
else()
    add_test(NAME parallel_distribution_serial COMMAND testDistribution)
    set_tests_properties(parallel_distribution_serial PROPERTIES LABELS "unit;parallel" TIMEOUT 120)
endif()

# damBreakSPH -parallel: byte-identical to the serial run on 1, 2 and 3 processes; bad input.
if(SPH_WITH_MPI)
    add_test(NAME parallel_damBreakIdentical
             COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/parallelIdentical.sh ${CMAKE_BINARY_DIR}/bin
                     ${PROJECT_SOURCE_DIR}/tutorials/damBreak ${SPH_TEST_WORK}/parallel/identical
                     0.002 ${MPIEXEC_EXECUTABLE})
    add_test(NAME parallel_badInput
             COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/parallelBadInput.sh ${CMAKE_BINARY_DIR}/bin
                     ${PROJECT_SOURCE_DIR}/tutorials ${SPH_TEST_WORK}/parallel/badInput
                     ${MPIEXEC_EXECUTABLE})
    # Checkpoints written on 3 processes continued on 1, 2, 4 and serially; stop signal, stopAt.
    add_test(NAME parallel_restartAnyCount
             COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/parallelRestart.sh ${CMAKE_BINARY_DIR}/bin
                     ${PROJECT_SOURCE_DIR}/tutorials/damBreak ${SPH_TEST_WORK}/parallel/restart
                     0.002 ${MPIEXEC_EXECUTABLE})
    # parallel_NAMEIdentical: APP on the tutorial TUTORIAL to END, decomposed as DECOMPOSITIONS
    # on 1, 2, 3 processes, byte-identical to serial (parallelIdentical.sh; ARGN: case entries).
    function(sph_parallel_identical name tutorial end app decompositions)
        add_test(NAME parallel_${name}Identical
                 COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/parallelIdentical.sh ${CMAKE_BINARY_DIR}/bin
                         ${PROJECT_SOURCE_DIR}/tutorials/${tutorial}
                         ${SPH_TEST_WORK}/parallel/${name} ${end} ${MPIEXEC_EXECUTABLE} ${app}
                         ${decompositions} ${ARGN})
    endfunction()
    # The channels: ghost walls (and, for Couette, the sliding plate's boundary particles)
    # across subdomain edges; simple (n 1) cuts the periodic axis, bisection cuts across the
    # channel.
    sph_parallel_identical(couette couette 2 couetteSPH "bisection simple2x1 simple3x1")
    sph_parallel_identical(couettePlate couette 1 couetteSPH "bisection bisection simple3x1"
                           system/sphSchemes wallModel boundaryParticles)
    sph_parallel_identical(poiseuille poiseuille 2 poiseuilleSPH "bisection bisection simple3x1")
    # The hill: the bulk-velocity controller and the steady-state stop (loosened to fire at
    # t = 0.23 s) from rank 0's gathered set, with the predictor-corrector and no transport
    # velocity; then the tutorial as shipped (leapfrog: the rates migrate with their particles;
    # the transport velocity: its offsets cross to the halo), also restarted across counts.
    sph_parallel_identical(periodicHill periodicHill 0.5 periodicHillSPH
                           "bisection bisection simple3x1"
                           system/sphSchemes timeIntegration predictorCorrector
                           system/sphSchemes transportVelocity off
                           constant/periodicHillProperties steadyState/window 0.2
                           constant/periodicHillProperties steadyState/bulkTolerance 0.5
                           constant/periodicHillProperties steadyState/forceTolerance 0.5
                           constant/periodicHillProperties steadyState/energyTolerance 0.5)
    sph_parallel_identical(periodicHillTutorial periodicHill 0.1 periodicHillSPH
                           "bisection bisection simple3x1")
    add_test(NAME parallel_periodicHillRestart
             COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/parallelRestart.sh ${CMAKE_BINARY_DIR}/bin
                     ${PROJECT_SOURCE_DIR}/tutorials/periodicHill
                     ${SPH_TEST_WORK}/parallel/hillRestart 0.1 ${MPIEXEC_EXECUTABLE}
                     periodicHillSPH)
    # The updated-Lagrangian solids: the stress, sigma / rho^2 and the artificial stress of the
    # halo, the body labels migrating with their particles, the monitors (solidEnergy, the
    # bodies, the summary) from rank 0's gathered set; the rings in contact across the cut
    # (simple (2 1): the contact plane). The kernel-corrected momentum equation: B^{-1} of the
    # halo from its owners. Both applications restarted across process counts.
    sph_parallel_identical(ringCollision ringCollision 1e-5 ringCollisionSPH
                           "bisection simple2x1 bisection")
    sph_parallel_identical(ringCollisionCorrected ringCollision 1e-5 ringCollisionSPH
                           "bisection bisection simple3x1"
                           system/sphSchemes velocityGradient kernelCorrected)
    sph_parallel_identical(solidRings2D solidRings2D 1e-5 solidSPH
                           "bisection simple2x1 simple3x1")
    sph_parallel_identical(solidSpheres3D solidSpheres3D 6e-6 solidSPH
                           "bisection simple2x1x1 bisection")
    add_test(NAME parallel_ringCollisionRestart
             COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/parallelRestart.sh ${CMAKE_BINARY_DIR}/bin
                     ${PROJECT_SOURCE_DIR}/tutorials/ringCollision
                     ${SPH_TEST_WORK}/parallel/ringRestart 2e-5 ${MPIEXEC_EXECUTABLE}
                     ringCollisionSPH)
    add_test(NAME parallel_solidRestart
             COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/parallelRestart.sh ${CMAKE_BINARY_DIR}/bin
                     ${PROJECT_SOURCE_DIR}/tutorials/solidRings2D
                     ${SPH_TEST_WORK}/parallel/solidRestart 2e-5 ${MPIEXEC_EXECUTABLE} solidSPH)
    set_tests_properties(parallel_ringCollisionIdentical parallel_ringCollisionCorrectedIdentical
                         parallel_solidRings2DIdentical parallel_solidSpheres3DIdentical
                         PROPERTIES LABELS parallel TIMEOUT 600)
    set_tests_properties(parallel_ringCollisionRestart parallel_solidRestart
                         PROPERTIES LABELS parallel TIMEOUT 900)
    # The default output of a decomposed run, one piece per process (.pvtp): read by the tools
    # and python/sphsuite as the serial run's particles; continued on another count; by
    # ParaView (pvbatch, label paraview, as tests/paraview: fails saying what is missing).
    find_program(SPH_PYTHON3_PIECES python3 PATHS /usr/bin NO_DEFAULT_PATH)
    add_test(NAME parallel_pieces
             COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/parallelPieces.sh ${CMAKE_BINARY_DIR}/bin
                     ${PROJECT_SOURCE_DIR}/tutorials/damBreak ${SPH_TEST_WORK}/parallel/pieces
                     0.002 ${MPIEXEC_EXECUTABLE} ${SPH_PYTHON3_PIECES} ${PROJECT_SOURCE_DIR}/python)
    add_test(NAME parallel_paraviewPieces
             COMMAND ${CMAKE_COMMAND} -E env SPH_PARAVIEW_PYTHON=${CMAKE_BINARY_DIR}/paraview-python
                     ${CMAKE_CURRENT_SOURCE_DIR}/paraviewPieces.sh ${CMAKE_BINARY_DIR}/bin
                     ${PROJECT_SOURCE_DIR}/tutorials/damBreak
                     ${SPH_TEST_WORK}/parallel/paraviewPieces ${MPIEXEC_EXECUTABLE})
    set_tests_properties(parallel_paraviewPieces PROPERTIES LABELS "parallel;paraview"
                         TIMEOUT 300)
    # A blow-up: the dumps of the gathered sets, the serial run's byte for byte, reported once.
    add_test(NAME parallel_blowUp
             COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/parallelBlowUp.sh ${CMAKE_BINARY_DIR}/bin
                     ${PROJECT_SOURCE_DIR}/tutorials/damBreak ${SPH_TEST_WORK}/parallel/blowUp
                     ${MPIEXEC_EXECUTABLE})
    set_tests_properties(parallel_blowUp parallel_pieces parallel_damBreakIdentical parallel_badInput
                         parallel_restartAnyCount parallel_couetteIdentical
                         parallel_couettePlateIdentical parallel_poiseuilleIdentical
                         parallel_periodicHillTutorialIdentical parallel_periodicHillRestart
                         PROPERTIES LABELS parallel TIMEOUT 300)
    set_tests_properties(parallel_periodicHillIdentical PROPERTIES LABELS parallel TIMEOUT 600)
endif()
