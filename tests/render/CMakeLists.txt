# Renderer tests. The GL ones run headless on llvmpipe (Mesa's software
# rasteriser) through EGL: no GPU and no display needed.
add_executable(mote_render_tests
  curve_test.cpp
  trail_history_test.cpp
  validate_test.cpp
  camera_test.cpp
  debug_lines_test.cpp
  image_test.cpp
  context_test.cpp
  pixels_test.cpp
  look_test.cpp
  frame_cost_test.cpp
  reference_test.cpp
  output_test.cpp
  culling_test.cpp
  flipbook_test.cpp
  soft_particles_test.cpp
  lights_test.cpp
  render_mesh_test.cpp
  mesh_pixels_test.cpp
  spin_pixels_test.cpp
)
# libepoxy for the tests that play a host with a framebuffer of its own.
target_link_libraries(mote_render_tests PRIVATE mote::render epoxy GTest::gtest_main)
target_include_directories(mote_render_tests PRIVATE ${PROJECT_SOURCE_DIR}/src/render)
target_compile_definitions(mote_render_tests PRIVATE
  MOTE_RENDER_REFERENCE_DIR="${PROJECT_SOURCE_DIR}/tests/data/render")
mote_target_defaults(mote_render_tests)
# Mesa's drivers are not built with the sanitizers; LeakSanitizer would
# report what llvmpipe keeps until exit, so leak checks stay off here.
gtest_discover_tests(mote_render_tests DISCOVERY_TIMEOUT 60 TEST_PREFIX "render."
  PROPERTIES ENVIRONMENT "ASAN_OPTIONS=detect_leaks=0")
