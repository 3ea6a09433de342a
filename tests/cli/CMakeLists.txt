# The mote executable itself: scene files in, exit status and messages out.
# Each test runs the real binary through check_command.cmake.
if(NOT TARGET mote)
  return()
endif()

set(check ${CMAKE_CURRENT_SOURCE_DIR}/check_command.cmake)
set(scenes ${PROJECT_SOURCE_DIR}/scenes)
set(data ${CMAKE_CURRENT_SOURCE_DIR}/data)
set(out ${CMAKE_CURRENT_BINARY_DIR}/out)
file(MAKE_DIRECTORY ${out})

# mote_cli_test(NAME EXIT code ARGS a b c [STDOUT regex] [STDERR regex] [FILE path])
function(mote_cli_test name)
  cmake_parse_arguments(T "" "EXIT;STDOUT;STDERR;FILE" "ARGS" ${ARGN})
  list(JOIN T_ARGS "|" joined)
  set(defs -DMOTE=$<TARGET_FILE:mote> "-DARGS=${joined}" -DEXPECT_EXIT=${T_EXIT} -DWORKDIR=${out})
  if(DEFINED T_STDOUT)
    list(APPEND defs "-DEXPECT_STDOUT=${T_STDOUT}")
  endif()
  if(DEFINED T_STDERR)
    list(APPEND defs "-DEXPECT_STDERR=${T_STDERR}")
  endif()
  if(DEFINED T_FILE)
    list(APPEND defs "-DEXPECT_FILE=${T_FILE}" "-DREMOVE=${T_FILE}")
  endif()
  add_test(NAME cli.${name} COMMAND ${CMAKE_COMMAND} ${defs} -P ${check})
endfunction()

# mote run
mote_cli_test(run_builtin EXIT 0 ARGS run --frames 30
              STDOUT "mote run: built-in fountain, 30 frames")
# mote_same_hash_test(NAME A "a|b|c" B "d|e"): both runs end in the same state hash.
function(mote_same_hash_test name)
  cmake_parse_arguments(T "" "A;B" "" ${ARGN})
  add_test(NAME cli.${name} COMMAND ${CMAKE_COMMAND} -DMOTE=$<TARGET_FILE:mote> "-DARGS_A=${T_A}" "-DARGS_B=${T_B}"
                                    -DWORKDIR=${out} -P ${CMAKE_CURRENT_SOURCE_DIR}/same_hash.cmake)
endfunction()

# The sample scene is the built-in fountain: the same state hash.
mote_cli_test(run_sample_scene EXIT 0 ARGS run ${scenes}/fountain.scene.json --frames 120
              STDOUT "fountain.scene.json, 120 frames.*fountain .*state hash [0-9a-f]+")
mote_same_hash_test(sample_scene_is_the_builtin A "run|${scenes}/fountain.scene.json|--frames|120" B "run|--frames|120")
mote_cli_test(run_moving_scene EXIT 0 ARGS run ${data}/moving.scene.json --frames 60 --json
              STDOUT "\"emitters\"")
mote_cli_test(run_broken_scene EXIT 1 ARGS run ${data}/broken.scene.json
              STDERR "broken.scene.json:2:57: emitters\\[0\\]\\.emitter\\.render\\.size\\.scale: each must be > 0, got \\[0\\.1, -1, 0\\.1\\]\nmote run: [^\n]*broken.scene.json:3:16: emitters\\[1\\]\\.emitter: cannot read \"missing\\.emitter\\.json\": No such file or directory\n")
mote_cli_test(run_missing_file EXIT 1 ARGS run ${data}/no_such.scene.json STDERR "cannot read the file")
mote_cli_test(run_bad_option EXIT 2 ARGS run --frobnicate STDERR "--frobnicate")
mote_cli_test(run_bad_frames EXIT 2 ARGS run --frames 0)

# mote validate / convert
mote_cli_test(validate_ok EXIT 0 ARGS validate ${scenes}/fountain.scene.json ${data}/lit.emitter.json
              STDOUT "fountain.scene.json: ok\n.*lit.emitter.json: ok\n")
mote_cli_test(validate_broken EXIT 1 ARGS validate ${scenes}/fountain.scene.json ${data}/broken.scene.json
              STDOUT "fountain.scene.json: ok\n.*broken.scene.json: invalid\n"
              STDERR "render\\.size\\.scale: each must be > 0")
mote_cli_test(validate_no_files EXIT 2 ARGS validate)
mote_cli_test(convert_scene_to_binary EXIT 0 ARGS convert ${scenes}/fountain.scene.json ${out}/fountain.scene.bin
              FILE ${out}/fountain.scene.bin)
mote_cli_test(convert_emitter_to_binary EXIT 0 ARGS convert ${data}/lit.emitter.json ${out}/lit.emitter.bin
              FILE ${out}/lit.emitter.bin)
mote_cli_test(convert_bad_extension EXIT 2 ARGS convert ${data}/lit.emitter.json ${out}/lit.txt STDERR "must end in")
mote_cli_test(convert_broken EXIT 1 ARGS convert ${data}/broken.scene.json ${out}/broken.scene.bin)
# The binary scene plays as the JSON one did.
mote_same_hash_test(run_binary_scene A "run|${out}/fountain.scene.bin|--frames|120"
                    B "run|${scenes}/fountain.scene.json|--frames|120")
set_tests_properties(cli.run_binary_scene PROPERTIES DEPENDS cli.convert_scene_to_binary)
mote_cli_test(validate_converted EXIT 0 ARGS validate ${out}/lit.emitter.bin STDOUT "lit.emitter.bin: ok")
set_tests_properties(cli.validate_converted PROPERTIES DEPENDS cli.convert_emitter_to_binary)

# mote render: small images, only where the renderer is built.
if(TARGET mote::render)
  mote_cli_test(render_sample_scene EXIT 0
                ARGS render ${scenes}/fountain.scene.json --size 64x64 --frame 30 --samples 1 -o ${out}/fountain.png
                STDOUT "wrote .*fountain.png" FILE ${out}/fountain.png)
  mote_cli_test(render_moving_scene EXIT 0
                ARGS render ${data}/moving.scene.json --size 64x64 --frame 20 --samples 1 -o ${out}/moving.png
                FILE ${out}/moving.png)
  mote_cli_test(render_broken_scene EXIT 1 ARGS render ${data}/broken.scene.json --size 64x64
                STDERR "broken.scene.json:2:57: emitters\\[0\\]\\.emitter\\.render\\.size\\.scale")
  mote_cli_test(render_bad_size EXIT 2 ARGS render ${scenes}/fountain.scene.json --size 64by64 STDERR "--size")
  # Mesa's llvmpipe leaves a few allocations at exit that are not ours; under
  # AddressSanitizer the leak check would fail every run that made a context,
  # as in tests/render. Mote's own leaks are caught by every other test.
  set_tests_properties(cli.render_sample_scene cli.render_moving_scene PROPERTIES ENVIRONMENT "ASAN_OPTIONS=detect_leaks=0")
endif()
