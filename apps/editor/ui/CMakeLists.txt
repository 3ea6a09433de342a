# mote-editor: GLFW + Dear ImGui drawing the editor's model (apps/editor/model)
# and issuing its commands. One file per window or widget; app.cpp is the
# frame loop that glues them together.
find_package(PkgConfig REQUIRED)
find_package(glfw3 3.3 REQUIRED)
find_package(CLI11 CONFIG REQUIRED)
pkg_check_modules(IMGUI REQUIRED IMPORTED_TARGET imgui)
if(NOT TARGET PkgConfig::EPOXY)
  pkg_check_modules(EPOXY REQUIRED IMPORTED_TARGET epoxy)
endif()

add_executable(mote-editor
  main.cpp
  app.cpp
  script_runner.cpp
  offscreen_target.cpp
  layout.cpp
  menu_bar.cpp
  file_actions.cpp
  file_dialogs.cpp
  status_bar.cpp
  viewport_window.cpp
  look_previews.cpp
  hierarchy_window.cpp
  collider_list.cpp
  force_field_list.cpp
  motion_fields.cpp
  workspace_window.cpp
  workspace_spawning.cpp
  workspace_initial_values.cpp
  workspace_status.cpp
  workspace_physics.cpp
  workspace_forces.cpp
  workspace_sub_emitters.cpp
  workspace_render.cpp
  field_widgets.cpp
  curve_editor.cpp
  trail_preview.cpp
  playback_window.cpp
  timeline_window.cpp
  physics_settings_window.cpp
  profiler_window.cpp
)

# Dear ImGui's headers are not written for -Wconversion and -Wshadow; CMake
# includes an imported target's directories as system headers, so only our
# code is held to the warnings. Backends: <backends/imgui_impl_glfw.h>.
target_link_libraries(mote-editor PRIVATE
  mote::editor_model mote::render mote::io
  PkgConfig::IMGUI PkgConfig::EPOXY glfw CLI11::CLI11 ${CMAKE_DL_LIBS})
# GL comes from libepoxy: GLFW's header must not include the system's gl.h
# (set here, so no file depends on the order of its includes).
target_compile_definitions(mote-editor PRIVATE GLFW_INCLUDE_NONE)
if(TARGET mote::presets)
  target_link_libraries(mote-editor PRIVATE mote::presets)
  target_compile_definitions(mote-editor PRIVATE MOTE_EDITOR_PRESETS)
endif()
mote_target_defaults(mote-editor)
