# Boost.Test suites, one executable per family, registered with CTest under labels:
#   unit (seconds), smoke (every tutorial for a few steps), validation (coarse gates).
function(sph_unit_test name)
    add_executable(${name} ${ARGN})
    target_link_libraries(${name} PRIVATE sph Boost::unit_test_framework)
    target_compile_definitions(${name} PRIVATE BOOST_TEST_DYN_LINK)
    set_target_properties(${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/tests)
    add_test(NAME ${name} COMMAND ${name})
    set_tests_properties(${name} PROPERTIES LABELS unit)
endfunction()

file(GLOB UNIT_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/unit/*/*.cpp)
foreach(src ${UNIT_TEST_SOURCES})
    get_filename_component(stem ${src} NAME_WE)
    sph_unit_test(${stem} ${src})
endforeach()
