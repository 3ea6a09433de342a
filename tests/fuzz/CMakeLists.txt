# libFuzzer targets, one per parser, built with clang and MOTE_BUILD_FUZZERS=ON
# (tests/fuzz/README.md). Build them with -DMOTE_SANITIZE=address,undefined so
# that the short fuzz sessions run under AddressSanitizer.
add_library(mote_fuzz_targets STATIC fuzz_targets.cpp)
target_link_libraries(mote_fuzz_targets PUBLIC mote::io)
target_include_directories(mote_fuzz_targets PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_options(mote_fuzz_targets PRIVATE -fsanitize=fuzzer-no-link)
mote_target_defaults(mote_fuzz_targets)

foreach(target emitter_json scene_json emitter_binary scene_binary snapshot_binary snapshot_resume look_json
               look_binary)
  add_executable(fuzz_${target} fuzz_${target}.cpp)
  target_link_libraries(fuzz_${target} PRIVATE mote_fuzz_targets)
  target_compile_options(fuzz_${target} PRIVATE -fsanitize=fuzzer)
  target_link_options(fuzz_${target} PRIVATE -fsanitize=fuzzer)
  mote_target_defaults(fuzz_${target})
endforeach()
