# Output-file safety (issue 12): no writer replaces a file that is not a
# regular file (exit status 1), and no output may be one of the command's
# inputs, however it is named (exit status 2). Each test runs in a fresh
# folder through check_files_kept.cmake, which checks afterwards that the
# refused target is as it was. FIFOs stand in for devices: anyone can make
# one, and a writer that opened one would block (the timeout fails it).
# /dev/null itself is only ever a target that must be refused.

# mote_kept_test(NAME EXIT code ARGS a b [STDERR regex] [COPY src dst ...]
#                [FIFOS p ...] [LINKS target link ...] [SETUP a b ...] [KEPT f ...] [DEVICES d ...])
function(mote_kept_test name)
  cmake_parse_arguments(T "" "EXIT;STDERR" "ARGS;COPY;FIFOS;LINKS;SETUP;KEPT;DEVICES" ${ARGN})
  set(defs -DMOTE=$<TARGET_FILE:mote> -DDIR=${out}/kept/${name} -DEXPECT_EXIT=${T_EXIT})
  foreach(list ARGS COPY FIFOS LINKS SETUP KEPT DEVICES)
    if(DEFINED T_${list})
      list(JOIN T_${list} "|" joined)
      list(APPEND defs "-D${list}=${joined}")
    endif()
  endforeach()
  if(DEFINED T_STDERR)
    list(APPEND defs "-DEXPECT_STDERR=${T_STDERR}")
  endif()
  add_test(NAME cli.kept.${name} COMMAND ${CMAKE_COMMAND} ${defs} -P ${CMAKE_CURRENT_SOURCE_DIR}/check_files_kept.cmake)
  set_tests_properties(cli.kept.${name} PROPERTIES TIMEOUT 60)
endfunction()

if(NOT UNIX)
  return()
endif()
set(fifo_rule "is a FIFO \\(named pipe\\), not a regular file; Mote replaces only regular files")

# Defect 7: targets that are not regular files.
mote_kept_test(convert_onto_a_fifo EXIT 1 ARGS convert lit.emitter.json pipe.emitter.json
               COPY ${data}/lit.emitter.json lit.emitter.json FIFOS pipe.emitter.json
               STDERR "^mote convert: cannot save pipe.emitter.json: it ${fifo_rule}\n$")
mote_kept_test(convert_onto_a_link_to_a_fifo EXIT 1 ARGS convert lit.emitter.json out.emitter.bin
               COPY ${data}/lit.emitter.json lit.emitter.json FIFOS pipe LINKS pipe out.emitter.bin
               STDERR "cannot save out.emitter.bin: it ${fifo_rule}")
mote_kept_test(run_snapshot_onto_a_fifo EXIT 1 ARGS run --frames 1 --snapshot pipe.snapshot.bin FIFOS pipe.snapshot.bin
               STDERR "^mote run: --snapshot pipe.snapshot.bin: pipe.snapshot.bin ${fifo_rule}\n$")
mote_kept_test(run_snapshot_onto_dev_null EXIT 1 ARGS run --frames 1 --snapshot /dev/null DEVICES /dev/null
               STDERR "^mote run: --snapshot /dev/null: /dev/null is a character device, not a regular file")
mote_kept_test(export_frame_onto_a_fifo EXIT 1 ARGS export -o frames --frames 1 --progress none
               FIFOS frames/frame_000001.csv STDERR "cannot save frames/frame_000001.csv: it ${fifo_rule}")
mote_kept_test(new_force_onto_a_fifo EXIT 1 ARGS new --preset burst -o pipe.emitter.json --force FIFOS pipe.emitter.json
               STDERR "cannot save pipe.emitter.json: it ${fifo_rule}")
# --only 1000 selects no simulation: without the check, the run is instant
# and the write blocks on the FIFO.
mote_kept_test(bench_json_onto_a_fifo EXIT 1 ARGS bench testing-grounds --only 1000 --json pipe.json FIFOS pipe.json
               STDERR "^mote bench testing-grounds: --json pipe.json: pipe.json ${fifo_rule}\n$")
mote_kept_test(bench_chart_is_the_json EXIT 2 ARGS bench testing-grounds --only 1000 --json r.json --chart ./r.json
               STDERR "^mote bench testing-grounds: --chart ./r.json is also the --json file; give each its own\n$")

