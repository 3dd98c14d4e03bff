# One test executable per source directory, mirroring core/, optim/, studies/ and app/ file by
# file.
include(GoogleTest)
foreach(area core optim studies app)
  file(GLOB _tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${area}/*_test.cpp)
  if(_tests)
    add_executable(${area}_tests ${_tests} ${CMAKE_CURRENT_SOURCE_DIR}/reference_problems.cpp)
    target_link_libraries(${area}_tests PRIVATE paa_${area} paa_core GTest::gtest GTest::gtest_main
                          Threads::Threads)
    target_compile_definitions(${area}_tests PRIVATE
      PAA_SOURCE_DIR="${PROJECT_SOURCE_DIR}" PAA_BINARY_DIR="${PROJECT_BINARY_DIR}")
    gtest_discover_tests(${area}_tests DISCOVERY_TIMEOUT 60
                         PROPERTIES ENVIRONMENT "PAA_SOURCE_DIR=${PROJECT_SOURCE_DIR}")
  endif()
endforeach()
# studies_tests links the jobs only (paa_studies): what is written of a job is tested in
# tests/app/ (app_tests, paa_app).
# app_tests also runs the built `paa` (tests/app/cli_checks_test.cpp: `paa --help`).
if(TARGET paa AND TARGET app_tests)
  add_dependencies(app_tests paa)
endif()

# The bad-input suite (issue 8): a catalogue of bad inputs run on the built `paa` binary, one
# test per class (robustness_tests), and the writer of results/robustness.md (robustness_report,
# in the build folder: ./build/robustness_report --paa ./build/paa --write results/robustness.md).
add_library(robustness_catalogue STATIC ${CMAKE_CURRENT_SOURCE_DIR}/robustness/catalogue.cpp
                                        ${CMAKE_CURRENT_SOURCE_DIR}/robustness/runner.cpp)
target_link_libraries(robustness_catalogue PUBLIC paa_studies paa_optim paa_core fmt::fmt)
target_compile_definitions(robustness_catalogue PRIVATE PAA_BINARY_DIR="${PROJECT_BINARY_DIR}")
add_executable(robustness_tests ${CMAKE_CURRENT_SOURCE_DIR}/robustness/robustness_test.cpp)
target_link_libraries(robustness_tests PRIVATE robustness_catalogue GTest::gtest GTest::gtest_main
                      Threads::Threads)
add_dependencies(robustness_tests paa)
gtest_discover_tests(robustness_tests DISCOVERY_TIMEOUT 60
                     PROPERTIES ENVIRONMENT "PAA_BINARY_DIR=${PROJECT_BINARY_DIR}")
add_executable(robustness_report ${CMAKE_CURRENT_SOURCE_DIR}/robustness/robustness_report.cpp)
target_link_libraries(robustness_report PRIVATE robustness_catalogue paa_app)
add_dependencies(robustness_report paa)
set_target_properties(robustness_report PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})

# The Python module's tests (issue 13): pytest and the example script, when it is built.
if(PAA_PYTHON)
  add_subdirectory(python)
endif()
