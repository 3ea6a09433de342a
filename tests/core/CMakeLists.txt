add_executable(mote_core_tests
  spawning_test.cpp
  playback_test.cpp
  update_modes_test.cpp
  motion_test.cpp
  boundary_test.cpp
  collision_group_test.cpp
  contact_events_test.cpp
  collision_test.cpp
  space_test.cpp
  determinism_test.cpp
  validate_test.cpp
  live_edit_test.cpp
  world_test.cpp
  spawn_shape_test.cpp
  spawn_shapes_test.cpp
  bursts_test.cpp
  grid_solver_test.cpp
  contact_physics_test.cpp
  pair_batches_test.cpp
  threads_test.cpp
  world_collider_test.cpp
  friction_test.cpp
  sand_cone_test.cpp
  fast_pairs_test.cpp
  collider_geometry_test.cpp
  world_terrain_test.cpp
  events_test.cpp
  collider_state_test.cpp
  trace_test.cpp
  forces_test.cpp
  initial_values_test.cpp
  sub_emitter_test.cpp
)
target_link_libraries(mote_core_tests PRIVATE mote::core GTest::gtest_main)
# Internal headers: some tests exercise a kernel directly.
target_include_directories(mote_core_tests PRIVATE ${PROJECT_SOURCE_DIR}/src/core)
mote_target_defaults(mote_core_tests)
gtest_discover_tests(mote_core_tests DISCOVERY_TIMEOUT 60)

# Its own executable: the counting operator new it installs covers no other test.
add_executable(mote_core_alloc_tests warm_step_alloc_test.cpp)
target_link_libraries(mote_core_alloc_tests PRIVATE mote::core GTest::gtest_main)
mote_target_defaults(mote_core_alloc_tests)
gtest_discover_tests(mote_core_alloc_tests DISCOVERY_TIMEOUT 60)
