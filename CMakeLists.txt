cmake_minimum_required(VERSION 3.25)
project(mote VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

# As a subproject (add_subdirectory, FetchContent) Mote builds only its
# libraries unless the host asks for more.
option(MOTE_BUILD_TESTS "Build the test suite" ${PROJECT_IS_TOP_LEVEL})
option(MOTE_BUILD_APPS "Build the mote command-line tool" ${PROJECT_IS_TOP_LEVEL})
option(MOTE_BUILD_EDITOR "Build mote-editor (GLFW + Dear ImGui; needs the renderer)" ${PROJECT_IS_TOP_LEVEL})
option(MOTE_BUILD_BENCHMARKS "Build the Google Benchmark microbenchmarks" ${PROJECT_IS_TOP_LEVEL})
option(MOTE_INSTALL "Install rules and the CMake package (find_package(mote))" ${PROJECT_IS_TOP_LEVEL})
option(MOTE_WARNINGS_AS_ERRORS "Treat compiler warnings as errors" OFF)
# Off by default so binaries run on any x86-64. On: wider vectors (AVX2, AVX-512)
# for this machine only. Results stay the same bits: contraction into FMA is off
# and the vectorised reductions (min, max, integer sums) are exact in any order.
option(MOTE_NATIVE "Compile for this machine's instruction set (-march=native)" OFF)
set(MOTE_SKIP "" CACHE STRING "Libraries to leave out of the build, e.g. io;render (the core is always built)")
set(MOTE_SANITIZE "" CACHE STRING "Sanitizers to build with, e.g. address,undefined")

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

list(APPEND CMAKE_MODULE_PATH ${CMAKE_CURRENT_SOURCE_DIR}/cmake)
include(MoteWarnings)
include(MotePackage)

if(MOTE_SANITIZE)
  add_compile_options(-fsanitize=${MOTE_SANITIZE} -fno-omit-frame-pointer -fno-sanitize-recover=all)
  add_link_options(-fsanitize=${MOTE_SANITIZE})
endif()

find_package(glm REQUIRED)

add_subdirectory(src/core)
foreach(library presets io render)
  # src/render always: its GL-free half (mote::render_data) is what io reads
  # and writes; MOTE_SKIP=render leaves out only the OpenGL half.
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/src/${library}/CMakeLists.txt AND
     (library STREQUAL "render" OR NOT library IN_LIST MOTE_SKIP))
    add_subdirectory(src/${library})
  endif()
endforeach()

if(MOTE_BUILD_APPS)
  add_subdirectory(apps/mote)
endif()
if(MOTE_BUILD_EDITOR AND TARGET mote::render AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/apps/editor/CMakeLists.txt)
  add_subdirectory(apps/editor)
endif()

mote_install_package()

if(MOTE_BUILD_BENCHMARKS)
  add_subdirectory(benchmarks)
endif()

if(MOTE_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
