# solidSPH (applications/solidSPH): the rings through a geometryDict against ringCollisionSPH
# (byte-identical output), bad input.
set(solidWork ${SPH_TEST_WORK}/solidSPH)
add_test(NAME solidSPH_ringsEquivalent
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/ringsEquivalent.sh ${CMAKE_BINARY_DIR}/bin
                 ${PROJECT_SOURCE_DIR}/tutorials ${solidWork}/equivalent 2e-5)
set_tests_properties(solidSPH_ringsEquivalent PROPERTIES LABELS regression TIMEOUT 300)
