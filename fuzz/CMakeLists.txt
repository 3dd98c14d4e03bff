# libFuzzer targets for the file readers (configure with -DPAA_FUZZ=ON and clang).
# The readers' sources are compiled here, with the fuzzer's instrumentation, rather than linked
# from paa_core (built without it). Run, e.g.:
#   ./fuzz/config_fuzz -max_total_time=60 ../fuzz/corpus/config
#   ./fuzz/recording_fuzz -max_total_time=60 ../fuzz/corpus/recording
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "PAA_FUZZ=ON needs clang (libFuzzer); configure with CXX=clang++")
endif()

set(PAA_FUZZ_READER_SOURCES
  ${PROJECT_SOURCE_DIR}/core/config.cpp
  ${PROJECT_SOURCE_DIR}/core/recording.cpp
  ${PROJECT_SOURCE_DIR}/core/device.cpp
  ${PROJECT_SOURCE_DIR}/core/drives.cpp)

foreach(target config_fuzz recording_fuzz)
  add_executable(${target} ${target}.cpp ${PAA_FUZZ_READER_SOURCES})
  target_compile_options(${target} PRIVATE -fsanitize=fuzzer,address,undefined
                         -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  target_link_options(${target} PRIVATE -fsanitize=fuzzer,address,undefined)
  target_link_libraries(${target} PRIVATE tomlplusplus::tomlplusplus fmt::fmt)
endforeach()
