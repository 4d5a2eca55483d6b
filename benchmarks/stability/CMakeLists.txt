# Stability study (benchmarks/stability/README.md): the channel applications with the two
# optional stabilising terms their tutorial Models do not list, for the Reynolds-number study.
foreach(scene couette poiseuille)
    add_executable(${scene}StabSPH channelStabSPH.cpp)
    target_link_libraries(${scene}StabSPH PRIVATE sphModules)
    set_target_properties(${scene}StabSPH PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
endforeach()
target_compile_definitions(poiseuilleStabSPH PRIVATE STAB_POISEUILLE)
