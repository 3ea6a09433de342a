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

# json_check FILE: exactly one JSON object or array, nothing after it
# (nlohmann::json::parse), for the tests marked JSON.
find_package(nlohmann_json 3.10 REQUIRED)
add_executable(mote_json_check json_check.cpp)
target_link_libraries(mote_json_check PRIVATE nlohmann_json::nlohmann_json)
mote_target_defaults(mote_json_check)

# mote_cli_test(NAME EXIT code ARGS a b c [STDOUT regex] [STDERR regex] [FILE path] [JSON])
# JSON: stdout must be one JSON document and nothing else.
function(mote_cli_test name)
  cmake_parse_arguments(T "JSON" "EXIT;STDOUT;STDERR;FILE" "ARGS" ${ARGN})
  list(JOIN T_ARGS "|" joined)
  set(defs -DMOTE=$<TARGET_FILE:mote> "-DARGS=${joined}" -DEXPECT_EXIT=${T_EXIT} -DWORKDIR=${out} -DNAME=cli.${name})
  if(DEFINED T_STDOUT)
    list(APPEND defs "-DEXPECT_STDOUT=${T_STDOUT}")
  endif()
  if(DEFINED T_STDERR)
    list(APPEND defs "-DEXPECT_STDERR=${T_STDERR}")
  endif()
  if(DEFINED T_FILE)
    list(APPEND defs "-DEXPECT_FILE=${T_FILE}" "-DREMOVE=${T_FILE}")
  endif()
  if(T_JSON)
    list(APPEND defs -DEXPECT_JSON=1 -DJSON_CHECK=$<TARGET_FILE:mote_json_check>)
  endif()
  add_test(NAME cli.${name} COMMAND ${CMAKE_COMMAND} ${defs} -P ${check})
endfunction()

# The JSON check itself, with `cmake -E echo TEXT` standing in for mote: one
# document passes; text after it, a second document or a bare number fail.
function(json_check_test name verdict text)
  add_test(NAME cli.json_check.${name}
           COMMAND ${CMAKE_COMMAND} -DMOTE=${CMAKE_COMMAND} "-DARGS=-E|echo|${text}" -DEXPECT_EXIT=0 -DEXPECT_JSON=1
                   -DJSON_CHECK=$<TARGET_FILE:mote_json_check> -DWORKDIR=${out} -DNAME=cli.json_check.${name}
                   -P ${check})
  if(verdict STREQUAL "rejected")
    set_tests_properties(cli.json_check.${name} PROPERTIES PASS_REGULAR_EXPRESSION "stdout is not one JSON document")
  endif()
endfunction()
json_check_test(one_document accepted "{\"a\": [1, 2], \"b\": {}}")
json_check_test(trailing_text rejected "{\"a\": 1} mote run: wrote x")
json_check_test(two_documents rejected "{\"a\": 1} {\"b\": 2}")
json_check_test(leading_text rejected "wrote x {\"a\": 1}")
json_check_test(a_number rejected "42")

# mote run
mote_cli_test(run_builtin EXIT 0 ARGS run --frames 30
              STDOUT "mote run: built-in fountain, 30 frames")
# mote_same_hash_test(NAME A "a|b|c" B "d|e" [SETUP "f|g"]): both runs end in
# the same state hash; SETUP runs first (and must succeed).
function(mote_same_hash_test name)
  cmake_parse_arguments(T "" "A;B;SETUP" "" ${ARGN})
  set(defs -DMOTE=$<TARGET_FILE:mote> "-DARGS_A=${T_A}" "-DARGS_B=${T_B}" -DWORKDIR=${out})
  if(DEFINED T_SETUP)
    list(APPEND defs "-DSETUP=${T_SETUP}")
  endif()
  add_test(NAME cli.${name} COMMAND ${CMAKE_COMMAND} ${defs} -P ${CMAKE_CURRENT_SOURCE_DIR}/same_hash.cmake)
endfunction()
# mote_different_hash_test(NAME A "a|b" B "c|d" [SETUP "e|f"]): the two runs end
# in different state hashes (what changes the simulation does change it).
function(mote_different_hash_test name)
  cmake_parse_arguments(T "" "A;B;SETUP" "" ${ARGN})
  set(defs -DMOTE=$<TARGET_FILE:mote> "-DARGS_A=${T_A}" "-DARGS_B=${T_B}" -DWORKDIR=${out} -DEXPECT_DIFFERENT=1)
  if(DEFINED T_SETUP)
    list(APPEND defs "-DSETUP=${T_SETUP}")
  endif()
  add_test(NAME cli.${name} COMMAND ${CMAKE_COMMAND} ${defs} -P ${CMAKE_CURRENT_SOURCE_DIR}/same_hash.cmake)
endfunction()

# mote_export_test(NAME SCENE file FORMAT f FRAMES n EVERY k [ARGS a b]): the
# files parse and hold what `mote run --json` reports (check_export.cmake);
# ARGS, more stepping options for every command, must change the last file.
function(mote_export_test name)
  cmake_parse_arguments(T "" "SCENE;FORMAT;FRAMES;EVERY" "ARGS" ${ARGN})
  list(JOIN T_ARGS "|" joined)
  add_test(NAME cli.${name} COMMAND ${CMAKE_COMMAND} -DMOTE=$<TARGET_FILE:mote> -DSCENE=${T_SCENE} -DFORMAT=${T_FORMAT}
                                    -DFRAMES=${T_FRAMES} -DEVERY=${T_EVERY} -DDIR=${out}/${name} "-DARGS=${joined}"
                                    -P ${CMAKE_CURRENT_SOURCE_DIR}/check_export.cmake)
endfunction()

# The sample scene is the built-in fountain: the same state hash.
mote_cli_test(run_sample_scene EXIT 0 ARGS run ${scenes}/fountain.scene.json --frames 120
              STDOUT "fountain.scene.json, 120 frames.*fountain .*state hash [0-9a-f]+")
