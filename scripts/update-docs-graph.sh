#!/bin/sh
# Regenerates docs/graph-*.dot from the programs themselves (`ddsbot graph`),
# and their SVG pictures when Graphviz's `dot` is installed. The test
# Graph.TheDocumentedGraphsAreTheProgramsOwn fails until this is run after a
# change to which topics a service reads or writes.
set -eu
cd "$(dirname "$0")/.."
ddsbot=build/bin/ddsbot
[ -x "$ddsbot" ] || { echo "build first: ./scripts/build.sh" >&2; exit 1; }
for pair in sim.yaml:simulated hardware.yaml:hardware; do
  config=${pair%%:*}
  name=${pair##*:}
  "$ddsbot" graph "config/$config" --dot --with-recorder > "docs/graph-$name.dot"
  if command -v dot > /dev/null; then
    dot -Tsvg "docs/graph-$name.dot" > "docs/graph-$name.svg"
  else
    echo "graphviz not installed: docs/graph-$name.svg left as it was" >&2
  fi
done
echo "docs/graph-*.dot updated"
