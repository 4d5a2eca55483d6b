# solidSPH (applications/solidSPH): the rings through a geometryDict against ringCollisionSPH
# (byte-identical output), the total-Lagrangian plate against oscillatingPlateSPH (the same),
# bad input, -dryRun and the clamp, the 3D spheres (-dryRun, smoke, 1 against 2 threads, the
# exact restart) and their coarse validation (validation/solidSpheres3D, dx = R/5).
set(solidWork ${SPH_TEST_WORK}/solidSPH)
set(spheres ${PROJECT_SOURCE_DIR}/tutorials/solidSpheres3D)
add_test(NAME solidSPH_ringsEquivalent
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/ringsEquivalent.sh ${CMAKE_BINARY_DIR}/bin
                 ${PROJECT_SOURCE_DIR}/tutorials ${solidWork}/equivalent 1e-5)
# The total-Lagrangian plate through a geometryDict (fixedPart, modeShape) against
# oscillatingPlateSPH (byte-identical output) at H/dx 10; two free bodies refused.
add_test(NAME solidSPH_plateEquivalent
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/plateEquivalent.sh ${CMAKE_BINARY_DIR}/bin
                 ${PROJECT_SOURCE_DIR}/tutorials ${solidWork}/plateEquivalent 0.01)
add_test(NAME solidSPH_badInput
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/badInputs.sh ${CMAKE_BINARY_DIR}/bin
                 ${PROJECT_SOURCE_DIR}/tutorials ${solidWork}/badInput)
add_test(NAME solidSPH_dryRunAndClamp
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/dryRunAndClamp.sh ${CMAKE_BINARY_DIR}/bin
                 ${PROJECT_SOURCE_DIR}/tutorials ${solidWork}/dryRunAndClamp 2e-5)
add_test(NAME solidSPH_restart3D
         COMMAND ${PROJECT_SOURCE_DIR}/tests/regression/restartExact.sh ${CMAKE_BINARY_DIR}/bin
                 ${spheres} ${solidWork}/restart 2e-6 restart)
set_tests_properties(solidSPH_ringsEquivalent solidSPH_plateEquivalent solidSPH_badInput
                     solidSPH_dryRunAndClamp
                     solidSPH_restart3D
                     PROPERTIES LABELS regression TIMEOUT 300
                     ENVIRONMENT "SPH_BIN=${CMAKE_BINARY_DIR}/bin")
foreach(solidCase ${PROJECT_SOURCE_DIR}/tutorials/solidRings2D ${spheres})
    get_filename_component(caseName ${solidCase} NAME)
    add_test(NAME smoke_solidSPH_${caseName}
             COMMAND ${PROJECT_SOURCE_DIR}/tests/smoke/smokeTutorial.sh ${CMAKE_BINARY_DIR}/bin
                     ${solidCase} ${solidWork}/smoke 1e-6)
    add_test(NAME threadsIdentical_solidSPH_${caseName}
             COMMAND ${PROJECT_SOURCE_DIR}/tests/smoke/threadsIdentical.sh ${CMAKE_BINARY_DIR}/bin
                     ${solidCase} ${solidWork}/threads 1e-6)
    set_tests_properties(smoke_solidSPH_${caseName} threadsIdentical_solidSPH_${caseName}
                         PROPERTIES LABELS smoke)
endforeach()
add_test(NAME validation_solidSpheres3D
         COMMAND ${PROJECT_SOURCE_DIR}/validation/solidSpheres3D/Allrun coarse)
set_tests_properties(validation_solidSpheres3D PROPERTIES LABELS validation TIMEOUT 600
                     ENVIRONMENT "SPH_BIN=${CMAKE_BINARY_DIR}/bin;OMP_NUM_THREADS=1")
