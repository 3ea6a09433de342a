# Smoke tests of the mote-editor window, included by tests/editor/CMakeLists.txt.
#
# The editor opens a real window, so these need an X server: they run under
# xvfb-run (Mesa's llvmpipe draws), and are added only when mote-editor is
# built and xvfb-run is found. Each test runs this same file in script mode
# (cmake -P), which starts the editor with a --script and checks its exit
# status, then, for editor.smoke, the screenshots it wrote
# (check_screenshot.cpp). Scripts step exactly one tick per frame, so nothing
# depends on how fast the machine is.

if(NOT CMAKE_SCRIPT_MODE_FILE)
  # ---- Configure: define the tests ------------------------------------------
  find_program(MOTE_XVFB_RUN xvfb-run)
  if(TARGET mote-editor AND TARGET mote::render)
    set(editor_smoke_dir ${CMAKE_CURRENT_BINARY_DIR}/editor_smoke)
    file(MAKE_DIRECTORY ${editor_smoke_dir})

    # Bad usage is refused before any window opens: no display needed.
    add_test(NAME editor.bad_size COMMAND ${CMAKE_COMMAND} -DEDITOR=$<TARGET_FILE:mote-editor>
             "-DARGS=--size|12by7" -DEXPECT_EXIT=2 -DEXPECT_STDERR=--size -DWORKDIR=${editor_smoke_dir}
             -P ${CMAKE_CURRENT_LIST_FILE})
    add_test(NAME editor.bad_script COMMAND ${CMAKE_COMMAND} -DEDITOR=$<TARGET_FILE:mote-editor>
             "-DSCRIPT=play+frames x" -DEXPECT_EXIT=2 "-DEXPECT_STDERR=frames x"
             -DWORKDIR=${editor_smoke_dir} -P ${CMAKE_CURRENT_LIST_FILE})

    if(MOTE_XVFB_RUN)
      add_executable(mote_check_screenshot ${CMAKE_CURRENT_LIST_DIR}/check_screenshot.cpp)
      target_link_libraries(mote_check_screenshot PRIVATE mote::render)
      mote_target_defaults(mote_check_screenshot)

      set(scene ${PROJECT_SOURCE_DIR}/scenes/fountain.scene.json)
      set(common -DEDITOR=$<TARGET_FILE:mote-editor> -DXVFB_RUN=${MOTE_XVFB_RUN} -DWORKDIR=${editor_smoke_dir})
      # The fountain before and after 120 ticks of play: a drawn window, and
      # the particles in the viewport.
      add_test(NAME editor.smoke COMMAND ${CMAKE_COMMAND} ${common} -DCHECK=$<TARGET_FILE:mote_check_screenshot>
               "-DARGS=${scene}|--size|1280x800" "-DSCRIPT=screenshot before.png+play+frames 120+screenshot after.png+quit"
               -DEXPECT_EXIT=0 -P ${CMAKE_CURRENT_LIST_FILE})
      # A failing command makes the exit status 1, with its message.
      add_test(NAME editor.script_failure COMMAND ${CMAKE_COMMAND} ${common}
               "-DARGS=${scene}|--size|640x400" "-DSCRIPT=select nobody+quit"
               -DEXPECT_EXIT=1 "-DEXPECT_STDERR=no instance is named \"nobody\"" -P ${CMAKE_CURRENT_LIST_FILE})
      # Play, stop: the scene is as it was, so saved it is the very bytes of
      # the file opened (Mote writes every field), and it reads back.
      add_test(NAME editor.play_stop_save COMMAND ${CMAKE_COMMAND} ${common}
               "-DARGS=${scene}|--size|640x400"
               "-DSCRIPT=play+frames 10+stop+save ${editor_smoke_dir}/saved.scene.json+open ${editor_smoke_dir}/saved.scene.json+quit"
               "-DEXPECT_SAME=${scene}|${editor_smoke_dir}/saved.scene.json"
               -DEXPECT_EXIT=0 -P ${CMAKE_CURRENT_LIST_FILE})
      # A save while playing is refused (stop drops the play-time edits): exit 1, the file not written.
      add_test(NAME editor.save_while_playing COMMAND ${CMAKE_COMMAND} ${common}
               "-DARGS=${scene}|--size|640x400"
               "-DSCRIPT=play+frames 2+save ${editor_smoke_dir}/never.scene.json+quit"
               -DEXPECT_EXIT=1 "-DEXPECT_STDERR=stop first" "-DEXPECT_ABSENT=${editor_smoke_dir}/never.scene.json"
               -P ${CMAKE_CURRENT_LIST_FILE})
      # World colliders through the window: added and edited (the Hierarchy's
      # Colliders section drawn with them), an edit undone and redone, saved,
      # and the saved file opened: select_collider fails (exit 1) unless the
      # collider came back from it.
      add_test(NAME editor.collider_script COMMAND ${CMAKE_COMMAND} ${common}
               "-DARGS=${scene}|--size|640x400"
               "-DSCRIPT=add_collider capsule+edit_collider name paddle+edit_collider kinematic true+edit_collider motion line+frames 5+edit_collider radius 0.3+undo+redo+save ${editor_smoke_dir}/colliders.scene.json+open ${editor_smoke_dir}/colliders.scene.json+select_collider paddle+frames 2+quit"
               -DEXPECT_EXIT=0 -P ${CMAKE_CURRENT_LIST_FILE})
      # A heightfield and a mesh collider through the window: their geometry
      # fields drawn while they are respaced, scaled and read from a file
      # (relative to the fountain's folder); a refused edit exits 1.
      add_test(NAME editor.collider_geometry_script COMMAND ${CMAKE_COMMAND} ${common}
               "-DARGS=${scene}|--size|640x400"
               "-DSCRIPT=add_collider heightfield+frames 2+edit_collider heightfield.cell_size 0.3 0.2+edit_collider heightfield.height_scale 2+frames 2+add_collider mesh+frames 2+edit_collider mesh meshes/roof.obj+frames 5+undo+redo+frames 2+quit"
               -DEXPECT_EXIT=0 -P ${CMAKE_CURRENT_LIST_FILE})
      set(window_tests editor.smoke editor.script_failure editor.play_stop_save editor.save_while_playing
          editor.collider_script editor.collider_geometry_script)
      # LIBGL_ALWAYS_SOFTWARE: llvmpipe whatever the machine has. The leak
      # check is off because Mesa and X leave allocations at exit that are
      # not ours (as for the render tests); our own leaks are caught by the
      # model's tests. XDG_CONFIG_HOME keeps the recent-files list out of $HOME.
      set_tests_properties(${window_tests} PROPERTIES
        ENVIRONMENT "LIBGL_ALWAYS_SOFTWARE=1;ASAN_OPTIONS=detect_leaks=0;XDG_CONFIG_HOME=${editor_smoke_dir}/config"
        TIMEOUT 600 RESOURCE_LOCK x_display)
    endif()
  endif()
  return()
