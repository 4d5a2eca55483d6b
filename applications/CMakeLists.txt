# One executable per application; each links the core library and instantiates its own Model.
function(sph_application name)
    add_executable(${name} ${ARGN})
    target_link_libraries(${name} PRIVATE sph)
    set_target_properties(${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
endfunction()

foreach(app couetteSPH poiseuilleSPH damBreakSPH periodicHillSPH)
    if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${app}/${app}.cpp)
        sph_application(${app} ${app}/${app}.cpp)
    endif()
endforeach()
add_subdirectory(utilities)
