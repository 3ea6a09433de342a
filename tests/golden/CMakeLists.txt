# Golden state hashes of every example scene and preset (state_hashes.tsv),
# in every preset that runs the suite (Release and the sanitizers): a change
# of results between builds or compilers shows here.
if(NOT TARGET mote)
  return()
endif()
find_package(Python3 COMPONENTS Interpreter REQUIRED)
add_test(NAME golden.state_hashes
         COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/check_hashes.py --root ${PROJECT_SOURCE_DIR}
                 --mote $<TARGET_FILE:mote>)
