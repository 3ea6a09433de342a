# mote::io: Mote's file formats (docs/file-format.md). JSON through
# nlohmann-json, binary by hand; on top of mote::core, which knows no files.
find_package(nlohmann_json 3.10 REQUIRED)
# Mesh colliders' files (OBJ, PLY); private to io: the core never sees it.
find_package(assimp REQUIRED)

add_library(mote_io
  angles.cpp
  generator.cpp
  binary_fields.cpp
  binary_header.cpp
  diagnostic.cpp
  emitter_file.cpp
  hash.cpp
  json_document.cpp
  json_header.cpp
  json_reader.cpp
  json_writer.cpp
  loading.cpp
  look_file.cpp
  look_ref.cpp
  mesh_soup.cpp
  mesh_file.cpp
  render_mesh_file.cpp
  look_mesh_io.cpp
  spawn_mesh_io.cpp
  collider_geometry_io.cpp
  migrate.cpp
  resource_cache.cpp
  save.cpp
  scene_binary.cpp
  scene_file.cpp
  snapshot_file.cpp
  trace_file.cpp
)
add_library(mote::io ALIAS mote_io)
target_include_directories(mote_io PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
# Files hold render settings (RenderDesc, ViewDesc): mote::render_data, the
# GL-free half of the renderer, built by src/render even when MOTE_SKIP leaves
# out its OpenGL half.
target_link_libraries(mote_io PUBLIC mote::core mote::render_data PRIVATE nlohmann_json::nlohmann_json assimp::assimp)
target_compile_features(mote_io PUBLIC cxx_std_20)
mote_target_defaults(mote_io)
file(GLOB io_headers RELATIVE ${PROJECT_SOURCE_DIR}/include/mote CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/include/mote/io/*.hpp)
mote_package_library(mote_io io HEADERS ${io_headers})

# libFuzzer targets: clang only, on request (tests/fuzz/README.md).
option(MOTE_BUILD_FUZZERS "Build the libFuzzer targets of the file parsers (clang only)" OFF)
if(MOTE_BUILD_FUZZERS)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "MOTE_BUILD_FUZZERS needs clang (CXX=clang++)")
  endif()
  # Coverage feedback from the code under test, not only from the entry points.
  target_compile_options(mote_io PRIVATE -fsanitize=fuzzer-no-link)
  target_compile_options(mote_core PRIVATE -fsanitize=fuzzer-no-link)
  add_subdirectory(${PROJECT_SOURCE_DIR}/tests/fuzz ${PROJECT_BINARY_DIR}/tests/fuzz)
endif()
