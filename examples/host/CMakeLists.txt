# A game-like host of Mote in its own CMake project: its own window and
# frame loop (GLFW), its own job system (job_system.cpp, a mote::TaskSystem),
# and Mote's renderer drawing a scene file.
#
# Against an installed Mote (cmake --install, the .deb):
#   cmake -S examples/host -B build/host -DCMAKE_PREFIX_PATH=/path/to/prefix
# Against Mote's sources, without installing (add_subdirectory or FetchContent):
#   cmake -S examples/host -B build/host -DMOTE_HOST_SOURCE_DIR=$PWD
cmake_minimum_required(VERSION 3.25)
project(mote_host LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

set(MOTE_HOST_SOURCE_DIR "" CACHE PATH "Mote's source folder: build it with the host (FetchContent) instead of find_package")
if(MOTE_HOST_SOURCE_DIR)
  include(FetchContent)
  FetchContent_Declare(mote SOURCE_DIR ${MOTE_HOST_SOURCE_DIR})
  FetchContent_MakeAvailable(mote)  # a subproject: only its libraries are built
else()
  find_package(mote 0.1 REQUIRED COMPONENTS core io render)
endif()
find_package(glfw3 3.3 REQUIRED)
find_package(Threads REQUIRED)

add_executable(mote-host main.cpp job_system.cpp scene_player.cpp)
target_link_libraries(mote-host PRIVATE mote::core mote::io mote::render glfw Threads::Threads)
target_compile_options(mote-host PRIVATE -Wall -Wextra)
