# Post-processing utilities.
add_executable(channelCompare channelCompare/channelCompare.cpp)
target_link_libraries(channelCompare PRIVATE sph)
set_target_properties(channelCompare PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
add_executable(vtpToCsv vtpToCsv/vtpToCsv.cpp)
target_link_libraries(vtpToCsv PRIVATE sph)
set_target_properties(vtpToCsv PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
