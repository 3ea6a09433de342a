# Runs mote twice (ARGS_A, ARGS_B: '|'-separated) and passes when both print
# the same "state hash": two ways of describing one simulation give the same
# bits, whatever those bits are after a change to the physics.
# [-DEXPECT_DIFFERENT=1]: passes when the hashes differ instead (an option
# that changes the simulation does change it).
# [-DSETUP="a|b"]: a command run first, which must succeed (e.g. the run
# that writes the snapshot side B resumes from).
if(DEFINED SETUP)
  string(REPLACE "|" ";" args "${SETUP}")
  execute_process(COMMAND ${MOTE} ${args} RESULT_VARIABLE status OUTPUT_VARIABLE output ERROR_VARIABLE errors
                  WORKING_DIRECTORY ${WORKDIR})
  if(NOT status EQUAL 0)
    message(FATAL_ERROR "mote ${args}: exit ${status}\n${output}${errors}")
  endif()
endif()
foreach(side A B)
  string(REPLACE "|" ";" args "${ARGS_${side}}")
  execute_process(COMMAND ${MOTE} ${args} RESULT_VARIABLE status OUTPUT_VARIABLE output ERROR_VARIABLE errors
                  WORKING_DIRECTORY ${WORKDIR})
  if(NOT status EQUAL 0)
    message(FATAL_ERROR "mote ${args}: exit ${status}\n${output}${errors}")
  endif()
  if(NOT output MATCHES "state hash ([0-9a-f]+)")
    message(FATAL_ERROR "mote ${args}: no state hash in\n${output}")
  endif()
  set(hash_${side} ${CMAKE_MATCH_1})
endforeach()
if(EXPECT_DIFFERENT)
  if(hash_A STREQUAL hash_B)
    message(FATAL_ERROR "the same state hash ${hash_A} from ${ARGS_A} and ${ARGS_B}")
  endif()
  message(STATUS "state hashes ${hash_A} and ${hash_B}")
  return()
endif()
if(NOT hash_A STREQUAL hash_B)
  message(FATAL_ERROR "state hashes differ: ${hash_A} (${ARGS_A}) and ${hash_B} (${ARGS_B})")
endif()
message(STATUS "same state hash ${hash_A}")
