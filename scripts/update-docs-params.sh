#!/usr/bin/env bash
# Rewrites docs/configuration.md's parameter reference from the declaration
# tables (`ddsbot params --markdown`). The config tests fail while the two differ.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
page="$root/docs/configuration.md"
"$root/scripts/build.sh" >/dev/null
reference=$(mktemp)
trap 'rm -f "$reference" "$page.new"' EXIT
"${BUILD_DIR:-$root/build}/bin/ddsbot" params --markdown >"$reference"
begin='<!-- params:begin (ddsbot params --markdown) -->'
end='<!-- params:end -->'
grep -qF "$begin" "$page" || { echo "$page has no '$begin' line" >&2; exit 1; }
awk -v begin="$begin" -v end="$end" -v file="$reference" '
  $0 == begin { print; while ((getline line < file) > 0) print line; skipping = 1; next }
  $0 == end   { skipping = 0 }
  !skipping   { print }
' "$page" >"$page.new"
mv "$page.new" "$page"
echo "docs/configuration.md: parameter reference updated"
