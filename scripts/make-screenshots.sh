#!/usr/bin/env bash
# Regenerates screenshots/*.png, the README's pictures of the inspector: the scripted tour in
# scripts/gui-tour.json (open the default scene, run a query, compare strategies, open a results file,
# light theme with help), run under xvfb-run at 1600x1000.
#   scripts/make-screenshots.sh [OUT_DIR]      (default: screenshots/)
# Scene: $SCENE when set, else the first shipped scene (data/scenes/*), else the procedural room.
# Binary: $SEEGROUND when set, else build/seeground or build-gui/seeground.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
out=${1:-$root/screenshots}

exe=${SEEGROUND:-}
for candidate in "$root/build/seeground" "$root/build-gui/seeground"; do
  if [ -z "$exe" ] && [ -x "$candidate" ]; then exe=$candidate; fi
done
if [ -z "$exe" ]; then
  echo "make-screenshots: build first (make build), or set SEEGROUND=path/to/seeground" >&2
  exit 1
fi
if ! command -v xvfb-run > /dev/null 2>&1; then
  echo "make-screenshots: needs xvfb-run (apt-get install xvfb xauth)" >&2
  exit 1
fi

scene_args=()
if [ -n "${SCENE:-}" ]; then scene_args=("$SCENE"); fi
log_dir="$root/out/gui-tour"
mkdir -p "$out" "$log_dir"
xvfb-run -a -s "-screen 0 1600x1000x24" "$exe" gui "${scene_args[@]}" \
  --script "$root/scripts/gui-tour.json" --screenshots "$out" --window-log "$log_dir/windows.json"
echo "make-screenshots: wrote $(ls "$out"/*.png | wc -l) images to $out (window log: $log_dir/windows.json)"
