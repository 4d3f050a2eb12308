#!/usr/bin/env bash
# The one list of Debian 12 packages ddsbot needs to build, run and test.
# Installs only what is missing, so a second run costs one dpkg query.
set -euo pipefail

packages=(
  build-essential cmake pkg-config
  libfastrtps-dev libfastcdr-dev fastddsgen default-jre-headless fastdds-tools
  libyaml-cpp-dev libgtest-dev libgmock-dev libbenchmark-dev
  libcli11-dev libeigen3-dev libmatio-dev gnuplot-nox libpng-dev nlohmann-json3-dev
  libzstd-dev zlib1g-dev
  iproute2 stress-ng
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

# The tests' independent readers of recordings (tests/mcap_reader), pinned by
# its lockfile; installed again only when the lockfile changed. Node and npm
# come with the machine (Debian's own npm conflicts with a newer node).
command -v npm >/dev/null || { echo "install-deps: npm (with node) is needed for the tests" >&2; exit 1; }
tests_js="$(cd "$(dirname "$0")/.." && pwd)/tests/mcap_reader"
if [ ! -f "$tests_js/node_modules/.package-lock.json" ] ||
   ! cmp -s "$tests_js/package-lock.json" "$tests_js/node_modules/.ddsbot-lock"; then
  echo "install-deps: npm ci in tests/mcap_reader"
  (cd "$tests_js" && npm ci --no-audit --no-fund --loglevel=error &&
     cp package-lock.json node_modules/.ddsbot-lock)
fi
