# paa_studies: the jobs (optimize, sweep, thresholds, sensitivity, force-ref-scan, simulate,
# paper, the diagnosis and its studies) as a library: they compute, they write no file and start
# no process (tests/studies/layering_test.cpp holds their includes to it); the study files
# (*.toml) beside them. The `paa` command line, the report writers and the output helpers
# (files, plots, processes, output folders): app/.
file(GLOB PAA_STUDIES_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(paa_studies STATIC ${PAA_STUDIES_SOURCES})
# The program version keys a sweep's resume (studies/sweep.h sweep_resume_key).
target_compile_definitions(paa_studies PRIVATE PAA_VERSION="${PROJECT_VERSION}")
target_link_libraries(paa_studies PUBLIC paa_optim paa_core fmt::fmt Threads::Threads)
# MPI (-DPAA_MPI=ON): through paa_core (core/distributed.h).
