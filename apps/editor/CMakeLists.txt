# mote-editor: author, play and tune emitters in a window.
#
# Two targets, as Dear ImGui keeps its core apart from its backends:
#  - mote_editor_model: the editor's state and commands (document, undo,
#    play/stop, timeline, live reload). No ImGui, no OpenGL: tests/editor
#    drives it without a window.
#  - mote-editor: GLFW + Dear ImGui drawing that state and issuing commands.

find_package(nlohmann_json 3.10 REQUIRED)

add_library(mote_editor_model
  model/document.cpp
  model/history.cpp
  model/simulation.cpp
  model/editor.cpp
  model/editor_colliders.cpp
  model/editor_force_fields.cpp
  model/editor_look_files.cpp
  model/editor_collider_geometry.cpp
  model/file_watch.cpp
  model/profiler.cpp
  model/recent_files.cpp
  model/script.cpp
  model/script_commands.cpp
)
add_library(mote::editor_model ALIAS mote_editor_model)
target_include_directories(mote_editor_model PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/model)
target_link_libraries(mote_editor_model
  PUBLIC mote::core mote::io mote::render_data
  PRIVATE nlohmann_json::nlohmann_json)
if(TARGET mote::presets)
  target_link_libraries(mote_editor_model PRIVATE mote::presets)
  target_compile_definitions(mote_editor_model PRIVATE MOTE_EDITOR_PRESETS)
endif()
mote_target_defaults(mote_editor_model)

# Off: the model and its tests only, for machines without GLFW and Dear ImGui.
option(MOTE_BUILD_EDITOR_WINDOW "Build the mote-editor window (GLFW + Dear ImGui), not only its model" ON)
if(MOTE_BUILD_EDITOR_WINDOW AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/ui/CMakeLists.txt)
  add_subdirectory(ui)
endif()
