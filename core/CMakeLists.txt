# paa_core: the physics and the integrators. Knows nothing of optimisers or studies.
file(GLOB PAA_CORE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(paa_core STATIC ${PAA_CORE_SOURCES})
# The git commit, with the version and the build type, is what `paa --version` prints and every
# report's provenance names (core/version.h).
target_compile_definitions(paa_core PRIVATE PAA_VERSION="${PROJECT_VERSION}"
                                            PAA_BUILD_TYPE="${CMAKE_BUILD_TYPE}")
set(PAA_BUILD_INFO ${CMAKE_CURRENT_BINARY_DIR}/build_info.cpp)
add_custom_target(paa_build_info
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -DOUTPUT=${PAA_BUILD_INFO}
          -P ${PROJECT_SOURCE_DIR}/cmake/build_info.cmake
  BYPRODUCTS ${PAA_BUILD_INFO}
  COMMENT "paa: the git commit of the sources"
  VERBATIM)
target_sources(paa_core PRIVATE ${PAA_BUILD_INFO})
add_dependencies(paa_core paa_build_info)
target_link_libraries(paa_core PUBLIC
  SUNDIALS::cvodes_shared SUNDIALS::nvecserial_shared SUNDIALS::sunmatrixdense_shared
  SUNDIALS::sunlinsoldense_shared
  tomlplusplus::tomlplusplus fmt::fmt Eigen3::Eigen)
# Optional MPI (the processes of core/distributed.h: paa sweep and paa optimize under mpirun):
# -DPAA_MPI=ON. Only distributed.cpp sees MPI (its define and headers); the rest of the suite
# compiles as without it and links the MPI library through paa_core.
if(PAA_MPI)
  set_source_files_properties(${CMAKE_CURRENT_SOURCE_DIR}/distributed.cpp PROPERTIES
                              COMPILE_DEFINITIONS PAA_WITH_MPI
                              INCLUDE_DIRECTORIES "${MPI_CXX_INCLUDE_DIRS}"
                              COMPILE_OPTIONS "${MPI_CXX_COMPILE_OPTIONS}")
  target_link_libraries(paa_core PUBLIC ${MPI_CXX_LIBRARIES})
endif()
