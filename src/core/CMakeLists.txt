# mote::core: the simulation. Standard library and glm (header-only math) only;
# nothing graphical, no file formats.
add_library(mote_core
  api_check.cpp
  emitter_desc.cpp
  checker.cpp
  world_colliders.cpp
  world_contacts.cpp
  event_log.cpp
  volume_set.cpp
  world_force_fields.cpp
  forces.cpp
  emitter_forces.cpp
  collider_grid.cpp
  collider_geometry.cpp
  geometry_surfaces.cpp
  validate.cpp
  validate_curve.cpp
  validate_motion.cpp
  particle_pool.cpp
  emission.cpp
  spawn_shape.cpp
  spawn.cpp
  spawn_initial.cpp
  rotation_pass.cpp
  free_update.cpp
  simd.cpp
  contact_passes.cpp
  contact_update.cpp
  measure.cpp
  desc_sync.cpp
  collision_group.cpp
  emitter_update.cpp
  solvers/pool_reorder.cpp
  solvers/reference_solver.cpp
  solvers/row_grid.cpp
  solvers/pair_lists.cpp
  solvers/pair_batches.cpp
  solvers/grid_solver.cpp
  thread_pool.cpp
  state_hash.cpp
  world.cpp
  world_update.cpp
  world_trace.cpp
  world_state.cpp
  world_sub_emitters.cpp
  sub_emitter_phase.cpp
  validate_state.cpp
  diagnostics.cpp
  scene.cpp
  scene_sub_emitters.cpp
)
add_library(mote::core ALIAS mote_core)
target_include_directories(mote_core
  PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include> $<BUILD_INTERFACE:${PROJECT_BINARY_DIR}/include>
  PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
find_package(Threads REQUIRED)
target_link_libraries(mote_core PUBLIC glm::glm PRIVATE Threads::Threads)
target_compile_features(mote_core PUBLIC cxx_std_20)
mote_target_defaults(mote_core)
# The public headers: include/mote/*.hpp, with the generated version.hpp.
file(GLOB core_headers RELATIVE ${PROJECT_SOURCE_DIR}/include/mote CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/include/mote/*.hpp)
mote_package_library(mote_core core HEADERS ${core_headers})
