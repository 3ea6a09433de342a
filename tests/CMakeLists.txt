find_package(GTest REQUIRED)
include(GoogleTest)

# One folder per library, mirroring src/; then the schemas and the golden state hashes.
foreach(area core io render presets scenes cli editor schema golden)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${area}/CMakeLists.txt AND NOT area IN_LIST MOTE_SKIP)
    add_subdirectory(${area})
  endif()
endforeach()
