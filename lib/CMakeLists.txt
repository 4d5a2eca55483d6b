# The one core library every application links.
file(GLOB_RECURSE SPH_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/sph/*.cpp)
add_library(sph ${SPH_SOURCES})
target_include_directories(sph PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(sph PUBLIC Eigen3::Eigen OpenMP::OpenMP_CXX ${VTK_LIBRARIES}
                      PRIVATE ${HDF5_C_LIBRARIES})
target_include_directories(sph PRIVATE ${HDF5_C_INCLUDE_DIRS})
target_compile_definitions(sph PRIVATE ${HDF5_C_DEFINITIONS})
target_compile_features(sph PUBLIC cxx_std_17)
