# The Uno's wire protocol (COBS frames, CRC-16, the message layouts), header
# only. Its headers stay in the sketch's folder, firmware/ddsbot_uno/src,
# because the Arduino IDE compiles only what is there; every host program
# reaches them through this target, never through a path into firmware/.
add_library(ddsbot_uno_protocol INTERFACE)
add_library(ddsbot::uno_protocol ALIAS ddsbot_uno_protocol)
target_include_directories(ddsbot_uno_protocol INTERFACE ${PROJECT_SOURCE_DIR}/firmware/ddsbot_uno/src)
