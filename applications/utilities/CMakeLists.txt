# Post-processing utilities.
add_executable(channelCompare channelCompare/channelCompare.cpp)
target_link_libraries(channelCompare PRIVATE sph)
set_target_properties(channelCompare PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
add_executable(hillCompare hillCompare/hillCompare.cpp)
target_link_libraries(hillCompare PRIVATE sph)
set_target_properties(hillCompare PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
