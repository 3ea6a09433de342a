find_package(GTest REQUIRED)
include(GoogleTest)

# One folder per library, mirroring src/.
foreach(area core io)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${area}/CMakeLists.txt)
    add_subdirectory(${area})
  endif()
endforeach()
