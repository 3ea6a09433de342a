add_executable(mote main.cpp)
target_link_libraries(mote PRIVATE mote::core)
mote_target_defaults(mote)
