# mote::render: the OpenGL 3.3 core renderer on top of mote::core. libepoxy
# loads GL and EGL entry points at run time (it dlopens libEGL), EGL gives
# headless contexts, stb reads and writes PNG (Debian's libstb ships the
# compiled implementations).

# The GL-free half: RenderDesc, ViewDesc, curves, the camera, debug geometry
# and per-particle looks, with their validation. The io library (to read and
# write them in scene files) and the editor's panels link only this.
add_library(mote_render_data
  validate_render.cpp
  camera.cpp
  debug_lines.cpp
  particle_look.cpp
  flipbook.cpp
  culling.cpp
  trail_history.cpp
  trail_strips.cpp
  render_mesh.cpp
)
add_library(mote::render_data ALIAS mote_render_data)
target_include_directories(mote_render_data PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(mote_render_data PUBLIC mote::core)
mote_target_defaults(mote_render_data)
mote_package_library(mote_render_data render_data HEADERS
  render/camera.hpp render/culling.hpp render/curve.hpp render/debug_lines.hpp render/particle_look.hpp render/render_desc.hpp
  render/render_mesh.hpp render/trail_history.hpp render/trail_strips.hpp render/view_desc.hpp)

# The OpenGL half, unless MOTE_SKIP names render.
if("render" IN_LIST MOTE_SKIP)
  return()
endif()
find_package(PkgConfig REQUIRED)
# Named mote_* so that moteConfig.cmake can make the same targets in a host
# without meeting the host's own.
pkg_check_modules(mote_epoxy REQUIRED IMPORTED_TARGET epoxy)
pkg_check_modules(mote_stb REQUIRED IMPORTED_TARGET stb)
add_library(mote_render
  image.cpp
  egl_context.cpp
  gl_objects.cpp
  shader_sources.cpp
  meshes.cpp
  textures.cpp
  lights.cpp
  frame_target.cpp
  light_buffer.cpp
  light_tiles.cpp
  mesh_cache.cpp
  particle_pass.cpp
  trail_pass.cpp
  scene_passes.cpp
  renderer.cpp
  headless_renderer.cpp
)
add_library(mote::render ALIAS mote_render)
target_include_directories(mote_render PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(mote_render PUBLIC mote::render_data PRIVATE PkgConfig::mote_epoxy PkgConfig::mote_stb ${CMAKE_DL_LIBS})
mote_target_defaults(mote_render)
mote_package_library(mote_render render HEADERS render/context.hpp render/image.hpp render/renderer.hpp)
