# Builds the sketch with Debian's arduino-mk (packages arduino-mk and
# arduino-core-avr):   make            -> build-uno/ddsbot_uno.hex
#                      make upload MONITOR_PORT=/dev/ttyACM0
# CMake's `firmware` target runs this with OBJDIR set to build/firmware.
TARGET = ddsbot_uno
BOARD_TAG = uno
ARDUINO_DIR = /usr/share/arduino
ARDMK_DIR = /usr/share/arduino
AVR_TOOLS_DIR = /usr
# avr-gcc 5.4's libc lacks DECIMAL_DIG, which the core's WString.cpp needs.
CXXFLAGS_STD = -std=gnu++11 -DDECIMAL_DIG=17
CXXFLAGS += -Wall -Wextra $(EXTRA_CXXFLAGS)
OBJDIR ?= build-uno
ARDUINO_LIBS =
include $(ARDMK_DIR)/Arduino.mk
