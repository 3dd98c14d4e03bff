# paa_studies: the study programs (sweep, thresholds, sensitivity, paper, diagnosis proof)
# and the `paa` command line that runs them.
file(GLOB PAA_STUDIES_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
list(FILTER PAA_STUDIES_SOURCES EXCLUDE REGEX ".*/paa_main\\.cpp$")
if(PAA_STUDIES_SOURCES)
  add_library(paa_studies STATIC ${PAA_STUDIES_SOURCES})
else()
  add_library(paa_studies INTERFACE)
endif()
# The program version keys a sweep's resume (studies/sweep.h sweep_resume_key) and, with the
# git commit and the build type, is what `paa --version` prints (studies/version.h).
target_compile_definitions(paa_studies PRIVATE PAA_VERSION="${PROJECT_VERSION}"
                                               PAA_BUILD_TYPE="${CMAKE_BUILD_TYPE}")
set(PAA_BUILD_INFO ${CMAKE_CURRENT_BINARY_DIR}/build_info.cpp)
add_custom_target(paa_build_info
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -DOUTPUT=${PAA_BUILD_INFO}
          -P ${PROJECT_SOURCE_DIR}/cmake/build_info.cmake
  BYPRODUCTS ${PAA_BUILD_INFO}
  COMMENT "paa: the git commit of the sources"
  VERBATIM)
target_sources(paa_studies PRIVATE ${PAA_BUILD_INFO})
add_dependencies(paa_studies paa_build_info)
target_link_libraries(paa_studies PUBLIC paa_optim paa_core CLI11::CLI11 nlohmann_json::nlohmann_json fmt::fmt Threads::Threads)
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/paa_main.cpp)
  add_executable(paa paa_main.cpp)
  target_link_libraries(paa PRIVATE paa_studies)
  set_target_properties(paa PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
endif()
# Optional MPI study runner (paa sweep under mpirun): -DPAA_MPI=ON.
if(PAA_MPI)
  target_compile_definitions(paa_studies PUBLIC PAA_WITH_MPI)
  target_link_libraries(paa_studies PUBLIC MPI::MPI_CXX)
endif()
