# Google Benchmark microbenchmarks of the core's kernels. Benchmarks are
# programs, not tests: run build/release/benchmarks/mote_microbench.
find_package(benchmark REQUIRED)
add_executable(mote_microbench kernels_bench.cpp)
target_link_libraries(mote_microbench PRIVATE mote::core benchmark::benchmark)
target_include_directories(mote_microbench PRIVATE ${PROJECT_SOURCE_DIR}/src/core)
mote_target_defaults(mote_microbench)

# The profiler trace's cost on a small scene's step (docs/benchmarks.md).
add_executable(mote_trace_bench trace_bench.cpp)
target_link_libraries(mote_trace_bench PRIVATE mote::core benchmark::benchmark)
mote_target_defaults(mote_trace_bench)

# What the frame's light budget costs, headless (docs/render.md, "Lights").
if(NOT "render" IN_LIST MOTE_SKIP)
  add_executable(mote_render_bench render_lights_bench.cpp)
  target_link_libraries(mote_render_bench PRIVATE mote::render benchmark::benchmark)
  mote_target_defaults(mote_render_bench)
endif()
