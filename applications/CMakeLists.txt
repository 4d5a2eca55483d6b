# The solver modules, modules/<scene>/ (header-only): each scene's set-up, run, monitors and
# geometry, shared by its applications and utilities; included as "modules/<scene>/<File>.hpp".
add_library(sphModules INTERFACE)
target_include_directories(sphModules INTERFACE $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}>
                                                $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(sphModules INTERFACE sph)

# One executable per application; each instantiates its solver module with its own Model.
function(sph_application name)
    add_executable(${name} ${ARGN})
    target_link_libraries(${name} PRIVATE sphModules)
    set_target_properties(${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
    install(TARGETS ${name} RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
endfunction()

foreach(app couetteSPH poiseuilleSPH damBreakSPH periodicHillSPH ringCollisionSPH oscillatingPlateSPH
            fluidSPH solidSPH)
    if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${app}/${app}.cpp)
        sph_application(${app} ${app}/${app}.cpp)
    endif()
endforeach()
add_subdirectory(utilities)

# Installed for applications of one's own (find_package(sphSuite), target sphSuite::sphModules):
# the modules, include/modules/<scene>/, and the applications' Models, include/<app>/<App>Model.hpp
# (a new application starts from one: tests/examples/dragChannelSPH.cpp).
install(TARGETS sphModules EXPORT sphSuiteTargets)
install(DIRECTORY modules DESTINATION ${CMAKE_INSTALL_INCLUDEDIR} FILES_MATCHING PATTERN "*.hpp")
install(DIRECTORY couetteSPH poiseuilleSPH damBreakSPH periodicHillSPH ringCollisionSPH
                  oscillatingPlateSPH fluidSPH solidSPH
        DESTINATION ${CMAKE_INSTALL_INCLUDEDIR} FILES_MATCHING PATTERN "*Model.hpp")
