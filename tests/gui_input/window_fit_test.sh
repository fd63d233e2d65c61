#!/usr/bin/env bash
# The window under a researcher's hands, with real X input (Xvfb + xdotool): resized 1600x1000 ->
# 800x600 -> 1600x1000 -> 1024x640, every panel stays on screen and, from 1024x640 up, fills the window
# with the Scene path field and the Query combos usable; Ctrl +/- and Ctrl+0 zoom the fonts (kept in
# ui.json); a panel dragged away goes back with View > Reset layout; a query in Chinese with an emoji
# above U+FFFF reaches ground() unchanged; a 6000 px PNG of the 3D view is exported while frames keep
# coming (no frame with 100 ms of work on the window's thread), a width over the limit is an error
# without the last export's "saved" line, and a 12000 px export is cancelled without leaving a file.
#
#   window_fit_test.sh SEEGROUND SOURCE_DIR WORK_DIR
# Exit 0 pass, 1 fail, 77 skipped (no Xvfb / xdotool / jq / ImageMagick).
set -uo pipefail
exe=$1 src=$2 work=$3

# shellcheck source=tests/gui_input/harness.sh
source "$(dirname "$0")/harness.sh"

start_xvfb 2000x1200

step="start"
(cd "$work" && ASAN_OPTIONS="${ASAN_OPTIONS:-}:detect_leaks=0" HOME=$work/home XDG_CONFIG_HOME=$work/home/.config \
  exec "$exe" gui --size 1600x1000 --state-file "$state" --out "$work/out" > "$gui_log" 2>&1) &
gui_pid=$!
pids+=("$gui_pid")
wait_for '.scene.name != "" and .scene.loading == false' 20
find_window

inspect='["Scene", "Query", "3D view", "Grounding view", "Transcript"]'
# Every docked panel drawn, inside the display; with $2 = full, also filling it to the right and bottom.
panels_fit() {
  local w=$1 h=$2
  xdotool windowsize --sync "$wid" "$w" "$h" 2> /dev/null || xdotool windowsize "$wid" "$w" "$h"
  wait_for ".display == [$w, $h]" 10
  sleep 0.5 # the frame after the new size places the panels
  wait_for "([.items | to_entries[] | select(.key | startswith(\"window.\")) | .value]
    | length >= 5 and all(.[0] >= 0 and .[1] >= 0 and .[2] <= $w + 0.5 and .[3] <= $h + 0.5))" 5
  windows_are "$inspect"
}

step="800x600: every panel on screen"
panels_fit 800 600

step="1600x1000: the panels fill the window again"
panels_fit 1600 1000
check '.items["window.Grounding view"][2] >= 1598 and .items["window.Transcript"][3] >= .display[1] - 2 * .ui.font_px - 12'

step="1024x640: on screen, filled, the main controls usable"
panels_fit 1024 640
check '.items["window.Grounding view"][2] >= 1022'
# The path field keeps room for a path (it vanished at 800 px), the agent combo for its name.
check '(.items["scene.path"][2] - .items["scene.path"][0]) >= 8 * .ui.font_px'
check '.items["window.Scene"][2] - .items["window.Scene"][0] >= 16 * .ui.font_px'
screenshot 01-1024x640

step="Ctrl +, Ctrl -, Ctrl+0 zoom the fonts and keep the zoom"
click_inside Scene
px=$(jq '.ui.font_px' "$state")
key ctrl+plus
wait_for '.ui.zoom > 1.05 and .ui.zoom < 1.15' 5
wait_for ".ui.font_px > $px" 5
panels_fit 1024 640
jq -e '.zoom > 1.05' "$work/home/.config/seeground/ui.json" > /dev/null || fail "ui.json does not keep the zoom"
# One tap a frame or so apart, as hands make them: two of the same chord inside one slow frame (under
# ASan) read as one key held down.
sleep 0.5
key ctrl+minus
wait_for '.ui.zoom == 1' 5
sleep 0.5
key ctrl+minus
wait_for '.ui.zoom > 0.85 and .ui.zoom < 0.95' 5
sleep 0.5
key ctrl+0
wait_for ".ui.zoom == 1 and .ui.font_px == $px" 5

