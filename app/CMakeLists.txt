# paa_app: the front-end of the jobs (studies/): the command registrations (flags -> spec, run,
# write, exit code), the report writers (write_x, to_json, plots) of the split jobs, the
# terminal's JobContext; `paa` (paa_main.cpp) over it. The Python module:
# app/python/.
file(GLOB PAA_APP_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
list(FILTER PAA_APP_SOURCES EXCLUDE REGEX ".*/paa_main\\.cpp$")
add_library(paa_app STATIC ${PAA_APP_SOURCES})
target_link_libraries(paa_app PUBLIC paa_studies paa_optim paa_core CLI11::CLI11
                      nlohmann_json::nlohmann_json fmt::fmt Threads::Threads)
add_executable(paa paa_main.cpp)
target_link_libraries(paa PRIVATE paa_app)
set_target_properties(paa PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
