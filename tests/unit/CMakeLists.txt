add_subdirectory(config)
add_subdirectory(core)
add_subdirectory(launcher)
add_subdirectory(common)
