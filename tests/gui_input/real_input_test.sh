#!/usr/bin/env bash
# The inspector driven the way a researcher drives it: a real X server (Xvfb), real mouse and keyboard
# events (xdotool), a slow VLM on 127.0.0.1. It opens a scene through File > Open, types a query, runs
# it, cancels mid-run (Esc from outside the query field, the Cancel button, and Esc during Compare),
# runs one query to its end, switches every workspace, opens a results folder whose scenes only its
# config.json names, steps with J / K, tags a case twice, writes a note and exports the tags as CSV,
# then quits. What the app did is read from its --state-file; screenshots must not be blank.
# Widgets are found through the rectangles the app writes into the state file ("items"), not pixels.
#
#   real_input_test.sh SEEGROUND SLOW_VLM_SERVER SOURCE_DIR WORK_DIR
# Exit 0 pass, 1 fail, 77 skipped (no Xvfb / xdotool / jq / ImageMagick: scripts/install-deps.sh).
set -uo pipefail
exe=$1 server_exe=$2 src=$3 work=$4

# shellcheck source=tests/gui_input/harness.sh
source "$(dirname "$0")/harness.sh"

make_results
start_xvfb 1600x1000

"$server_exe" --latency-ms 4000 --log "$requests" --port-file "$work/port" > /dev/null 2>&1 &
pids+=($!)
for _ in $(seq 50); do [ -s "$work/port" ] && break; sleep 0.1; done
port=$(cat "$work/port") || fail "the slow VLM server did not start"

step="fresh start"
# Under make test-asan: ASan's checks stay on, its leak report off (Mesa's GLX driver leaks at exit; see
# tests/test_gui_smoke.cpp).
ASAN_OPTIONS="${ASAN_OPTIONS:-}:detect_leaks=0" HOME=$work/home XDG_CONFIG_HOME=$work/home/.config "$exe" gui --size 1600x1000 --state-file "$state" \
  --out "$work/out" --agent vlm --vlm-url "http://127.0.0.1:$port/v1" --model slow-model --no-cache \
  > "$gui_log" 2>&1 &
gui_pid=$!
pids+=("$gui_pid")
wait_for '.scene.name != "" and .scene.loading == false' 20
find_window
wait_for '.workspace == "Inspect"'
windows_are '["Scene", "Query", "3D view", "Grounding view", "Transcript"]'
screenshot 01-fresh-start

step="File > Open a scene"
click menu.file
click menu.file.open_scene
wait_for '.windows | index("Open") != null'
click browser.path # a click selects the whole path: what is typed replaces it
type_text "$src/data/scenes"
key Return
click browser.entry.synth_kitchen_01 # a click picks it (a double-click opens it too, unless the two
click browser.open                   # presses land in one slow frame, as under ASan)
wait_for '.scene.name == "synth_kitchen_01" and .scene.loading == false and (.windows | index("Open")) == null' 20
screenshot 02-opened-kitchen

step="type a query and run it"
click query.text
type_text "the fridge next to the sink"
key Return
wait_for '.job != null and .job.kind == "run"'
for _ in $(seq 50); do [ "$(request_count)" -ge 1 ] && break; sleep 0.1; done
[ "$(request_count)" -eq 1 ] || fail "the parse request did not reach the server"

step="Esc with the focus outside the query field"
click_inside Transcript
wait_for '.typing == false'
key Escape
wait_for '.job == null and .cancelled_jobs == 1'
sleep 5 # past the in-flight request's answer: a choose request would have been sent by now
alive
[ "$(request_count)" -eq 1 ] || fail "the cancelled job sent another request ($(request_count) in all)"
check '.trace == null and .retired_jobs == 0'

step="the Cancel button"
click query.run
wait_for '.job != null'
for _ in $(seq 50); do [ "$(request_count)" -ge 2 ] && break; sleep 0.1; done
click query.cancel
wait_for '.job == null and .cancelled_jobs == 2'
sleep 0.5
alive