endif()

# ---- Script mode: run one test ----------------------------------------------
# -DEDITOR=path [-DARGS=a|b|c] [-DSCRIPT=command+command: --script, '+' for ';']
# -DEXPECT_EXIT=n [-DEXPECT_STDERR=text] [-DXVFB_RUN=path]
# [-DCHECK=path: also check before.png and after.png] -DWORKDIR=dir
string(REPLACE "|" ";" args "${ARGS}")
set(command ${EDITOR} ${args})
if(DEFINED SCRIPT)
  # Kept as one argument: an escaped ';' inside a quoted list element.
  string(REPLACE "+" "\\;" script "${SCRIPT}")
  list(APPEND command --script "${script}")
endif()
set(status_file ${WORKDIR}/exit_status)
file(REMOVE ${status_file})
if(XVFB_RUN)
  # not set(): it would expand the escaped ';'
  list(PREPEND command ${XVFB_RUN} -a -s "-screen 0 1280x800x24" sh ${CMAKE_CURRENT_LIST_DIR}/record_exit.sh ${status_file})
endif()
if(CHECK)
  file(REMOVE ${WORKDIR}/before.png ${WORKDIR}/after.png)
endif()
if(DEFINED EXPECT_SAME)
  string(REPLACE "|" ";" same "${EXPECT_SAME}")
  list(GET same 1 written)
  file(REMOVE ${written})
endif()
if(DEFINED EXPECT_ABSENT)
  file(REMOVE ${EXPECT_ABSENT})
endif()
execute_process(COMMAND ${command} WORKING_DIRECTORY ${WORKDIR} RESULT_VARIABLE status
                OUTPUT_VARIABLE out ERROR_VARIABLE err TIMEOUT 540)
if(EXISTS ${status_file})
  file(STRINGS ${status_file} status LIMIT_COUNT 1)  # the editor's own, not xvfb-run's
endif()
message(STATUS "mote-editor ${ARGS} --script \"${SCRIPT}\"\nexit status ${status}\nstdout:\n${out}\nstderr:\n${err}")
if(NOT "${status}" STREQUAL "${EXPECT_EXIT}")
  message(FATAL_ERROR "expected exit status ${EXPECT_EXIT}, got ${status}")
endif()
if(DEFINED EXPECT_STDERR)
  string(FIND "${err}" "${EXPECT_STDERR}" at)
  if(at EQUAL -1)
    message(FATAL_ERROR "stderr does not mention \"${EXPECT_STDERR}\"")
  endif()
endif()
if(DEFINED EXPECT_SAME)
  # The same scene, byte for byte, but for the header the writer sets: the
  # format version it writes and "generator", the Mote that wrote it.
  list(GET same 0 original)
  set(header_pattern "\n  \"version\": [0-9]+,\n(  \"generator\": \"[^\"]*\",\n)?")
  file(READ ${original} before)
  file(READ ${written} after)
  string(REGEX REPLACE "${header_pattern}" "\n" before "${before}")
  string(REGEX REPLACE "${header_pattern}" "\n" after "${after}")
  if(NOT before STREQUAL after)
    message(FATAL_ERROR "${written} is not the same scene as ${original}")
  endif()
endif()
if(DEFINED EXPECT_ABSENT AND EXISTS ${EXPECT_ABSENT})
  message(FATAL_ERROR "${EXPECT_ABSENT} was written")
endif()
if(CHECK)
  # "mote-editor: wrote after.png (1280x800), viewport 260,64 632x553": the
  # viewport's image in the screenshot's pixels.
  if(NOT out MATCHES "wrote after\\.png \\([0-9]+x[0-9]+\\), viewport ([0-9]+),([0-9]+) ([0-9]+)x([0-9]+)")
    message(FATAL_ERROR "the editor did not report writing after.png with its viewport")
  endif()
  execute_process(COMMAND ${CHECK} ${WORKDIR}/before.png ${WORKDIR}/after.png
                          --region ${CMAKE_MATCH_1} ${CMAKE_MATCH_2} ${CMAKE_MATCH_3} ${CMAKE_MATCH_4}
                  RESULT_VARIABLE check_status OUTPUT_VARIABLE check_out ERROR_VARIABLE check_err)
  message(STATUS "${check_out}${check_err}")
  if(NOT check_status EQUAL 0)
    message(FATAL_ERROR "the screenshots do not show the fountain (exit status ${check_status})")
  endif()
endif()
