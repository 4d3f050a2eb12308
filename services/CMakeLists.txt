# The libraries first, in layer order (services/lib/CMakeLists.txt), then one
# folder per program: the graph's services, and the command-line tool.
add_subdirectory(lib)
add_subdirectory(plant)
add_subdirectory(wheel_controller)
add_subdirectory(odometry)
add_subdirectory(scenario)
add_subdirectory(recorder)
add_subdirectory(replay)
add_subdirectory(foxglove_bridge)
add_subdirectory(serial_gateway)
add_subdirectory(simavr)
add_subdirectory(pingpong)
add_subdirectory(ddsbot)
