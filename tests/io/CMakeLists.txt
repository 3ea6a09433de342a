find_package(nlohmann_json 3.10 REQUIRED)

add_executable(mote_io_tests
  random_desc.cpp
  random_render.cpp
  angles_test.cpp
  json_document_test.cpp
  emitter_json_test.cpp
  emitter_errors_test.cpp
  binary_test.cpp
  scene_test.cpp
  motion_test.cpp
  snapshot_test.cpp
  snapshot_state_test.cpp
  save_test.cpp
  hash_test.cpp
  look_file_test.cpp
  migrate_test.cpp
  samples_test.cpp
  schema_test.cpp
  fuzz_corpus_test.cpp
  layout_test.cpp
  render_settings_test.cpp
  look_mesh_test.cpp
  spawn_mesh_test.cpp
  json_messages_test.cpp
  file_messages_test.cpp
  collider_files_test.cpp
  trace_file_test.cpp
  ${PROJECT_SOURCE_DIR}/tests/fuzz/fuzz_targets.cpp
)
target_link_libraries(mote_io_tests PRIVATE mote::io nlohmann_json::nlohmann_json GTest::gtest_main)
# Some tests check internals (the migration runner, the enum tables).
target_include_directories(mote_io_tests PRIVATE ${PROJECT_SOURCE_DIR}/src/io ${PROJECT_SOURCE_DIR}/tests/fuzz)
target_compile_definitions(mote_io_tests PRIVATE MOTE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
mote_target_defaults(mote_io_tests)
gtest_discover_tests(mote_io_tests TEST_PREFIX "io." DISCOVERY_TIMEOUT 60)

# Writes the sample files of the current version (see samples.hpp).
add_executable(mote_io_make_samples make_samples.cpp)
target_link_libraries(mote_io_make_samples PRIVATE mote::io)
mote_target_defaults(mote_io_make_samples)
