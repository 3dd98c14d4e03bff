# paa_app: the front-end of the jobs (studies/): the command registrations (flags -> spec, run,
# write, exit code), the report writers (write_x, to_json, plots) of the split jobs, the
# terminal's JobContext and the version; `paa` (paa_main.cpp) over it. The Python module:
# app/python/.
file(GLOB PAA_APP_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
list(FILTER PAA_APP_SOURCES EXCLUDE REGEX ".*/paa_main\\.cpp$")
add_library(paa_app STATIC ${PAA_APP_SOURCES})
# The git commit, with the version and the build type, is what `paa --version` prints
# (app/version.h).
target_compile_definitions(paa_app PRIVATE PAA_VERSION="${PROJECT_VERSION}"
                                           PAA_BUILD_TYPE="${CMAKE_BUILD_TYPE}")
set(PAA_BUILD_INFO ${CMAKE_CURRENT_BINARY_DIR}/build_info.cpp)
add_custom_target(paa_build_info
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -DOUTPUT=${PAA_BUILD_INFO}
          -P ${PROJECT_SOURCE_DIR}/cmake/build_info.cmake
  BYPRODUCTS ${PAA_BUILD_INFO}
  COMMENT "paa: the git commit of the sources"
  VERBATIM)
target_sources(paa_app PRIVATE ${PAA_BUILD_INFO})
add_dependencies(paa_app paa_build_info)
target_link_libraries(paa_app PUBLIC paa_studies paa_optim paa_core CLI11::CLI11
                      nlohmann_json::nlohmann_json fmt::fmt Threads::Threads)
add_executable(paa paa_main.cpp)
# The commands registered from studies/ (simulate, paper, the diagnosis) are in paa_studies;
# paa_main calls them through app/commands.h.
target_link_libraries(paa PRIVATE paa_app)
set_target_properties(paa PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
