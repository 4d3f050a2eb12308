# ddsbot-simavr is GPL-3.0 (see LICENSE and README.md): it links simavr.
find_path(SIMAVR_INCLUDE_DIR sim_avr.h PATH_SUFFIXES simavr REQUIRED)
find_library(SIMAVR_LIBRARY simavr REQUIRED)
find_library(ELF_LIBRARY elf REQUIRED)
find_library(UTIL_LIBRARY util REQUIRED)

add_executable(ddsbot-simavr main.cpp simavr_node.cpp uno_simulation.cpp avr_board.cpp pty_bridge.cpp)
# simavr's headers include each other by bare name: its folder is an include path.
target_include_directories(ddsbot-simavr SYSTEM PRIVATE ${SIMAVR_INCLUDE_DIR})
target_link_libraries(ddsbot-simavr PRIVATE ddsbot::uno_link ddsbot::node ${SIMAVR_LIBRARY}
  ${ELF_LIBRARY} ${UTIL_LIBRARY} Threads::Threads)
ddsbot_warnings(ddsbot-simavr)
add_dependencies(ddsbot-simavr firmware)