# Defect 8: an output that is an input, by any name.
mote_kept_test(convert_onto_itself EXIT 2 ARGS convert a.emitter.json a.emitter.json
               COPY ${data}/unknown_field.emitter.json a.emitter.json KEPT a.emitter.json
               STDERR "^mote convert: OUT a.emitter.json is the file read \\(a.emitter.json\\): it would be replaced; write to another file\n$")
mote_kept_test(convert_onto_itself_through_a_link EXIT 2 ARGS convert a.scene.json b.scene.json
               COPY ${scenes}/fountain.scene.json a.scene.json LINKS a.scene.json b.scene.json KEPT a.scene.json
               STDERR "OUT b.scene.json is the file read \\(a.scene.json\\)")
mote_kept_test(convert_onto_its_emitter_file EXIT 2 ARGS convert moving.scene.json lit.emitter.json
               COPY ${data}/moving.scene.json moving.scene.json ${data}/lit.emitter.json lit.emitter.json
               KEPT moving.scene.json lit.emitter.json
               STDERR "OUT lit.emitter.json is the emitter file instance 'circling' names \\(lit.emitter.json\\)")
mote_kept_test(run_snapshot_onto_the_scene EXIT 2 ARGS run s.scene.json --frames 1 --snapshot ./s.scene.json
               COPY ${scenes}/fountain.scene.json s.scene.json KEPT s.scene.json
               STDERR "^mote run: --snapshot ./s.scene.json is the file read \\(s.scene.json\\): it would be replaced; write to another file\n$")
mote_kept_test(run_snapshot_onto_an_emitter_file EXIT 2 ARGS run moving.scene.json --frames 1 --snapshot lit.emitter.json
               COPY ${data}/moving.scene.json moving.scene.json ${data}/lit.emitter.json lit.emitter.json
               KEPT lit.emitter.json STDERR "--snapshot lit.emitter.json is the emitter file instance 'circling' names")
mote_kept_test(run_snapshot_onto_the_resumed_one EXIT 2 ARGS run --resume s.snapshot.bin --frames 1 --snapshot s.snapshot.bin
               SETUP run --frames 1 --snapshot s.snapshot.bin --progress none KEPT s.snapshot.bin
               STDERR "--snapshot s.snapshot.bin is the snapshot resumed \\(s.snapshot.bin\\)")
mote_kept_test(export_over_its_scene EXIT 2 ARGS export frames/frame_000001.csv -o frames --frames 1 --progress none
               COPY ${scenes}/fountain.scene.json frames/frame_000001.csv KEPT frames/frame_000001.csv
               STDERR "^mote export: -o frames would write over the file read \\(frames/frame_000001.csv\\); write to another folder\n$")
mote_kept_test(run_export_over_its_scene EXIT 2 ARGS run frame_000002.vtk --frames 1 --export . --progress none
               COPY ${scenes}/fountain.scene.json frame_000002.vtk KEPT frame_000002.vtk
               STDERR "^mote run: --export . would write over the file read")
# A link in the folder to an input kept elsewhere: the writer would follow it.
mote_kept_test(export_through_a_link_to_its_scene EXIT 2 ARGS export s.scene.json -o frames --frames 1 --progress none
               COPY ${scenes}/fountain.scene.json s.scene.json
               LINKS ../s.scene.json frames/frame_000001.csv KEPT s.scene.json
               STDERR "^mote export: -o frames would write over the file read \\(s.scene.json\\) through frames/frame_000001.csv; write to another folder\n$")

if(TARGET mote::render)
  mote_kept_test(render_onto_a_fifo EXIT 1 ARGS render --size 8x8 --frame 0 --samples 1 -o pipe.png FIFOS pipe.png
                 STDERR "^mote render: pipe.png ${fifo_rule}\n$")
  mote_kept_test(render_onto_its_scene EXIT 2 ARGS render s.scene.json --size 8x8 --frame 0 --samples 1 -o s.scene.json
                 COPY ${scenes}/fountain.scene.json s.scene.json KEPT s.scene.json
                 STDERR "^mote render: -o s.scene.json is the scene read \\(s.scene.json\\)")
endif()
