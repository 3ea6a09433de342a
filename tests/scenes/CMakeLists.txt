# The example scenes of scenes/: each is loaded, validated, run for some
# hundreds of frames and checked against what it is meant to show.
add_executable(mote_scenes_tests
  scene_run.cpp
  all_scenes_test.cpp
  fountain_test.cpp
  explosion_test.cpp
  rain_test.cpp
  snow_globe_test.cpp
  sand_box_test.cpp
  obstacles_test.cpp
  capsule_sparks_test.cpp
  ring_test.cpp
  intermittent_test.cpp
  moving_parent_test.cpp
  mixed_colliders_test.cpp
  stress_test.cpp
  sand_heightfield_test.cpp
  rain_roof_test.cpp
  two_hoppers_test.cpp
  trails_test.cpp
  falling_crates_test.cpp
  campfire_test.cpp
  moving_torch_test.cpp
  firework_test.cpp
)
target_link_libraries(mote_scenes_tests PRIVATE mote::io GTest::gtest_main)
target_compile_definitions(mote_scenes_tests PRIVATE MOTE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
mote_target_defaults(mote_scenes_tests)
gtest_discover_tests(mote_scenes_tests TEST_PREFIX "scenes." DISCOVERY_TIMEOUT 60)
