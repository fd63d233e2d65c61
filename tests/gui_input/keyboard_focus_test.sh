#!/usr/bin/env bash
# Keys go where the eye is, with real X input (Xvfb + xdotool): in the Results workspace with a case
# open, the query field is clicked, "the black chair" typed, Enter, then "the jacket 2" and every other
# single-key shortcut of the inspector's table (read from the state file): the field keeps the keyboard
# and no tag, case, filter, image mode or 3D toggle changes. Ctrl+Shift+Enter from the field runs
# Compare (all five tiles), not a single run. Esc closes an enlarged Compare tile and the Export window. Opening the procedural room
# clears the case's truth and recorded answer.
#
#   keyboard_focus_test.sh SEEGROUND SOURCE_DIR WORK_DIR
# Exit 0 pass, 1 fail, 77 skipped (no Xvfb / xdotool / jq / ImageMagick).
set -uo pipefail
exe=$1 src=$2 work=$3

# shellcheck source=tests/gui_input/harness.sh
source "$(dirname "$0")/harness.sh"

make_results
start_xvfb 1600x1000

step="start"
ASAN_OPTIONS="${ASAN_OPTIONS:-}:detect_leaks=0" HOME=$work/home XDG_CONFIG_HOME=$work/home/.config "$exe" gui \
  --size 1600x1000 --state-file "$state" --out "$work/out" > "$gui_log" 2>&1 &
gui_pid=$!
pids+=("$gui_pid")
wait_for '.scene.name != "" and .scene.loading == false' 20
find_window

step="open the results and a case"
key ctrl+shift+o
wait_for '.windows | index("Open") != null'
click browser.path
type_text "$work/eval"
key Return
wait_for ".workspace == \"Results\" and .results.rows == $rows and (.windows | index(\"Open\")) == null"
wait_for '.typing == false'
key j
wait_for ".results.current == 0 and .scene.name == \"$room\" and .job == null and .trace != null" 20
check '.query.truth_id != null and .query.truth_source == "results.jsonl"'
before=$(jq -c '{current: .results.current, tags: .results.tags, note: .results.note, view3d, image_mode,
  wrong_only, workspace, help, tagged: .results.tagged_cases}' "$state")

step="type a query, Enter, type on"
click query.text
key ctrl+a
type_text "the black chair"
key Return
wait_for '.query.text == "the black chair" and .job == null and .trace != null' 20
wait_for '.typing == true' 5 # the field took the keyboard back after Enter
# The issue's words, then every other single key of the shortcut table (Home moves the cursor, so not it).
letters=$(jq -r '[.shortcuts[] | select(.focus == "not typing" and .key >= 48 and .key <= 90)
  | .key] | implode | ascii_downcase' "$state")
[ ${#letters} -ge 12 ] || fail "the shortcut table lists only '$letters'"
tail_text=" the jacket 2 $letters"
type_text "$tail_text"
wait_for ".query.text == \"the black chair$tail_text\"" 10
check '.typing == true'
after=$(jq -c '{current: .results.current, tags: .results.tags, note: .results.note, view3d, image_mode,
  wrong_only, workspace, help, tagged: .results.tagged_cases}' "$state")
[ "$before" = "$after" ] || fail "typed text acted as shortcuts: before $before, after $after"
[ ! -e "$work/eval/results.jsonl.tags.json" ] || jq -e '.cases == {}' "$work/eval/results.jsonl.tags.json" > /dev/null ||
  fail "a tag was written: $(cat "$work/eval/results.jsonl.tags.json")"
screenshot 01-typed-after-enter

step="Ctrl+Shift+Enter from the query field runs Compare"
key ctrl+a
type_text "the bed"
wait_for '.query.text == "the bed"'
key ctrl+shift+Return
wait_for '.workspace == "Compare"' 10
wait_for '.job == null and .compare == 5' 60
check '.typing == true and .query.text == "the bed" and .compare_cancelled == false'
screenshot 02-compare-from-field

step="Esc closes an enlarged Compare tile, then Export"
click compare.tile.2
wait_for '.windows | index("Compare tile") != null' 5
key Escape
wait_for '(.windows | index("Compare tile")) == null' 5
key ctrl+e
wait_for '.windows | index("Export") != null'
key Escape
wait_for '(.windows | index("Export")) == null' 5

step="a single key acts once no field has the keyboard"
click_inside Compare
wait_for '.typing == false'
cut=$(jq '.view3d.ceiling_cut' "$state")
key c
wait_for ".view3d.ceiling_cut == $([ "$cut" = true ] && echo false || echo true)" 5

step="another scene drops the case's truth and recorded answer"
key ctrl+3
wait_for '.workspace == "Results"'
click_inside Results
wait_for '.typing == false'
key j
wait_for '.results.current == 1 and .job == null and .query.truth_id != null' 20
key ctrl+1
wait_for '.workspace == "Inspect"'
click scene.procedural
wait_for '.scene.name == "procedural_room" and .scene.loading == false' 20
check '.query.truth_id == null and .query.truth_source == "" and .query.replay_id == null and .trace == null'
screenshot 03-procedural-after-case

step="quit"
key ctrl+q
for _ in $(seq 100); do kill -0 "$gui_pid" 2> /dev/null || break; sleep 0.1; done
wait "$gui_pid"
rc=$?
gui_pid=
[ $rc -eq 0 ] || fail "the inspector exited with status $rc"
echo "PASS: keyboard focus test (screenshots in $work/shots)"
