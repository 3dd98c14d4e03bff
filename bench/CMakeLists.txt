# kernel_bench: Google Benchmark targets of the simulation kernel (issue 2) and the writer of
# results/bench.md (`kernel_bench --write-report results/bench.md`). It compiles the shared
# test scenarios and the atomic file writer (app/io.cpp) in, so that it needs nothing but
# paa_core.
add_executable(kernel_bench kernel_bench.cpp ${PROJECT_SOURCE_DIR}/tests/reference_problems.cpp
                            ${PROJECT_SOURCE_DIR}/app/io.cpp)
target_link_libraries(kernel_bench PRIVATE paa_core benchmark::benchmark fmt::fmt Threads::Threads)
target_compile_definitions(kernel_bench PRIVATE PAA_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
set_target_properties(kernel_bench PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
