# Post-processing utilities (applications/utilities/README.md): every one parses its command
# line with sph::io::ArgList and reads the .pvd with sph::io::readPvd.
foreach(tool channelCompare ductCompare vtpToCsv sphListTimes sphProbe sphDictionary sphParticles)
    add_executable(${tool} ${tool}/${tool}.cpp)
    target_link_libraries(${tool} PRIVATE sph)
endforeach()
add_executable(hillCompare hillCompare/hillCompare.cpp)
target_link_libraries(hillCompare PRIVATE sphModules)
set(SPH_UTILITIES channelCompare ductCompare hillCompare vtpToCsv sphListTimes sphProbe
                  sphDictionary sphParticles)
set_target_properties(${SPH_UTILITIES} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
install(TARGETS ${SPH_UTILITIES} RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
# The Python module (python/sphsuite: a .pvd as numpy arrays by time), installed beside bin/
# as <prefix>/python/sphsuite, which etc/bashrc puts on PYTHONPATH as it does the source tree's.
install(DIRECTORY ${PROJECT_SOURCE_DIR}/python/sphsuite DESTINATION python
        FILES_MATCHING PATTERN "*.py")
