# paa_studies: the jobs (optimize, sweep, thresholds, sensitivity, force-ref-scan, simulate,
# paper, the diagnosis proof) as a library, with the output helpers they still use; the study
# files (*.toml) beside them. The `paa` command line and the report writers: app/.
file(GLOB PAA_STUDIES_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(paa_studies STATIC ${PAA_STUDIES_SOURCES})
# The program version keys a sweep's resume (studies/sweep.h sweep_resume_key).
target_compile_definitions(paa_studies PRIVATE PAA_VERSION="${PROJECT_VERSION}")
target_link_libraries(paa_studies PUBLIC paa_optim paa_core CLI11::CLI11 nlohmann_json::nlohmann_json fmt::fmt Threads::Threads)
# MPI (-DPAA_MPI=ON): through paa_core (core/distributed.h).
