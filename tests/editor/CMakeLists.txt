# The editor's model, driven without a window: every command, undo and redo,
# play/stop, the timeline, files and live reload. The window's smoke test
# (under Xvfb) is in smoke.cmake.
if(NOT TARGET mote_editor_model)
  return()
endif()

find_package(nlohmann_json 3.10 REQUIRED)
add_executable(mote_editor_tests
  document_test.cpp
  history_test.cpp
  edit_test.cpp
  play_test.cpp
  timeline_test.cpp
  file_test.cpp
  reload_test.cpp
  look_files_test.cpp
  script_test.cpp
  collider_test.cpp
  force_field_test.cpp
  collider_geometry_test.cpp
  support_test.cpp
)
target_link_libraries(mote_editor_tests PRIVATE mote::editor_model nlohmann_json::nlohmann_json GTest::gtest_main)
target_compile_definitions(mote_editor_tests PRIVATE
  MOTE_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  $<$<TARGET_EXISTS:mote::presets>:MOTE_EDITOR_PRESETS>)
mote_target_defaults(mote_editor_tests)
gtest_discover_tests(mote_editor_tests TEST_PREFIX "editor." DISCOVERY_TIMEOUT 60)

if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/smoke.cmake)
  include(${CMAKE_CURRENT_SOURCE_DIR}/smoke.cmake)
endif()
