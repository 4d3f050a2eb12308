# The Uno's firmware, built with Debian's arduino-mk (not CMake's compiler):
# build/firmware/ddsbot_uno.elf and .hex, with the size check.
set(firmware_out ${CMAKE_BINARY_DIR}/firmware)
file(GLOB firmware_sources ${CMAKE_CURRENT_SOURCE_DIR}/ddsbot_uno/src/*.h)
add_custom_command(
  OUTPUT ${firmware_out}/ddsbot_uno.elf ${firmware_out}/ddsbot_uno.hex
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/build-firmware.sh ${firmware_out} 60
  DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/ddsbot_uno/ddsbot_uno.ino ${firmware_sources}
          ${CMAKE_CURRENT_SOURCE_DIR}/ddsbot_uno/Makefile ${CMAKE_CURRENT_SOURCE_DIR}/build-firmware.sh
  COMMENT "firmware: arduino-mk building firmware/ddsbot_uno"
  VERBATIM)
add_custom_target(firmware ALL DEPENDS ${firmware_out}/ddsbot_uno.elf ${firmware_out}/ddsbot_uno.hex)

if(DDSBOT_BUILD_TESTS)
  # The same firmware speaking protocol version 2, for the test that the
  # gateway refuses it with a clear message. It depends on the sources, not
  # on the other target's ddsbot_uno.elf: a custom command's output named by
  # two targets is made by each of them, and under make -j both ran
  # arduino-mk into firmware/ at once. The target dependency keeps the two
  # builds one after the other.
  add_custom_command(
    OUTPUT ${firmware_out}/wrong_version/ddsbot_uno.elf
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/build-firmware.sh ${firmware_out}/wrong_version 60
            -DDDSBOT_PROTOCOL_VERSION=2
    DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/ddsbot_uno/ddsbot_uno.ino ${firmware_sources}
            ${CMAKE_CURRENT_SOURCE_DIR}/ddsbot_uno/Makefile ${CMAKE_CURRENT_SOURCE_DIR}/build-firmware.sh
    COMMENT "firmware: the protocol-version-2 variant for the tests"
    VERBATIM)
  add_custom_target(firmware_wrong_version ALL DEPENDS ${firmware_out}/wrong_version/ddsbot_uno.elf)
  add_dependencies(firmware_wrong_version firmware)
endif()

