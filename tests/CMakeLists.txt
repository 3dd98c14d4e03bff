# One test executable per source directory, mirroring core/, optim/ and studies/ file by file.
include(GoogleTest)
foreach(area core optim studies)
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
