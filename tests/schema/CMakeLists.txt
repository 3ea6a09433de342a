# The JSON Schemas carry the C++ validation's ranges: check_schemas.py checks
# them with a standard validator (Python's jsonschema, draft 2020-12) against
# `mote validate`. jsonschema is a requirement of the test suite (CI installs
# python3-jsonschema with scripts/install-deps.sh): found here, not skipped.
find_package(Python3 COMPONENTS Interpreter REQUIRED)
execute_process(COMMAND ${Python3_EXECUTABLE} -c "import jsonschema; jsonschema.Draft202012Validator"
                RESULT_VARIABLE jsonschema_missing OUTPUT_QUIET ERROR_QUIET)
if(jsonschema_missing)
  message(FATAL_ERROR "tests/schema: ${Python3_EXECUTABLE} has no jsonschema module with draft 2020-12 "
                      "(4.0 or later): install python3-jsonschema (scripts/install-deps.sh does), pass "
                      "-DPython3_EXECUTABLE=<a python that has it>, or configure with -DMOTE_BUILD_TESTS=OFF")
endif()

set(mote_option "")
if(TARGET mote)
  set(mote_option --mote $<TARGET_FILE:mote>)
endif()
add_test(NAME schema.ranges_agree_with_validation
         COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/check_schemas.py --root ${PROJECT_SOURCE_DIR}
                 ${mote_option} --work ${CMAKE_CURRENT_BINARY_DIR}/cases)
