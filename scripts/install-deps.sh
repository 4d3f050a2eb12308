#!/usr/bin/env bash
# The one list of Debian 12 packages ddsbot needs to build, run and test.
# Installs only what is missing, so a second run costs one dpkg query.
set -euo pipefail

packages=(
  build-essential cmake pkg-config
  libfastrtps-dev libfastcdr-dev fastddsgen default-jre-headless fastdds-tools
  libyaml-cpp-dev libgtest-dev libgmock-dev libbenchmark-dev
  libcli11-dev libeigen3-dev libmatio-dev gnuplot-nox libpng-dev nlohmann-json3-dev
  libzstd-dev zlib1g-dev libwebsocketpp-dev libasio-dev libssl-dev openssl libtinyxml2-dev
  iproute2 stress-ng chromium tmux
  gcc-avr avr-libc arduino-core-avr arduino-mk avrdude
  simavr libsimavr-dev libelf-dev
)

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done

if ((${#missing[@]})); then
  echo "install-deps: installing ${missing[*]}"
  if [ "$(id -u)" -ne 0 ]; then SUDO=sudo; else SUDO=; fi
  export DEBIAN_FRONTEND=noninteractive
  $SUDO apt-get update -qq
  $SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}"
fi

# The tests' independent clients (tests/mcap_reader: recordings;
# tests/live_client: the Foxglove bridge and the live page; tests/ros2_wire:
# ROS 2's own decoder of what ddsbot-ros2 writes), each pinned by
# its lockfile and installed again only when the lockfile changed. Node and
# npm come with the machine (Debian's own npm conflicts with a newer node).
# puppeteer-core drives Debian's chromium and downloads no browser.
command -v npm >/dev/null || { echo "install-deps: npm (with node) is needed for the tests" >&2; exit 1; }
tests_root="$(cd "$(dirname "$0")/.." && pwd)/tests"
for tests_js in "$tests_root/mcap_reader" "$tests_root/live_client" "$tests_root/ros2_wire"; do
  if [ ! -f "$tests_js/node_modules/.package-lock.json" ] ||
     ! cmp -s "$tests_js/package-lock.json" "$tests_js/node_modules/.ddsbot-lock"; then
    echo "install-deps: npm ci in ${tests_js#"$tests_root"/}"
    (cd "$tests_js" && PUPPETEER_SKIP_DOWNLOAD=1 npm ci --no-audit --no-fund --loglevel=error &&
       cp package-lock.json node_modules/.ddsbot-lock)
  fi
done
