# The solver modules, modules/<scene>/ (header-only): each scene's set-up, run, monitors and
# geometry, shared by its applications and utilities; included as "modules/<scene>/<File>.hpp".
add_library(sphModules INTERFACE)
target_include_directories(sphModules INTERFACE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(sphModules INTERFACE sph)

# One executable per application; each instantiates its solver module with its own Model.
function(sph_application name)
    add_executable(${name} ${ARGN})
    target_link_libraries(${name} PRIVATE sphModules)
    set_target_properties(${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
endfunction()

foreach(app couetteSPH poiseuilleSPH damBreakSPH periodicHillSPH ringCollisionSPH oscillatingPlateSPH)
    if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${app}/${app}.cpp)
        sph_application(${app} ${app}/${app}.cpp)
    endif()
endforeach()
add_subdirectory(utilities)
