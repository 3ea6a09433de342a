find_package(CLI11 CONFIG REQUIRED)
find_package(nlohmann_json REQUIRED)

add_executable(mote
  main.cpp
  run_command.cpp
  events_log.cpp
  trace_run.cpp
  simulation.cpp
  progress.cpp
  export_command.cpp
  export/exporter.cpp
  export/csv_writer.cpp
  export/ply_writer.cpp
  export/vtk_writer.cpp
  info_command.cpp
  new_command.cpp
  render_command.cpp
  validate_command.cpp
  file_kind.cpp
  writable.cpp
  input_files.cpp
  number_checks.cpp
  convert_command.cpp
  default_scene.cpp
  report.cpp
  bench_command.cpp
  bench/testing_grounds.cpp
  bench/scaling.cpp
  bench/quality.cpp
  bench/emitters.cpp
  bench/colliders.cpp
  bench/groups.cpp
  bench/forces.cpp
  bench/lattice.cpp
  bench/svg_chart.cpp
  bench/result_files.cpp
)
target_link_libraries(mote PRIVATE mote::core mote::io mote::presets CLI11::CLI11 nlohmann_json::nlohmann_json)
target_compile_definitions(mote PRIVATE MOTE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
mote_target_defaults(mote)
if(TARGET mote::render)
  target_link_libraries(mote PRIVATE mote::render)
  target_compile_definitions(mote PRIVATE MOTE_WITH_RENDER)
endif()