step="Compare, cancelled mid-run"
click query.compare
wait_for '.workspace == "Compare" and .job != null and .job.kind == "compare"'
windows_are '["Query", "Scene", "Compare", "3D view", "Transcript"]'
for _ in $(seq 50); do [ "$(request_count)" -ge 3 ] && break; sleep 0.1; done
key Escape
wait_for '.job == null and .cancelled_jobs == 3'
cancelled_at=$SECONDS
screenshot 03-compare-cancelled

step="every workspace, complete"
key ctrl+3
wait_for '.workspace == "Results"'
sleep 0.3
windows_are '["Results", "Grounding view", "3D view", "Query", "Transcript"]'
key ctrl+2
wait_for '.workspace == "Compare"'
sleep 0.3
windows_are '["Query", "Scene", "Compare", "3D view", "Transcript"]'
key ctrl+1
wait_for '.workspace == "Inspect"'
sleep 0.3
windows_are '["Scene", "Query", "3D view", "Grounding view", "Transcript"]'

step="one VLM run to its end"
while [ $((SECONDS - cancelled_at)) -lt 6 ]; do sleep 0.2; done # past the Compare's request in flight
alive
[ "$(request_count)" -eq 3 ] || fail "the cancelled Compare sent another request ($(request_count) in all)"
before=$(request_count)
click query.run
wait_for '.job == null and .trace != null' 30
check '.trace.exchanges == 2 and (.trace.agent | startswith("vlm"))'
[ $(($(request_count) - before)) -eq 2 ] || fail "a run sent $(($(request_count) - before)) requests, expected parse + choose"
screenshot 04-vlm-run

step="a changed setting marks the result out of date; auto re-run"
click query.ceiling_cut
wait_for '.stale == ["ceiling_cut"]'
screenshot 05-stale-banner
before=$(request_count)
click query.auto_rerun
wait_for '.auto_rerun == true and .job != null'
wait_for '.job == null and .stale == [] and .trace != null' 30
[ $(($(request_count) - before)) -eq 2 ] || fail "auto re-run sent $(($(request_count) - before)) requests, expected 2"

step="open a results folder"
click query.agent
click query.agent.replay
wait_for '.query.agent == "replay" and .job == null' 20 # auto re-run replays it at once
key ctrl+shift+o
wait_for '.windows | index("Open") != null'
click browser.path
type_text "$work/eval"
key Return
wait_for ".workspace == \"Results\" and .results.rows == $rows and (.windows | index(\"Open\")) == null"
windows_are '["Results", "Grounding view", "3D view", "Query", "Transcript"]'

step="step with J / K"
wait_for '.typing == false'
key j
wait_for ".results.current == 0 and .scene.name == \"$room\" and .scene.loading == false and .job == null and .trace != null" 20
check '.trace.agent == "replay"'
key j
wait_for '.results.current == 1 and .job == null'
key k
wait_for '.results.current == 0 and .job == null'
case_id=$(jq -r .results.case_id "$state")

step="tag, note, export"
key 1 5
wait_for '.results.tags == ["Rel", "Attr"]'
click results.note
type_text "the red and white stripes decide it"
key Return
wait_for '.results.note == "the red and white stripes decide it"'
click results.export_tags
wait_for '.results.tags_csv != ""'
csv=$(jq -r .results.tags_csv "$state")
head -1 "$csv" | grep -q '^id,scene_id,utterance,target_id,predicted_id,correct,tags,note$' || fail "CSV header: $(head -1 "$csv")"
grep -q "^$case_id,$room,.*,Rel;Attr,the red and white stripes decide it$" "$csv" || fail "CSV row of $case_id: $(cat "$csv")"
jq -e ".cases[\"$case_id\"].tags == [\"Rel\", \"Attr\"]" "$work/eval/results.jsonl.tags.json" > /dev/null ||
  fail "the tags file does not hold both tags"
screenshot 06-results-tagged

step="quit"
key ctrl+q
for _ in $(seq 100); do kill -0 "$gui_pid" 2> /dev/null || break; sleep 0.1; done
wait "$gui_pid"
rc=$?
gui_pid=
[ $rc -eq 0 ] || fail "the inspector exited with status $rc"
echo "PASS: real-input GUI test ($(request_count) VLM requests, 3 cancels, screenshots in $work/shots)"