step="View > Reset layout puts a dragged panel back"
home=$(jq -c '.items["window.Transcript"]' "$state")
read -r tx ty < <(jq -r '.items["window.Transcript"] | "\(.[0] + 60 | floor) \(.[1] + 8 | floor)"' "$state")
xdotool mousemove --window "$wid" "$tx" "$ty" mousedown 1 sleep 0.2 mousemove --window "$wid" $((tx - 120)) $((ty - 200)) \
  sleep 0.2 mousemove --window "$wid" $((tx - 150)) $((ty - 250)) sleep 0.2 mouseup 1
wait_for ".items[\"window.Transcript\"] != $home" 5
click menu.view
click menu.view.reset_layout
wait_for ".items[\"window.Transcript\"] == $home" 5

step="a query in Chinese with an emoji above U+FFFF reaches ground() unchanged"
query='椅子 🪑 next to the 桌子'
click query.text
key ctrl+a
# xdotool types a character outside the keymap by remapping a spare key for it, and now and then the
# app reads a key before the remap reached it: a lost character is xdotool's, so typing is retried
# (a character turned into another, or U+FFFD, would still fail every try). Each try types slower: on a
# loaded machine (the whole suite under ASan beside another job) three tries at 100 ms each lost one.
for try in 1 2 3 4 5; do
  key ctrl+a BackSpace
  wait_for '.query.text == ""' 5
  xdotool type --delay $((100 * try)) "$query"
  sleep 1
  jq -e ".query.text == \"$query\"" "$state" > /dev/null && break
  echo "try $try typed: $(jq -r .query.text "$state")"
done
wait_for ".query.text == \"$query\"" 5
key Return
wait_for ".job == null and .trace != null and .trace.utterance == \"$query\"" 30
check ".query.text == \"$query\""

step="a 6000 px PNG of the 3D view exports while the frames keep coming"
key ctrl+e
wait_for '.windows | index("Export") != null'
click export.what.view3d
click export.width
key ctrl+a
type_text "6000px"
wait_for '.items["export.button"] != null'
click export.button
wait_for '.export.running == true' 10
wait_for '.export.running == false' 120
check '.export.error == "" and (.export.saved | test("6000x"))'
png=$(jq -r '.export.saved | sub("^saved "; "") | sub(" \\(.*$"; "")' "$state")
[ -f "$png" ] || fail "no file at $png"
[ "$(identify -format '%w' "$png")" = 6000 ] || fail "$png is not 6000 px wide"
read -r frames median longest cpu gap < <(jq -r '.export | "\(.frames) \(.median_frame_ms) \(.longest_frame_ms)
  \(.longest_frame_cpu_ms) \(.longest_frame_gap_ms)"' "$state" | tr '\n' ' ')
echo "during the 6000 px export: $frames frames, median $median ms, longest $longest ms (of it $cpu ms CPU" \
  "on the window's thread), longest gap between two $gap ms"
# A frozen window draws one frame for the whole export (6.2 s at 12000 px before the worker). Here the
# frames keep coming, none with 100 ms of work on the window's thread, half of them under 100 ms of
# wall time; a machine whose other processes hold both cores can still delay one (reported above).
awk -v n="$frames" -v m="$median" -v c="$cpu" 'BEGIN { exit !(n >= 3 && m < 100 && c < 100) }' ||
  fail "frames did not keep coming during the export: $frames frames, median $median ms, CPU $cpu ms"

step="an over-limit width is an error, without the last export's saved line above it"
click export.width
key ctrl+a
type_text "20000px"
click export.button
wait_for '.export.running == false and (.export.error | test("12000")) and .export.saved == ""' 5

step="a 12000 px export cancelled leaves no file"
click export.width
key ctrl+a
type_text "12000px"
before=$(find "$work/out" -name '*.png' | wc -l)
click export.button
wait_for '.export.running == true' 10
click export.cancel
wait_for '.export.running == false and (.export.error | startswith("cancelled"))' 5
wait_for '.export.finishing_cancelled == 0' 120
[ "$(find "$work/out" -name '*.png' | wc -l)" = "$before" ] || fail "the cancelled export left a file"

step="quit"
key ctrl+q
for _ in $(seq 100); do kill -0 "$gui_pid" 2> /dev/null || break; sleep 0.1; done
wait "$gui_pid"
rc=$?
gui_pid=
[ $rc -eq 0 ] || fail "the inspector exited with status $rc"
echo "PASS: window fit, zoom, Unicode query and export test (screenshots in $work/shots)"
