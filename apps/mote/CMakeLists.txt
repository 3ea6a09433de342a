find_package(CLI11 CONFIG REQUIRED)
find_package(nlohmann_json REQUIRED)

add_executable(mote
  main.cpp
  run_command.cpp
  default_scene.cpp
  report.cpp
)
target_link_libraries(mote PRIVATE mote::core CLI11::CLI11 nlohmann_json::nlohmann_json)
mote_target_defaults(mote)
