# Runs one mote command under a virtual memory limit (sh's ulimit -v), as on a
# machine without the memory its scene asks for: it must exit 1 with a message
# instead of aborting (134), and must not create the file it was to save.
#   -DMOTE=path/to/mote  -DARGS="run|file.json|--snapshot|out.bin"  ('|' separates arguments)
#   -DLIMIT_KB=N (the limit, KiB)  -DUNSAVED=path (must not exist afterwards)  [-DWORKDIR=folder]
string(REPLACE "|" ";" args "${ARGS}")
file(REMOVE "${UNSAVED}")
if(NOT DEFINED WORKDIR)
  set(WORKDIR "${CMAKE_CURRENT_BINARY_DIR}")
endif()
execute_process(COMMAND sh -c "ulimit -v ${LIMIT_KB} && exec \"$0\" \"$@\"" "${MOTE}" ${args}
                WORKING_DIRECTORY "${WORKDIR}"
                RESULT_VARIABLE code OUTPUT_VARIABLE out ERROR_VARIABLE err)
set(shown "ulimit -v ${LIMIT_KB}; mote ${args}\n--- exit status: ${code}\n--- stdout:\n${out}--- stderr:\n${err}")
if(NOT code STREQUAL "1")
  message(FATAL_ERROR "expected exit status 1\n${shown}")
endif()
if(NOT err MATCHES "mote run: out of memory: an allocation failed")
  message(FATAL_ERROR "stderr does not say it ran out of memory\n${shown}")
endif()
if(EXISTS "${UNSAVED}")
  message(FATAL_ERROR "${UNSAVED} was created\n${shown}")
endif()