mote_same_hash_test(sample_scene_is_the_builtin A "run|${scenes}/fountain.scene.json|--frames|120" B "run|--frames|120")
mote_cli_test(run_moving_scene EXIT 0 ARGS run ${data}/moving.scene.json --frames 60 --json JSON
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

# Every subcommand: --help succeeds and names its usage; an unknown option is
# bad usage (exit status 2, the complaint and a pointer to --help on stderr).
foreach(command run export render validate convert info new bench)
  mote_cli_test(${command}_help EXIT 0 ARGS ${command} --help STDOUT "Usage: mote ${command}")
  mote_cli_test(${command}_unknown_option EXIT 2 ARGS ${command} --frobnicate STDERR "Run with --help")
endforeach()
# mote bench: the --quick smoke runs. Each writes its --json file, which must
# be one JSON document.
mote_cli_test(bench_emitters_quick EXIT 0 ARGS bench emitters --quick --threads 2 --json ${out}/bench_emitters.json
              STDOUT "mote bench emitters: 16 copies of .*fountain.scene.json.*speed-up, 2 threads over 1.*state hash: the same on 1 and 2 threads"
              FILE ${out}/bench_emitters.json)
add_test(NAME cli.bench_emitters_quick_json COMMAND mote_json_check ${out}/bench_emitters.json)
set_tests_properties(cli.bench_emitters_quick_json PROPERTIES DEPENDS cli.bench_emitters_quick)
# Rain on 0 and 10 colliders: particles hit them, and 1 and 2 threads agree.
mote_cli_test(bench_colliders_quick EXIT 0 ARGS bench colliders --quick --counts 0 10 --json ${out}/bench_colliders.json
              STDOUT "mote bench colliders: 20000 sphere particles.*\n +10 +2 +[0-9.]+ +[0-9.]+ +[0-9.]+ +[1-9][0-9]* .*state hashes: the same on 1 and N threads for every count"
              FILE ${out}/bench_colliders.json)
add_test(NAME cli.bench_colliders_quick_json COMMAND mote_json_check ${out}/bench_colliders.json)
mote_cli_test(bench_groups_quick EXIT 0 ARGS bench groups --quick --json ${out}/bench_groups.json
              STDOUT "mote bench groups: .*\n +1000 +group +1 +[0-9.]+ .*\n +1000 +group +2 .*state hashes: the same on 1 and N threads for every group"
              FILE ${out}/bench_groups.json)
add_test(NAME cli.bench_groups_quick_json COMMAND mote_json_check ${out}/bench_groups.json)
set_tests_properties(cli.bench_groups_quick_json PROPERTIES DEPENDS cli.bench_groups_quick)
set_tests_properties(cli.bench_colliders_quick_json PROPERTIES DEPENDS cli.bench_colliders_quick)
mote_cli_test(bench_scaling_quick EXIT 0 ARGS bench scaling --quick --threads 2 --json ${out}/bench_scaling.json
              STDOUT "memory floor: STREAM triad [^\n]*\ntriad: [0-9.]+ GB/s on 1 thread, [0-9.]+ GB/s on 2 threads\n.*x floor\n.*free fall, points, box boundary +50000 .* [0-9.]+ +[0-9.]+ +[0-9.]+ +[0-9.]+\n"
              FILE ${out}/bench_scaling.json)
add_test(NAME cli.bench_scaling_quick_json COMMAND mote_json_check ${out}/bench_scaling.json)
set_tests_properties(cli.bench_scaling_quick_json PROPERTIES DEPENDS cli.bench_scaling_quick)
# --no-triad: the table straight after the title, without the floor's columns.
mote_cli_test(bench_scaling_no_triad EXIT 0 ARGS bench scaling --quick --threads 2 --no-triad
              STDOUT "^mote bench scaling: [^\n]*\nworkload [^\n]* speed-up\n")

mote_cli_test(help EXIT 0 ARGS --help
              STDOUT "Usage: mote .*run.*export.*convert.*info.*new.*Exit status: 0 success, 1 a failed check.*2 bad usage")
mote_cli_test(no_subcommand EXIT 2 ARGS STDERR "subcommand")

# mote run: stepping options
mote_cli_test(run_builtin_json EXIT 0 ARGS run --frames 30 --json JSON
              STDOUT "\"scene\": \"built-in fountain\".*\"particles\": 300,.*\"state_hash\"")
mote_cli_test(run_summary_columns EXIT 0 ARGS run ${scenes}/fountain.scene.json --frames 30 --progress none
              STDOUT "emitter +particles +peak +spawned +killed +collisions +boundary +ms/step +ms/step\n.*per frame +per frame +median +worst\nfountain +300 +300 +300 +0 ")
# Time a run did not simulate is said. Frames of 2 s at 1/60 s fixed steps,
# 8 at most, whole steps dropped and the fraction kept: fixed_dt as a float
# is a hair over 1/60, so the first frame drops 111 steps, the next two 112
# each (335 steps, 5.58333 s). A burst every 0.1 ms at
# 1000x: 16.67 s of emitter time per update, of which the shot cap
# (100,000) lets 10 s through.
mote_cli_test(run_reports_dropped_frame_time EXIT 0
              ARGS run ${scenes}/fountain.scene.json --frames 3 --dt 2 --mode fixed-step --progress none
              STDOUT "\ndropped 5.58333 s of frame time: more than world.max_substeps fixed steps were due\n")
mote_cli_test(run_reports_dropped_emission EXIT 0 ARGS run ${data}/shot_storm.emitter.json --frames 1 --progress none
              STDOUT "\n[a-z_]+: dropped 6.666[0-9]* s of emission: more cycles or shots were due")
mote_cli_test(run_reports_dropped_time_json EXIT 0 ARGS run ${data}/shot_storm.emitter.json --frames 1 --json JSON
              STDOUT "\"dropped_time\": 0.0,.*\"dropped_time\": 6.666")
mote_same_hash_test(run_seconds_is_frames A "run|${scenes}/fountain.scene.json|--seconds|1" B "run|${scenes}/fountain.scene.json|--frames|60")
mote_cli_test(run_seconds_rounds_up EXIT 0 ARGS run --seconds 0.51 --dt 0.1 --json JSON STDOUT "\"frames\": 6,")
# More frames than --frames allows is bad usage, not a quiet clamp (which
# would run 100000000 frames: the timeout fails it).
mote_cli_test(run_seconds_over_limit EXIT 2 ARGS run --seconds 101 --dt 0.000001
              STDERR "^mote run: --seconds 101 is [0-9]+ frames of 9.99999997e-07 s \\(--dt\\), over the limit of 100000000 frames \\([0-9.]+ s at this --dt\\)\n$")
set_tests_properties(cli.run_seconds_over_limit PROPERTIES TIMEOUT 60)
mote_cli_test(export_seconds_over_limit EXIT 2 ARGS export -o ${out}/over_limit --seconds 2000000 --every 100000000
              STDERR "mote export: --seconds 2000000 is [0-9]+ frames of 0.0166666675 s \\(--dt\\), over the limit of 100000000 frames")
set_tests_properties(cli.export_seconds_over_limit PROPERTIES TIMEOUT 60)
mote_cli_test(run_frames_and_seconds EXIT 2 ARGS run --frames 10 --seconds 1 STDERR "excludes")
mote_cli_test(run_bad_mode EXIT 2 ARGS run --mode warp STDERR "--mode")
mote_cli_test(run_bad_solver EXIT 2 ARGS run --solver magic STDERR "--solver")
mote_cli_test(run_bad_threads EXIT 2 ARGS run --threads -1 STDERR "--threads")
mote_cli_test(run_reference_solver EXIT 0 ARGS run ${scenes}/fountain.scene.json --frames 20 --solver reference
              --progress none STDOUT "solver reference")
mote_cli_test(run_engine_mode EXIT 0 ARGS run --frames 20 --mode engine --json JSON STDOUT "\"mode\": \"engine_par\"")
# The bits do not depend on the number of threads.
mote_same_hash_test(run_threads_same_hash A "run|${scenes}/fountain.scene.json|--frames|120|--threads|1"
                    B "run|${scenes}/fountain.scene.json|--frames|120|--threads|2")
mote_cli_test(run_threads_reported EXIT 0 ARGS run --frames 5 --threads 2 --json JSON STDOUT "\"threads\": 2,")
# Quality: --iterations, --substeps and --scheme override the scene's world
# settings (and a snapshot's), are reported, and change the bits, the same
# bits every time.
set(fountain ${scenes}/fountain.scene.json)
mote_cli_test(run_quality_json EXIT 0
              ARGS run ${fountain} --frames 30 --iterations 1 --substeps 2 --json JSON
              STDOUT "\"solver\": \"grid\",\n  \"collision_iterations\": 1,\n  \"collision_substeps\": 2,\n  \"collision_scheme\": \"gauss_seidel\",")
mote_cli_test(run_quality_table EXIT 0 ARGS run ${fountain} --frames 30 --substeps 1 --scheme jacobi --progress none
              STDOUT "solver grid \\(2 iterations x 1 substep, jacobi\\), 1 thread\n")
mote_cli_test(run_quality_scene_reported EXIT 0 ARGS run ${fountain} --frames 5 --json JSON
              STDOUT "\"collision_iterations\": 2,\n  \"collision_substeps\": 8,\n  \"collision_scheme\": \"gauss_seidel\",")
mote_different_hash_test(run_quality_changes_hash A "run|${fountain}|--frames|30|--iterations|1|--substeps|1"
                         B "run|${fountain}|--frames|30")
mote_same_hash_test(run_quality_same_hash A "run|${fountain}|--frames|30|--iterations|1|--substeps|1"
                    B "run|${fountain}|--frames|30|--iterations|1|--substeps|1")
# The scene's own values, given on the command line, change nothing.
mote_same_hash_test(run_quality_scene_values A "run|${fountain}|--frames|30|--iterations|2|--substeps|8|--scheme|gauss_seidel"
                    B "run|${fountain}|--frames|30")
mote_different_hash_test(run_scheme_changes_hash A "run|${fountain}|--frames|30|--scheme|jacobi"
                         B "run|${fountain}|--frames|30|--scheme|gauss_seidel")
mote_same_hash_test(run_scheme_same_hash A "run|${fountain}|--frames|30|--scheme|jacobi"
                    B "run|${fountain}|--frames|30|--scheme|jacobi")
# A snapshot keeps the quality it was run with; --resume can change it.
mote_same_hash_test(run_quality_resume
                    SETUP "run|${fountain}|--frames|30|--iterations|1|--substeps|1|--snapshot|${out}/quality.snapshot.bin|--progress|none"
                    A "run|${fountain}|--frames|60|--iterations|1|--substeps|1"
                    B "run|--resume|${out}/quality.snapshot.bin|--frames|30")
mote_different_hash_test(run_quality_resume_override
                         SETUP "run|${fountain}|--frames|30|--iterations|1|--substeps|1|--snapshot|${out}/quality_override.snapshot.bin|--progress|none"
                         A "run|--resume|${out}/quality_override.snapshot.bin|--frames|30|--iterations|2|--substeps|8"
                         B "run|--resume|${out}/quality_override.snapshot.bin|--frames|30")
mote_export_test(export_substeps SCENE ${fountain} FORMAT csv FRAMES 30 EVERY 10 ARGS --substeps 2)
mote_export_test(export_quality_ply SCENE ${fountain} FORMAT ply FRAMES 30 EVERY 15
                 ARGS --iterations 1 --substeps 1 --scheme jacobi)
mote_cli_test(run_help_quality EXIT 0 ARGS run --help
              STDOUT "--iterations [^\n]*\n +Collision passes per substep.*--substeps [^\n]*\n +Collision substeps per update.*--scheme [^\n]*\n +Collision scheme: gauss_seidel or jacobi")
mote_cli_test(export_help_quality EXIT 0 ARGS export --help STDOUT "--iterations .*--substeps .*--scheme ")
# Bad values are bad usage, the option and the value named.
mote_cli_test(run_bad_iterations_zero EXIT 2 ARGS run --iterations 0 STDERR "--iterations[^\n]*0")
mote_cli_test(run_bad_iterations_high EXIT 2 ARGS run --iterations 65 STDERR "--iterations[^\n]*65")
mote_cli_test(run_bad_substeps EXIT 2 ARGS run --substeps abc STDERR "--substeps[^\n]*abc")
mote_cli_test(run_bad_scheme EXIT 2 ARGS run --scheme foo STDERR "--scheme[^\n]*foo")
mote_cli_test(export_bad_iterations EXIT 2 ARGS export -o ${out}/bad --iterations 0 STDERR "--iterations[^\n]*0")
mote_cli_test(export_bad_substeps EXIT 2 ARGS export -o ${out}/bad --substeps 65 STDERR "--substeps[^\n]*65")
mote_cli_test(export_bad_scheme EXIT 2 ARGS export -o ${out}/bad --scheme foo STDERR "--scheme[^\n]*foo")

# An emitter file plays as a scene of one instance, named after the file.
mote_cli_test(run_emitter_file EXIT 0 ARGS run ${data}/lit.emitter.json --frames 30 --progress none
              STDOUT "lit.emitter.json, 30 frames.*\nlit +[0-9]+")
mote_cli_test(run_broken_emitter EXIT 1 ARGS run ${data}/bad_rate.emitter.json
              STDERR "spawning\\.rate: must be in \\[0, 1000000000\\], got -5")

# Progress goes to stderr, never into stdout: JSON stays one document.
mote_cli_test(run_progress_bar EXIT 0 ARGS run --frames 30 --progress bar
              STDERR "\\[#+\\] frame 30/30  300 alive  [0-9.]+ ms/step  0:00 left")
mote_cli_test(run_progress_bar_json EXIT 0 ARGS run --frames 30 --progress bar --json JSON STDERR "frame 30/30")
# Without a terminal, a line every 2 s: a short run prints none.
mote_cli_test(run_progress_lines_quiet EXIT 0 ARGS run --frames 30 STDERR "^$")
mote_cli_test(run_bad_progress EXIT 2 ARGS run --progress loud STDERR "--progress")

# Snapshots: 120 frames in one run, or 60, a snapshot, and 60 more resumed
# from it, end in the same bits.
mote_same_hash_test(run_resume_same_hash
                    SETUP "run|${scenes}/fountain.scene.json|--frames|60|--snapshot|${out}/half.snapshot.bin|--progress|none"
                    A "run|${scenes}/fountain.scene.json|--frames|120"
                    B "run|--resume|${out}/half.snapshot.bin|--frames|60")
mote_same_hash_test(run_resume_moving_scene
                    SETUP "run|${data}/moving.scene.json|--frames|45|--snapshot|${out}/moving.snapshot.bin|--progress|none"
                    A "run|${data}/moving.scene.json|--frames|90"
                    B "run|--resume|${out}/moving.snapshot.bin|--frames|45")
mote_cli_test(run_snapshot EXIT 0 ARGS run --frames 30 --snapshot ${out}/run.snapshot.bin --progress none
              STDOUT "wrote snapshot .*run.snapshot.bin" FILE ${out}/run.snapshot.bin)
mote_cli_test(run_resume_reports EXIT 0 ARGS run --resume ${out}/run.snapshot.bin --frames 10 --json JSON
              STDOUT "\"frames\": 10,\n  \"first_frame\": 30,.*\"resumed\": true")
set_tests_properties(cli.run_resume_reports PROPERTIES DEPENDS cli.run_snapshot)
mote_cli_test(run_resume_and_scene EXIT 2 ARGS run ${scenes}/fountain.scene.json --resume ${out}/run.snapshot.bin
              STDERR "excludes")
mote_cli_test(run_resume_and_seed EXIT 2 ARGS run --resume ${out}/run.snapshot.bin --seed 3 STDERR "excludes")
mote_cli_test(run_resume_missing EXIT 1 ARGS run --resume ${out}/no_such.snapshot.bin STDERR "cannot read the file")
mote_cli_test(run_resume_truncated EXIT 1 ARGS run --resume ${data}/truncated.snapshot.bin STDERR "truncated")

# Snapshots no run could write (snapshot_damage.cpp makes them from
# run.snapshot.bin, well formed but for one impossible thing): `validate` and
# `info` refuse them as a broken file, and so does --resume, before the first
# frame, naming the file and the field. A state per instance, no fewer, no
# more: more crashed the summary, fewer dropped instances without a word.
add_executable(mote_snapshot_damage snapshot_damage.cpp)
target_link_libraries(mote_snapshot_damage PRIVATE mote::io)
mote_target_defaults(mote_snapshot_damage)
set(snapshot_damages more_states fewer_states nan_x over_max nan_time)
foreach(damage ${snapshot_damages})
  add_test(NAME cli.damage_${damage}
           COMMAND mote_snapshot_damage ${out}/run.snapshot.bin ${out}/${damage}.snapshot.bin ${damage})
  set_tests_properties(cli.damage_${damage} PROPERTIES DEPENDS cli.run_snapshot)
endforeach()
set(damage_more_states "state\\.emitters: must hold one state per scene instance \\(1\\), got 2 states")
set(damage_fewer_states "state\\.emitters: must hold one state per scene instance \\(2\\), got 1 states")
set(damage_nan_x "state\\.emitters\\[0\\]\\.particles\\.x\\[17\\]: must be finite and in \\[-1e\\+15, 1e\\+15\\], got nan")
set(damage_over_max "state\\.emitters\\[0\\]\\.particles: must not exceed active\\.spawning\\.max_particles, got 300 > 299")
set(damage_nan_time "time: must be finite, got nan")
foreach(damage ${snapshot_damages})
  set(file ${out}/${damage}.snapshot.bin)
  set(said "^mote run: [^\n]*${damage}\\.snapshot\\.bin: ${damage_${damage}}\n$")
  mote_cli_test(run_resume_${damage} EXIT 1 ARGS run --resume ${file} --frames 3 --progress none STDERR "${said}")
  string(REPLACE "mote run" "mote export" said_export "${said}")
  mote_cli_test(export_resume_${damage} EXIT 1 ARGS export --resume ${file} --frames 3 -o ${out}/export_${damage}
                STDERR "${said_export}")
  mote_cli_test(validate_${damage} EXIT 1 ARGS validate ${file} STDOUT "${damage}\\.snapshot\\.bin: invalid"
                STDERR "${damage}\\.snapshot\\.bin: ${damage_${damage}}")
  mote_cli_test(info_${damage} EXIT 1 ARGS info ${file} STDERR "${damage}\\.snapshot\\.bin: ${damage_${damage}}")
  set_tests_properties(cli.run_resume_${damage} cli.export_resume_${damage} cli.validate_${damage} cli.info_${damage}
                       PROPERTIES DEPENDS cli.damage_${damage})
endforeach()
# A snapshot or export folder that cannot take the files fails before the
# first frame: with a progress bar, nothing but the complaint on stderr.
mote_cli_test(run_snapshot_unwritable EXIT 1 ARGS run --frames 3 --snapshot ${out}/no_such_folder/x.snapshot.bin
              --progress bar
              STDERR "^mote run: --snapshot [^\n]*no_such_folder/x.snapshot.bin: the folder [^\n]*no_such_folder does not exist\n$")
mote_cli_test(run_snapshot_in_a_file EXIT 1 ARGS run --frames 3 --snapshot ${data}/lit.emitter.json/x.snapshot.bin
              --progress bar STDERR "^mote run: --snapshot [^\n]*: [^\n]*lit.emitter.json is not a folder\n$")
mote_cli_test(run_snapshot_a_folder EXIT 1 ARGS run --frames 3 --snapshot ${out} --progress bar
              STDERR "^mote run: --snapshot [^\n]*out: [^\n]*out is a folder\n$")
# Linux's /proc/self is a folder that refuses new files, whoever runs the test.
if(CMAKE_SYSTEM_NAME STREQUAL "Linux")
  mote_cli_test(run_snapshot_refused EXIT 1 ARGS run --frames 3 --snapshot /proc/self/x.snapshot.bin --progress bar
                STDERR "^mote run: --snapshot /proc/self/x.snapshot.bin: cannot create a file in the folder /proc/self: [^\n]+\n$")
  mote_cli_test(run_export_refused EXIT 1 ARGS run --frames 3 --export /proc/self --every 3 --progress bar
                STDERR "^mote run: cannot create a file in the folder /proc/self: [^\n]+\n$")
endif()

# mote export and mote run --export: CSV, PLY and VTK files that parse and
# hold the particles `mote run` counts.
mote_export_test(export_csv SCENE ${scenes}/fountain.scene.json FORMAT csv FRAMES 30 EVERY 10)
mote_export_test(export_ply SCENE ${scenes}/fountain.scene.json FORMAT ply FRAMES 30 EVERY 15)
mote_export_test(export_vtk SCENE ${scenes}/fountain.scene.json FORMAT vtk FRAMES 30 EVERY 30)
mote_export_test(export_two_emitters_ply SCENE ${data}/moving.scene.json FORMAT ply FRAMES 20 EVERY 10)
mote_export_test(export_two_emitters_vtk SCENE ${data}/moving.scene.json FORMAT vtk FRAMES 20 EVERY 20)
mote_export_test(export_two_emitters_csv SCENE ${data}/moving.scene.json FORMAT csv FRAMES 20 EVERY 5)
mote_cli_test(export_text EXIT 0 ARGS export -o ${out}/export_text --frames 12 --every 4 --progress none
              STDOUT "mote export: wrote 3 csv files to .*export_text \\(frames 4 to 12, every 4; 120 particles in the last\\)")
mote_cli_test(export_seconds EXIT 0 ARGS export -o ${out}/export_seconds --seconds 0.5 --every 10 --json JSON
              STDOUT "\"frame\": 30,")
mote_cli_test(export_no_output EXIT 2 ARGS export ${scenes}/fountain.scene.json STDERR "--output")
mote_cli_test(export_bad_format EXIT 2 ARGS export -o ${out}/bad --format xls STDERR "--format")
mote_cli_test(export_bad_every EXIT 2 ARGS export -o ${out}/bad --every 0 STDERR "--every")
mote_cli_test(export_broken_scene EXIT 1 ARGS export ${data}/broken.scene.json -o ${out}/broken
              STDERR "broken.scene.json:2:57: emitters\\[0\\]\\.emitter\\.render\\.size\\.scale")
mote_cli_test(export_into_a_file EXIT 1 ARGS export -o ${data}/lit.emitter.json --frames 1 STDERR "cannot create the folder")
mote_cli_test(run_every_needs_export EXIT 2 ARGS run --every 3 STDERR "--export")
mote_cli_test(run_export_reported EXIT 0 ARGS run --frames 6 --export ${out}/run_export --every 3 --format vtk --json JSON
              STDOUT "\"export\": {\n    \"dir\": \"[^\"]*run_export\",\n    \"format\": \"vtk\",\n    \"every\": 3,\n    \"files\": 2")

# mote run --events: one JSON line per event, never over a file unasked
# (the version 3 sample: hits and deaths on, kill and trigger volumes).
add_test(NAME cli.run_events
         COMMAND ${CMAKE_COMMAND} -DMOTE=$<TARGET_FILE:mote> -DSCENE=${PROJECT_SOURCE_DIR}/tests/data/v3/showcase.scene.json
                 -DFILE=${out}/events.jsonl -P ${CMAKE_CURRENT_SOURCE_DIR}/check_events.cmake)
# Particle-particle contacts between the two hoppers' grains, naming the other emitter.
add_test(NAME cli.run_events_contacts
         COMMAND ${CMAKE_COMMAND} -DMOTE=$<TARGET_FILE:mote> -DSCENE=${scenes}/two_hoppers.scene.json
                 -DFILE=${out}/contacts.jsonl -DKINDS=contact -P ${CMAKE_CURRENT_SOURCE_DIR}/check_events.cmake)
mote_cli_test(run_events_onto_scene EXIT 2 ARGS run ${scenes}/fountain.scene.json --events ${scenes}/fountain.scene.json
              STDERR "--events")
mote_cli_test(run_force_needs_events EXIT 2 ARGS run --force STDERR "requires --events|--events is required|needs")

# mote run --trace: a Chrome trace naming every emitter, never over a file unasked
add_test(NAME cli.run_trace
         COMMAND ${CMAKE_COMMAND} -DMOTE=$<TARGET_FILE:mote> -DSCENE=${PROJECT_SOURCE_DIR}/tests/data/v3/showcase.scene.json
                 -DFILE=${out}/run.trace.json -P ${CMAKE_CURRENT_SOURCE_DIR}/check_trace.cmake)
mote_cli_test(run_trace_onto_scene EXIT 2 ARGS run ${scenes}/fountain.scene.json --trace ${scenes}/fountain.scene.json
              STDERR "--trace")
mote_cli_test(run_trace_onto_events EXIT 2 ARGS run --frames 1 --trace ${out}/same.json --events ${out}/same.json
              STDERR "--trace and --events name the same file")
mote_cli_test(run_trace_to_device EXIT 1 ARGS run --frames 1 --trace /dev/null STDERR "--trace /dev/null")
mote_cli_test(run_events_to_device EXIT 1 ARGS run --frames 1 --events /dev/null STDERR "--events /dev/null")

# One version, project(VERSION), beside the files' format versions.
mote_cli_test(version EXIT 0 ARGS --version
              STDOUT "^mote ${PROJECT_VERSION} \\(file formats: emitter version 7, scene version 7, snapshot version 7\\)")

# mote info
# Version 5 files say what wrote them (JSON "generator", the binary header's last word).
mote_cli_test(info_generator_json EXIT 0 ARGS info ${PROJECT_SOURCE_DIR}/tests/data/v5/showcase.scene.json
              STDOUT "scene, JSON, version 5, [0-9]+ bytes, written by mote [0-9]+[.][0-9]+[.][0-9]+\n")
mote_cli_test(info_generator_binary EXIT 0 ARGS info ${PROJECT_SOURCE_DIR}/tests/data/v5/showcase.snapshot.bin --json JSON
              STDOUT "\"generator\": \"mote [0-9]+[.][0-9]+[.][0-9]+\"")
mote_cli_test(info_scene EXIT 0 ARGS info ${scenes}/fountain.scene.json
              STDOUT "fountain.scene.json: scene, JSON, version 7, [0-9]+ bytes, written by mote [0-9.]+\nworld: fixed_time_step, fixed dt 0.016666668 s.*solver grid.*\n1 emitter:\n  fountain: flow 600/s, max 3000 particles.*collider sphere r 0.04 m with inter-collisions, boundary box contain")
mote_cli_test(info_scene_json EXIT 0 ARGS info ${scenes}/fountain.scene.json --json JSON
              STDOUT "\"kind\": \"scene\",\n  \"encoding\": \"json\",\n  \"version\": 7,.*\"name\": \"fountain\",.*\"max_particles\": 3000")
# The world colliders a scene holds, one line each (the version 2 sample).
mote_cli_test(info_scene_colliders EXIT 0 ARGS info ${PROJECT_SOURCE_DIR}/tests/data/v2/showcase.scene.bin
              STDOUT "\n2 colliders:\n  floor: plane, static, layer 2\n  post: capsule, static, layer 0\n$")
# Version 3: a collider's scripted motion.
mote_cli_test(info_scene_collider_motion EXIT 0 ARGS info ${PROJECT_SOURCE_DIR}/tests/data/v3/showcase.scene.bin
              STDOUT "\n4 colliders:\n.*  paddle: box, kinematic, layer 0, moving on a line\n")
# Heightfields and meshes say what they hold (the version 3 sample; an example scene's roof).
mote_cli_test(info_scene_heightfield EXIT 0 ARGS info ${PROJECT_SOURCE_DIR}/tests/data/v3/showcase.scene.json
              STDOUT "\n4 colliders:\n.*  mound: heightfield 4 x 3 samples, static, layer 0\n")
mote_cli_test(info_scene_mesh EXIT 0 ARGS info ${scenes}/rain_roof.scene.json --json JSON
              STDOUT "\"shape\": \"mesh\",.*\"mesh\": \"meshes/roof.obj\",\n *\"triangles\": [1-9]")
# The kill and trigger volumes, one line each (the version 3 sample).
mote_cli_test(info_scene_volumes EXIT 0 ARGS info ${PROJECT_SOURCE_DIR}/tests/data/v3/showcase.scene.json
              STDOUT "\n2 volumes:\n  goal: trigger box, layer 1\n  drain: kill capsule, layer 0\n$")
mote_cli_test(info_emitter EXIT 0 ARGS info ${data}/lit.emitter.json STDOUT "lit.emitter.json: emitter, JSON, version 1.*\nemitter: ")
mote_cli_test(info_binary_scene EXIT 0 ARGS info ${out}/fountain.scene.bin STDOUT "fountain.scene.bin: scene, binary, version 7, [0-9]+ bytes, written by mote ${PROJECT_VERSION}\n")
set_tests_properties(cli.info_binary_scene PROPERTIES DEPENDS cli.convert_scene_to_binary)
mote_cli_test(info_binary_emitter EXIT 0 ARGS info ${out}/lit.emitter.bin --json JSON STDOUT "\"encoding\": \"binary\"")
set_tests_properties(cli.info_binary_emitter PROPERTIES DEPENDS cli.convert_emitter_to_binary)
mote_cli_test(info_snapshot EXIT 0 ARGS info ${out}/run.snapshot.bin
              STDOUT "run.snapshot.bin: snapshot, binary, version 7.*\ntime 0.5 s, 300 particles alive\n.*fountain: .*300 particles alive, playing")
set_tests_properties(cli.info_snapshot PROPERTIES DEPENDS cli.run_snapshot)
mote_cli_test(info_broken_scene EXIT 1 ARGS info ${data}/broken.scene.json
              STDERR "mote info: [^\n]*broken.scene.json:2:57: emitters\\[0\\]\\.emitter\\.render\\.size\\.scale")
mote_cli_test(info_truncated_snapshot EXIT 1 ARGS info ${data}/truncated.snapshot.bin STDERR "truncated")
mote_cli_test(info_not_mote EXIT 1 ARGS info ${data}/not_mote.json STDERR "not a Mote file: format \"something.else\"")
mote_cli_test(info_missing EXIT 1 ARGS info ${data}/no_such.scene.json STDERR "cannot read the file")
# Version 6: look files, and the content hash of every resource.
set(looks ${data}/looks)
set(hex "[0-9a-f][0-9a-f][0-9a-f][0-9a-f][0-9a-f][0-9a-f][0-9a-f][0-9a-f][0-9a-f][0-9a-f][0-9a-f][0-9a-f][0-9a-f][0-9a-f][0-9a-f][0-9a-f]")
mote_cli_test(info_look EXIT 0 ARGS info ${looks}/ember.look.json
              STDOUT "ember.look.json: look, JSON, version 6, [0-9]+ bytes\nlook: cube, alpha, hash ${hex}\n$")
mote_cli_test(info_look_json EXIT 0 ARGS info ${looks}/ember.look.json --json JSON
              STDOUT "\"kind\": \"look\",.*\"look\": {\n *\"hash\": \"${hex}\",\n *\"visible\": true,\n *\"shape\": \"cube\",\n *\"blending\": \"alpha\"")
mote_cli_test(info_scene_hashes EXIT 0 ARGS info ${looks}/embers.scene.json
              STDOUT "\n2 emitters:\n  left: flow [^\n]*, inline, hash ${hex}; look cube, alpha, from ember.look.json, hash ${hex}\n  right: [^\n]*, inline, hash ${hex}; look cube, alpha, from ember.look.json, hash ${hex}\n$")
mote_cli_test(info_scene_hashes_json EXIT 0 ARGS info ${looks}/embers.scene.json --json JSON
              STDOUT "\"name\": \"left\",.*\"hash\": \"${hex}\",\n *\"has_look\": true,\n *\"look\": {\n *\"source\": \"ember.look.json\",\n *\"hash\": \"${hex}\"")
mote_cli_test(info_emitter_hash EXIT 0 ARGS info ${data}/lit.emitter.json
              STDOUT "\nemitter: [^\n]*, hash ${hex}\nlook [a-z]+, [a-z]+, inline, hash ${hex}\n$")
mote_cli_test(info_mesh_hash EXIT 0 ARGS info ${scenes}/rain_roof.scene.json
              STDOUT "triangles \\(meshes/roof.obj\\) hash ${hex}")
mote_cli_test(info_missing_look EXIT 1 ARGS info ${looks}/missing_look.emitter.json
              STDERR "missing_look.emitter.json:4:13: render: cannot read \"no_such.look.json\": No such file or directory")
mote_cli_test(validate_looks EXIT 0 ARGS validate ${looks}/ember.look.json ${looks}/embers.scene.json
              STDOUT "ember.look.json: ok\n.*embers.scene.json: ok\n")
mote_cli_test(validate_bad_look EXIT 1 ARGS validate ${looks}/bad_scale.look.json
              STDOUT "bad_scale.look.json: invalid" STDERR "bad_scale.look.json:4:21: size.scale: each must be > 0, got \\[0.1, -2, 0.1\\]")
mote_cli_test(validate_look_json EXIT 0 ARGS validate --json ${looks}/ember.look.json JSON STDOUT "\"kind\": \"look\",\n *\"ok\": true")
mote_cli_test(convert_look_to_binary EXIT 0 ARGS convert ${looks}/ember.look.json ${out}/ember.look.bin
              STDOUT "wrote .*ember.look.bin" FILE ${out}/ember.look.bin)
mote_cli_test(convert_look_round_trip EXIT 0 ARGS convert ${looks}/ember.look.json ${out}/ember_trip.look.bin)
mote_cli_test(convert_look_back EXIT 0 ARGS convert ${out}/ember_trip.look.bin ${out}/ember_trip.look.json)
set_tests_properties(cli.convert_look_back PROPERTIES DEPENDS cli.convert_look_round_trip)
mote_cli_test(info_converted_look EXIT 0 ARGS info ${out}/ember_trip.look.json
              STDOUT "ember_trip.look.json: look, JSON, version 7, [0-9]+ bytes, written by mote ${PROJECT_VERSION}\nlook: cube, alpha, hash ${hex}\n$")
set_tests_properties(cli.info_converted_look PROPERTIES DEPENDS cli.convert_look_back)
# A look file a scene names is an input: no output replaces it.
mote_cli_test(convert_onto_named_look EXIT 2 ARGS convert ${looks}/embers.scene.json ${looks}/ember.look.json
              STDERR "OUT .*ember.look.json is the look file instance 'left' names")
mote_cli_test(convert_emitter_onto_its_look EXIT 2 ARGS convert ${looks}/named_look.emitter.json ${looks}/ember.look.json
              STDERR "OUT .*ember.look.json is the look file it names")
mote_cli_test(run_look_file EXIT 1 ARGS run ${looks}/ember.look.json --frames 1 STDERR "is a look file: it has no emitter to run")
mote_cli_test(info_no_file EXIT 2 ARGS info STDERR "file")
mote_cli_test(info_two_files EXIT 2 ARGS info ${scenes}/fountain.scene.json ${data}/lit.emitter.json)

# mote new: presets
mote_cli_test(new_list EXIT 0 ARGS new --list STDOUT "continuous +emitter +a steady flow.*\nburst +emitter .*\nfountain +scene ")
mote_cli_test(new_list_json EXIT 0 ARGS new --list --json JSON STDOUT "\"name\": \"continuous\",\n    \"kind\": \"emitter\"")
mote_cli_test(new_burst EXIT 0 ARGS new --preset burst -o ${out}/new_burst.emitter.json
              STDOUT "wrote .*new_burst.emitter.json" FILE ${out}/new_burst.emitter.json)
mote_cli_test(new_burst_validates EXIT 0 ARGS validate ${out}/new_burst.emitter.json STDOUT "new_burst.emitter.json: ok")
mote_cli_test(new_burst_exists EXIT 1 ARGS new --preset burst -o ${out}/new_burst.emitter.json STDERR "exists; --force")
mote_cli_test(new_burst_force EXIT 0 ARGS new --preset burst -o ${out}/new_burst.emitter.json --force)
set_tests_properties(cli.new_burst_validates cli.new_burst_exists PROPERTIES DEPENDS cli.new_burst)
set_tests_properties(cli.new_burst_force PROPERTIES DEPENDS "cli.new_burst_validates;cli.new_burst_exists")
mote_cli_test(new_default_name EXIT 0 ARGS new --preset continuous --force STDOUT "wrote continuous.emitter.json"
              FILE ${out}/continuous.emitter.json)
mote_cli_test(new_binary_scene EXIT 0 ARGS new --preset fountain -o ${out}/new_fountain.scene.bin
              FILE ${out}/new_fountain.scene.bin)
# The preset written in binary is the example scene: the same simulation.
mote_same_hash_test(new_binary_scene_runs A "run|${out}/new_fountain.scene.bin|--frames|30"
                    B "run|${scenes}/fountain.scene.json|--frames|30")
set_tests_properties(cli.new_binary_scene_runs PROPERTIES DEPENDS cli.new_binary_scene)
mote_cli_test(new_unknown_preset EXIT 2 ARGS new --preset nope STDERR "unknown preset 'nope'; the presets are: continuous, burst, fountain")
mote_cli_test(new_nothing EXIT 2 ARGS new STDERR "--preset NAME")
mote_cli_test(new_bad_extension EXIT 2 ARGS new --preset burst -o ${out}/burst.txt STDERR "must end in .json or .bin")
mote_cli_test(new_wrong_kind EXIT 2 ARGS new --preset burst -o ${out}/burst.scene.json STDERR "an emitter preset")
mote_cli_test(new_output_needs_preset EXIT 2 ARGS new --list -o ${out}/x.json STDERR "--preset")
mote_cli_test(new_unwritable EXIT 1 ARGS new --preset burst -o ${out}/no_such_folder/b.emitter.json STDERR "cannot save")

# mote validate: limits print as plain numbers.
mote_cli_test(validate_readable_limits EXIT 1 ARGS validate ${data}/bad_rate.emitter.json
              STDOUT "bad_rate.emitter.json: invalid"
              STDERR "spawning\\.rate: must be in \\[0, 1000000000\\], got -5")
mote_cli_test(validate_snapshot EXIT 0 ARGS validate ${out}/run.snapshot.bin STDOUT "run.snapshot.bin: ok")
set_tests_properties(cli.validate_snapshot PROPERTIES DEPENDS cli.run_snapshot)
mote_cli_test(validate_truncated_snapshot EXIT 1 ARGS validate ${data}/truncated.snapshot.bin STDOUT "invalid")
mote_cli_test(convert_one_argument EXIT 2 ARGS convert ${data}/lit.emitter.json STDERR "out")

# A file's kind comes from its contents (the binary header's kind, JSON's
# "format"), not its name: a scene and an emitter copied to plain names.
add_test(NAME cli.plain_names.scene COMMAND ${CMAKE_COMMAND} -E copy ${scenes}/ring.scene.json ${out}/myring.json)
add_test(NAME cli.plain_names.emitter COMMAND ${CMAKE_COMMAND} -E copy ${data}/lit.emitter.json ${out}/lit_copy.json)
set_tests_properties(cli.plain_names.scene cli.plain_names.emitter PROPERTIES FIXTURES_SETUP plain_names)
mote_cli_test(validate_plain_names EXIT 0 ARGS validate ${out}/myring.json ${out}/lit_copy.json
              STDOUT "myring.json: ok\n.*lit_copy.json: ok\n")
mote_cli_test(convert_plain_scene EXIT 0 ARGS convert ${out}/myring.json ${out}/myring.bin FILE ${out}/myring.bin)
mote_cli_test(run_plain_emitter EXIT 0 ARGS run ${out}/lit_copy.json --frames 10 --progress none
              STDOUT "lit_copy.json, 10 frames.*\nlit_copy +[0-9]+")
set_tests_properties(cli.validate_plain_names cli.convert_plain_scene cli.run_plain_emitter
                     PROPERTIES FIXTURES_REQUIRED plain_names)
mote_cli_test(info_plain_binary_scene EXIT 0 ARGS info ${out}/myring.bin STDOUT "myring.bin: scene, binary")
mote_same_hash_test(run_plain_binary_scene A "run|${out}/myring.bin|--frames|30" B "run|${scenes}/ring.scene.json|--frames|30")
set_tests_properties(cli.info_plain_binary_scene cli.run_plain_binary_scene PROPERTIES DEPENDS cli.convert_plain_scene)
mote_cli_test(validate_not_mote EXIT 1 ARGS validate ${data}/not_mote.json STDOUT "not_mote.json: invalid"
              STDERR "not_mote.json: not a Mote file: format \"something.else\"")
mote_cli_test(run_a_snapshot EXIT 1 ARGS run ${out}/run.snapshot.bin
              STDERR "run.snapshot.bin is a snapshot: carry on from it with --resume ")
mote_cli_test(convert_a_snapshot EXIT 1 ARGS convert ${out}/run.snapshot.bin ${out}/run.snapshot.json
              STDERR "a snapshot is binary only")
set_tests_properties(cli.run_a_snapshot cli.convert_a_snapshot PROPERTIES DEPENDS cli.run_snapshot)

# mote validate --json: one document, every problem in it and none on stderr;
# the exit status as without --json. (An unbalanced \\[ in an argument would
# swallow the arguments after it, as CMake lists go: "." stands in for one.)
mote_cli_test(validate_json_ok EXIT 0 ARGS validate --json ${scenes}/fountain.scene.json ${data}/lit.emitter.json JSON
              STDOUT "^{\n  \"files\": \\[\n    {\n      \"file\": \"[^\"]*fountain.scene.json\",\n      \"kind\": \"scene\",\n      \"ok\": true,\n      \"problems\": \\[\\]\n    },\n    {\n      \"file\": \"[^\"]*lit.emitter.json\",\n      \"kind\": \"emitter\",\n      \"ok\": true,\n      \"problems\": \\[\\]\n    }\n  \\],\n  \"ok\": true\n}\n$"
              STDERR "^$")
mote_cli_test(validate_json_broken EXIT 1 ARGS validate --json ${scenes}/fountain.scene.json ${data}/broken.scene.json JSON
              STDOUT "\"kind\": \"scene\",\n      \"ok\": false,\n      \"problems\": .\n        {\n          \"file\": \"[^\"]*broken.scene.json\",\n          \"line\": 2,\n          \"column\": 57,\n          \"path\": \"emitters\\[0\\]\\.emitter\\.render\\.size\\.scale\",\n          \"rule\": \"each must be > 0\",\n          \"value\": \"\\[0\\.1, -1, 0\\.1\\]\",\n          \"message\": \"[^\"]*broken.scene.json:2:57: emitters\\[0\\]\\.emitter\\.render\\.size\\.scale: each must be > 0, got \\[0\\.1, -1, 0\\.1\\]\",\n          \"severity\": \"error\"\n        },.*\n  \"ok\": false\n}\n$"
              STDERR "^$")
mote_cli_test(validate_json_missing EXIT 1 ARGS validate --json ${data}/no_such.scene.json JSON
              STDOUT "\"kind\": null,\n      \"ok\": false,.*\"line\": null,\n          \"column\": null,\n          \"path\": \"\",\n          \"rule\": \"cannot read the file: [^\"]+\",\n          \"value\": null,")
# A warning leaves the file valid; --strict makes it an error.
mote_cli_test(validate_json_warning EXIT 0 ARGS validate --json ${data}/unknown_field.emitter.json JSON
              STDOUT "\"ok\": true,.*\"path\": \"sparkle\",\n          \"rule\": \"unknown field, ignored\",\n          \"value\": \"true\",.*\"severity\": \"warning\".*\n  \"ok\": true\n}\n$")
mote_cli_test(validate_json_strict EXIT 1 ARGS validate --json --strict ${data}/unknown_field.emitter.json JSON
              STDOUT "\"ok\": false,.*\"path\": \"sparkle\",.*\"severity\": \"error\".*\n  \"ok\": false\n}\n$")
mote_cli_test(validate_json_plain_name EXIT 0 ARGS validate --json ${out}/myring.json JSON
              STDOUT "\"kind\": \"scene\",\n      \"ok\": true")
set_tests_properties(cli.validate_json_plain_name PROPERTIES FIXTURES_REQUIRED plain_names)

# Every example scene, present and future: it validates, says what it holds,
# runs 60 frames, gives the same bits on 1 and 2 threads, and exports.
file(GLOB example_scenes CONFIGURE_DEPENDS ${scenes}/*.scene.json)
foreach(scene ${example_scenes})
  get_filename_component(name ${scene} NAME)
  string(REPLACE ".scene.json" "" name ${name})
  mote_cli_test(scene.${name}.validate EXIT 0 ARGS validate ${scene} STDOUT "${name}.scene.json: ok")
  mote_cli_test(scene.${name}.info EXIT 0 ARGS info ${scene} STDOUT "${name}.scene.json: scene, JSON")
  mote_cli_test(scene.${name}.run EXIT 0 ARGS run ${scene} --frames 60 --progress none
                STDOUT "${name}.scene.json, 60 frames.*state hash [0-9a-f]+")
  mote_same_hash_test(scene.${name}.threads A "run|${scene}|--frames|60|--threads|1" B "run|${scene}|--frames|60|--threads|2")
  mote_export_test(scene.${name}.export SCENE ${scene} FORMAT csv FRAMES 10 EVERY 10)
endforeach()

# Every preset of presets/catalog.json, present and future: `mote new` writes
# it, in JSON and in binary, and both validate.
set(catalog_path ${PROJECT_SOURCE_DIR}/presets/catalog.json)
if(TARGET mote::presets AND EXISTS ${catalog_path})
  set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${catalog_path})
  file(READ ${catalog_path} catalog)
  string(JSON preset_count LENGTH "${catalog}")
  if(preset_count GREATER 0)
    math(EXPR last "${preset_count} - 1")
    foreach(k RANGE ${last})
      string(JSON preset GET "${catalog}" ${k} name)
      string(JSON preset_file GET "${catalog}" ${k} file)
      get_filename_component(file_name ${preset_file} NAME)
      string(REGEX REPLACE "\\.json$" ".bin" bin_name ${file_name})
      set(dir ${out}/presets)
      file(MAKE_DIRECTORY ${dir})
      mote_cli_test(preset.${preset}.new EXIT 0 ARGS new --preset ${preset} -o ${dir}/${file_name} --force
                    STDOUT "wrote .*${file_name}" FILE ${dir}/${file_name})
      mote_cli_test(preset.${preset}.new_binary EXIT 0 ARGS new --preset ${preset} -o ${dir}/${bin_name} --force
                    FILE ${dir}/${bin_name})
      mote_cli_test(preset.${preset}.validate EXIT 0 ARGS validate --strict ${dir}/${file_name} ${dir}/${bin_name}
                    STDOUT "${file_name}: ok\n.*${bin_name}: ok\n")
      set_tests_properties(cli.preset.${preset}.validate PROPERTIES
                           DEPENDS "cli.preset.${preset}.new;cli.preset.${preset}.new_binary")
    endforeach()
  endif()
endif()

# JSON past the limits: refused with the limit's message in bounded memory
# (ulimit -v), on generated 60 MiB files. Not under the sanitizers, whose
# shadow memory no such limit allows.
if(NOT MOTE_SANITIZE)
  add_test(NAME cli.json_limits_in_bounded_memory
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/json_limits.sh $<TARGET_FILE:mote> ${out}/json_limits)
  set_tests_properties(cli.json_limits_in_bounded_memory PROPERTIES TIMEOUT 240)
endif()

# Issue 12's hardening of the command line: numeric values, output files.
include(${CMAKE_CURRENT_SOURCE_DIR}/option_values.cmake)
include(${CMAKE_CURRENT_SOURCE_DIR}/output_safety.cmake)

# Limits on what a run may ask for (docs/file-format.md, "Limits of a run").
# Two emitters at the per-emitter limit are over the world's total: refused
# when read, with the file, line:column, the field and the total.
set(total_message "too_many_particles.scene.json:4:15: emitters: spawning.max_particles summed over every emitter must be <= 100000000, got 200000000 \\(2 emitters\\)")
mote_cli_test(validate_too_many_particles EXIT 1 ARGS validate ${data}/too_many_particles.scene.json
              STDERR "${total_message}")
mote_cli_test(run_too_many_particles EXIT 1 ARGS run ${data}/too_many_particles.scene.json STDERR "${total_message}")
# One emitter at the limit is valid but needs gigabytes: under a memory limit
# the run exits 1 with a message, not 134 from std::bad_alloc, and the snapshot
# it was to save is not created. (AddressSanitizer cannot run under ulimit -v.)
if(NOT MOTE_SANITIZE)
  add_test(NAME cli.run_out_of_memory
           COMMAND ${CMAKE_COMMAND} -DMOTE=$<TARGET_FILE:mote> -DLIMIT_KB=400000 -DWORKDIR=${out}
                   "-DARGS=run|${data}/most_particles.emitter.json|--frames|3|--progress|none|--snapshot|${out}/out_of_memory.snapshot.bin"
                   -DUNSAVED=${out}/out_of_memory.snapshot.bin -P ${CMAKE_CURRENT_SOURCE_DIR}/check_memory_limit.cmake)
endif()
