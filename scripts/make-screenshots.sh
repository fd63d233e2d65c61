#!/usr/bin/env bash
# Regenerates screenshots/*.png, the README's pictures of the inspector (and its paper figure,
# screenshots/figure.png, from `seeground figure`): the scripted tour in
# scripts/gui-tour.json (open the default scene, run a query, compare strategies, open a results file,
# light theme with help), run under xvfb-run at 1600x1000.
#   scripts/make-screenshots.sh [OUT_DIR]      (default: screenshots/)
# Scene: $SCENE when set, else the first shipped scene (data/scenes/index.json), else the procedural
# room. Results: a fresh offline evaluation of that shipped scene, else scripts/gui-tour-results.jsonl.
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

# The Results picture shows a real evaluation: the offline agent over the default shipped scene's
# queries (boxes only, a second or so). Without a shipped scene the tour's sample results are used.
first_scene=$(python3 -c 'import json,sys; print(json.load(open(sys.argv[1]))["scenes"][0]["path"])' \
  "$root/data/scenes/index.json" 2> /dev/null || true)
if [ -z "${SCENE:-}" ] && [ -n "$first_scene" ] && [ -f "$root/data/scenes/$first_scene/queries.jsonl" ]; then
  olt="$log_dir/olt"
  mkdir -p "$olt"
  cp "$root/data/scenes/$first_scene/objects.json" "$olt/$first_scene.json"
  rm -rf "$log_dir/eval" # a fresh run each time; the tour also tags a case: start from none
  "$exe" eval --queries "$root/data/scenes/$first_scene/queries.jsonl" --olt "$olt" \
    --out "$log_dir/eval" > "$log_dir/eval.txt"
  export SG_TOUR_RESULTS="$log_dir/eval/results.jsonl"
fi

xvfb-run -a -s "-screen 0 1600x1000x24" "$exe" gui "${scene_args[@]}" \
  --script "$root/scripts/gui-tour.json" --screenshots "$out" --window-log "$log_dir/windows.json"
# The README's paper figure (`seeground figure`, no window needed): four cases of a shipped bedroom.
if [ -f "$root/data/scenes/synth_bedroom_01/queries.jsonl" ]; then
  ids=synth_bedroom_01_q024,synth_bedroom_01_q012,synth_bedroom_01_q010,synth_bedroom_01_q014
  "$exe" figure --queries "$root/data/scenes/synth_bedroom_01/queries.jsonl" --ids "$ids" --overview \
    --cols 2 --width 7in -o "$out/figure.png" > "$log_dir/figure.txt"
fi
echo "make-screenshots: wrote $(ls "$out"/*.png | wc -l) images to $out (window log: $log_dir/windows.json)"
