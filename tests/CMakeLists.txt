# Shared by tests and benchmarks: the seed robot.
include_directories(${CMAKE_CURRENT_SOURCE_DIR}/support)
add_subdirectory(unit)
add_subdirectory(integration)
if(DDSBOT_BUILD_BENCHMARKS)
  add_subdirectory(benchmarks)
endif()
