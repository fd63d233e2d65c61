# Shared by the real-input GUI tests (sourced): a work folder, the helpers that drive the inspector with
# xdotool and read its --state-file, a results folder to browse, and an Xvfb display.
# The sourcing script sets exe, src and work first; it may set server_exe too.
# Exit 77 (skipped) where Xvfb, xdotool, jq or ImageMagick is missing (scripts/install-deps.sh).
for tool in Xvfb xdotool jq import convert; do
  if ! command -v "$tool" > /dev/null 2>&1; then
    echo "SKIPPED: $tool is not installed (scripts/install-deps.sh installs it)"
    exit 77
  fi
done

rm -rf "$work"
mkdir -p "$work/home/.config" "$work/shots" "$work/inputs/scenes" "$work/inputs/olt"
state=$work/state.json
requests=$work/requests.txt
gui_log=$work/gui.log
pids=()
cleanup() {
  for ((i = ${#pids[@]} - 1; i >= 0; i--)); do kill "${pids[i]}" 2> /dev/null; done
  wait 2> /dev/null
}
trap cleanup EXIT

step=setup
gui_pid=
fail() {
  echo "FAIL at [$step]: $*"
  if [ -n "$gui_pid" ] && ! kill -0 "$gui_pid" 2> /dev/null; then
    wait "$gui_pid"
    echo "the inspector exited with status $?"
  fi
  echo "--- last state ($state):"
  jq -c 'del(.items)' "$state" 2> /dev/null | cut -c1-3000
  echo "--- inspector output:"
  tail -20 "$gui_log" 2> /dev/null
  echo "--- VLM requests:"
  cat "$requests" 2> /dev/null
  import -display "$DISPLAY" -window root "$work/shots/failure.png" 2> /dev/null && echo "(screen: $work/shots/failure.png)"
  exit 1
}
alive() {
  kill -0 "$gui_pid" 2> /dev/null && return 0
  wait "$gui_pid"
  local rc=$?
  fail "the inspector died (exit status $rc$([ $rc -eq 139 ] && echo ': SIGSEGV'))"
}
# wait_for JQ_CONDITION SECONDS: polls the state file until the condition holds.
wait_for() {
  local cond=$1 limit=${2:-20} t=0
  while :; do
    alive
    if [ -s "$state" ] && jq -e "$cond" "$state" > /dev/null 2>&1; then return 0; fi
    t=$((t + 1))
    if [ $t -gt $((limit * 10)) ]; then fail "timed out after ${limit}s waiting for: $cond"; fi
    sleep 0.1
  done
}
check() { jq -e "$1" "$state" > /dev/null 2>&1 || fail "expected: $1"; }
center() { # prints "x y" of a named item's centre, relative to the window, once it stopped moving
  wait_for ".items[\"$1\"] != null" 5
  local at before=
  while :; do # a window that just appeared may still be placing itself
    at=$(jq -r ".items[\"$1\"] | \"\(((.[0] + .[2]) / 2) | floor) \(((.[1] + .[3]) / 2) | floor)\"" "$state")
    [ "$at" = "$before" ] && break
    before=$at
    sleep 0.15
  done
  echo "$at"
}
click() {
  local xy
  xy=$(center "$1")
  # shellcheck disable=SC2086
  xdotool mousemove --window "$wid" $xy sleep 0.05 click 1
}
click_inside() { # a point well inside a window, away from its widgets (its lower middle)
  wait_for ".items[\"window.$1\"] != null" 5
  local xy
  xy=$(jq -r ".items[\"window.$1\"] | \"\(((.[0] + .[2]) / 2) | floor) \((.[3] - 12) | floor)\"" "$state")
  # shellcheck disable=SC2086
  xdotool mousemove --window "$wid" $xy sleep 0.05 click 1
}
key() { xdotool key --delay 40 "$@"; } # fast taps, as a quick typist makes them
type_text() { xdotool type --delay 25 "$1"; }
request_count() { [ -f "$requests" ] && wc -l < "$requests" || echo 0; }
windows_are() { # the exact set of panels drawn in the last frame, the file browser and help aside
  check "([.windows[] | select(. != \"Open\" and . != \"Help\")] | sort) == ($1 | sort)"
}
screenshot() {
  local f=$work/shots/$1.png
  sleep 0.4
  import -display "$DISPLAY" -window root "$f" || fail "cannot take screenshot $1"
  local sd colours
  sd=$(convert "$f" -colorspace Gray -format '%[fx:standard_deviation*255]' info:)
  colours=$(convert "$f" -format '%k' info:)
  echo "screenshot $1: luminance stddev $sd, $colours colours"
  awk -v sd="$sd" -v c="$colours" 'BEGIN { exit !(sd > 15 && c > 200) }' || fail "screenshot $1 looks blank"
}

# A results folder (work/eval) of a copy of a shipped scene under a name no fallback knows, so only the
# run's config.json leads to it; sets scene, room and rows.
make_results() {
  scene=synth_bedroom_01
  room=test_room_a
  cp -r "$src/data/scenes/$scene" "$work/inputs/scenes/$room"
  cp "$src/data/scenes/$scene/objects.json" "$work/inputs/olt/$room.json"
  sed "s/\"$scene\"/\"$room\"/g" "$src/data/scenes/$scene/queries.jsonl" | head -8 > "$work/inputs/queries.jsonl"
  "$exe" eval --queries "$work/inputs/queries.jsonl" --olt "$work/inputs/olt" --scenes "$work/inputs/scenes" \
    --out "$work/eval" > "$work/eval.txt" 2>&1 || { cat "$work/eval.txt"; fail "seeground eval failed"; }
  rows=$(grep -c . "$work/eval/results.jsonl")
}

# Starts Xvfb on a free display (WxH, default 1600x1000) and exports DISPLAY.
start_xvfb() {
  local size=${1:-1600x1000} display=
  for n in $(seq 91 130); do
    if [ ! -e "/tmp/.X$n-lock" ] && [ ! -e "/tmp/.X11-unix/X$n" ]; then display=:$n; break; fi
  done
  [ -n "$display" ] || fail "no free X display number"
  Xvfb "$display" -screen 0 "${size}x24" -nolisten tcp > "$work/xvfb.log" 2>&1 &
  pids+=($!)
  export DISPLAY=$display
  for _ in $(seq 50); do xdotool getmouselocation > /dev/null 2>&1 && break; sleep 0.1; done
}

# Waits for the inspector's window and focuses it; sets wid.
find_window() {
  wid=$(xdotool search --sync --name "SeeGround Inspector" | head -1)
  [ -n "$wid" ] || fail "no inspector window"
  xdotool windowfocus --sync "$wid" 2> /dev/null || true
}
