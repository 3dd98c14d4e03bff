# libFuzzer targets for the file readers (configure with -DPAA_FUZZ=ON and clang). With
# PAA_FUZZ=ON the whole build is instrumented (-fsanitize=fuzzer-no-link,address,undefined, see
# the top-level CMakeLists.txt), so a target links the project's libraries and every line it
# reaches gives the fuzzer coverage. Run, e.g.:
#   ./fuzz/config_fuzz -max_total_time=45 ../fuzz/corpus/config
#   ./fuzz/recording_fuzz -max_total_time=45 ../fuzz/corpus/recording
#   ./fuzz/study_fuzz -max_total_time=45 ../fuzz/corpus/study
#   ./fuzz/problem_fuzz -max_total_time=45 ../fuzz/corpus/problem
#   ./fuzz/chunk_fuzz -max_total_time=45 ../fuzz/corpus/chunk
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "PAA_FUZZ=ON needs clang (libFuzzer); configure with CXX=clang++")
endif()

set(_fuzz_libs_config_fuzz paa_core)
set(_fuzz_libs_recording_fuzz paa_core)
set(_fuzz_libs_study_fuzz paa_studies)
set(_fuzz_libs_problem_fuzz paa_optim)
set(_fuzz_libs_chunk_fuzz paa_studies)
foreach(target config_fuzz recording_fuzz study_fuzz problem_fuzz chunk_fuzz)
  add_executable(${target} ${target}.cpp)
  target_link_options(${target} PRIVATE -fsanitize=fuzzer,address,undefined)
  target_link_libraries(${target} PRIVATE ${_fuzz_libs_${target}} tomlplusplus::tomlplusplus
                        fmt::fmt)
endforeach()
