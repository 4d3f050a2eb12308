if(NOT DDSBOT_SKIP_UNIT)
  add_subdirectory(unit)
endif()
add_subdirectory(integration)
