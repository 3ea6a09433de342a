# Runs one mote command and checks its exit status and output.
#   -DMOTE=path/to/mote  -DARGS="run|file.json|--frames|10"  ('|' separates arguments)
#   -DEXPECT_EXIT=N  [-DEXPECT_STDOUT=regex] [-DEXPECT_STDERR=regex] [-DEXPECT_FILE=path]
#   [-DWORKDIR=folder]  [-DREMOVE=path: deleted first, e.g. the image a test writes]
#   [-DEXPECT_JSON=1: stdout is one JSON document and nothing else]
string(REPLACE "|" ";" args "${ARGS}")
if(DEFINED REMOVE)
  file(REMOVE_RECURSE "${REMOVE}")
endif()
if(NOT DEFINED WORKDIR)
  set(WORKDIR "${CMAKE_CURRENT_BINARY_DIR}")
endif()
execute_process(COMMAND "${MOTE}" ${args}
                WORKING_DIRECTORY "${WORKDIR}"
                RESULT_VARIABLE code OUTPUT_VARIABLE out ERROR_VARIABLE err)
set(shown "mote ${args}\n--- exit status: ${code}\n--- stdout:\n${out}--- stderr:\n${err}")
if(NOT code STREQUAL "${EXPECT_EXIT}")
  message(FATAL_ERROR "expected exit status ${EXPECT_EXIT}\n${shown}")
endif()
if(DEFINED EXPECT_STDOUT AND NOT out MATCHES "${EXPECT_STDOUT}")
  message(FATAL_ERROR "stdout does not match '${EXPECT_STDOUT}'\n${shown}")
endif()
if(DEFINED EXPECT_STDERR AND NOT err MATCHES "${EXPECT_STDERR}")
  message(FATAL_ERROR "stderr does not match '${EXPECT_STDERR}'\n${shown}")
endif()
if(DEFINED EXPECT_FILE AND NOT EXISTS "${EXPECT_FILE}")
  message(FATAL_ERROR "expected ${EXPECT_FILE} to be written\n${shown}")
endif()
if(EXPECT_JSON)
  string(JSON type ERROR_VARIABLE json_error TYPE "${out}")
  if(json_error OR NOT (type STREQUAL "OBJECT" OR type STREQUAL "ARRAY"))
    message(FATAL_ERROR "stdout is not one JSON document: ${json_error}\n${shown}")
  endif()
endif()
