#!/usr/bin/env bash
# Builds firmware/ddsbot_uno with arduino-mk into OUT, prints its size, and
# fails if flash or RAM use reaches LIMIT percent of the Uno's.
# Usage: build-firmware.sh OUT [LIMIT [EXTRA_CXXFLAGS]]
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
out=$1
limit=${2:-60}
extra=${3:-}
mkdir -p "$out"
if ! make -C "$here/ddsbot_uno" OBJDIR="$out" EXTRA_CXXFLAGS="$extra" --no-print-directory \
    >"$out/make.log" 2>&1; then
  cat "$out/make.log" >&2
  exit 1
fi
report=$(avr-size --mcu=atmega328p -C --format=avr "$out/ddsbot_uno.elf")
echo "$report" | grep -E "Program|Data"
for section in Program Data; do
  percent=$(echo "$report" | sed -n "s/^$section: .*(\([0-9.]*\)% Full).*/\1/p")
  if awk -v p="$percent" -v l="$limit" 'BEGIN { exit !(p >= l) }'; then
    echo "firmware: $section uses $percent % of the Uno, the limit is $limit %" >&2
    exit 1
  fi
done
