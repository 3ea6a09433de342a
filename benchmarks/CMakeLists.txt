# Google Benchmark microbenchmarks of the core's kernels. Benchmarks are
# programs, not tests: run build/release/benchmarks/mote_microbench.
find_package(benchmark REQUIRED)
add_executable(mote_microbench kernels_bench.cpp)
target_link_libraries(mote_microbench PRIVATE mote::core benchmark::benchmark)
target_include_directories(mote_microbench PRIVATE ${PROJECT_SOURCE_DIR}/src/core)
mote_target_defaults(mote_microbench)
