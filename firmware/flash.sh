#!/usr/bin/env bash
# Flashes the built firmware onto an Uno with avrdude (its bootloader, 115200).
# Usage: firmware/flash.sh /dev/ttyACM0 [build/firmware/ddsbot_uno.hex]
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
port=${1:?usage: flash.sh PORT [HEX]}
hex=${2:-${BUILD_DIR:-$root/build}/firmware/ddsbot_uno.hex}
[ -f "$hex" ] || { echo "no $hex: build first (./scripts/build.sh)" >&2; exit 1; }
[ -e "$port" ] || { echo "no port $port: is the Uno plugged in? (ls /dev/ttyACM* /dev/ttyUSB*)" >&2; exit 1; }
exec avrdude -p atmega328p -c arduino -P "$port" -b 115200 -D -U "flash:w:$hex:i"
