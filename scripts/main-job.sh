#!/usr/bin/env bash
# The main job: the paper's campaign (baffle at -17, 0, 17 deg, both running directions, 350 km/h,
# 80 N static uplift, 110-180 N window) on pantopt's built-in pantograph model, refined to a
# verified equalisation angle. Installs and builds what it needs first (Debian 12, as root).
# Extra arguments go to `pantopt run` (e.g. --json). The store and run directories are written to
# ./paper-350-run/ (a fresh campaign each time).
set -euo pipefail
repo="$(cd "$(dirname "$0")/.." && pwd)"
"$repo/scripts/setup.sh" >&2  # stdout is pantopt's alone (e.g. one JSON object with --json)
out="$PWD/paper-350-run"
rm -rf "$out"
mkdir -p "$out"
cp "$repo/data/campaigns/paper-350.toml" "$out/"
exec "$repo/build/app/pantopt" run "$out/paper-350.toml" "$@"
