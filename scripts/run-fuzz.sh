#!/usr/bin/env bash
# Builds the libFuzzer targets in their own folder and runs each for FUZZ_SECONDS (default 60), one after
# the other. Usage: scripts/run-fuzz.sh [target...]   (default: all of them)
# Working corpora grow under $FUZZ_BUILD/corpus/<target> and are kept between runs; the seeds come from
# fuzz/corpus/ (written for this project) and the shipped scenes in data/scenes. Crashes, leaks and hangs
# land in $FUZZ_BUILD/findings/ and make the script fail.
set -euo pipefail
cd "$(dirname "$0")/.."

SECONDS_PER_TARGET=${FUZZ_SECONDS:-60}
BUILD=${FUZZ_BUILD:-build-fuzz}
JOBS=${JOBS:-2}
# Seconds one input may take before it counts as a hang. Generous: on a loaded machine at nice 19 a
# run of a few milliseconds was once reported at 10 s (it reran in 1 ms), and a real hang takes forever.
TIMEOUT=${FUZZ_TIMEOUT:-30}
all_targets=(fuzz_ply fuzz_olt fuzz_queries fuzz_scanrefer fuzz_nr3d fuzz_answer_parse fuzz_lenient_json
             fuzz_view_options fuzz_json_entry fuzz_release_room_log fuzz_release_pred fuzz_results_resume
             fuzz_settings_table)
targets=("$@")
[ ${#targets[@]} -eq 0 ] && targets=("${all_targets[@]}")

if [ ! -f "$BUILD/CMakeCache.txt" ]; then
  CC=clang CXX=clang++ cmake -S . -B "$BUILD" -DSG_FUZZ=ON -DCMAKE_BUILD_TYPE=RelWithDebInfo >/dev/null
fi
cmake --build "$BUILD" -j"$JOBS" --target "${targets[@]}"

# Seeds per target: a folder of fuzz/corpus plus matching real files, and the dictionary to use.
seed() {
  local target=$1 corpus=$2
  case "$target" in
    fuzz_ply)
      cp fuzz/corpus/ply/* "$corpus/"
      # The first 16 KiB of a shipped scan: a real header and records, cut short (the reader must say so).
      for f in data/scenes/*/points.ply; do head -c 16384 "$f" >"$corpus/$(basename "$(dirname "$f")").ply"; done
      ;;
    fuzz_olt)
      cp fuzz/corpus/olt/* "$corpus/"
      for f in data/scenes/*/objects.json; do cp "$f" "$corpus/$(basename "$(dirname "$f")").json"; done
      ;;
    fuzz_queries)
      cp fuzz/corpus/queries/* "$corpus/"
      for f in data/scenes/*/queries.jsonl; do cp "$f" "$corpus/$(basename "$(dirname "$f")").jsonl"; done
      ;;
    fuzz_scanrefer | fuzz_nr3d) cp fuzz/corpus/"${target#fuzz_}"/* "$corpus/" ;;
    fuzz_answer_parse)
      # The first byte picks the reader (odd: Target/Anchor, even: Predicted ID); seed both.
      for f in fuzz/corpus/answers/*; do
        { printf '\001'; cat "$f"; } >"$corpus/ta_$(basename "$f")"
        { printf '\002'; cat "$f"; } >"$corpus/id_$(basename "$f")"
      done
      ;;
    fuzz_lenient_json) cp fuzz/corpus/json/* "$corpus/" ;;
    fuzz_view_options) cp fuzz/corpus/view/* "$corpus/" ;;
    fuzz_json_entry) cp fuzz/corpus/json/* fuzz/corpus/olt/* "$corpus/" ;;
    fuzz_release_room_log) cp fuzz/corpus/room_log/* "$corpus/" ;;
    fuzz_release_pred) cp fuzz/corpus/release_pred/* "$corpus/" ;;
    fuzz_results_resume) cp fuzz/corpus/results/* "$corpus/" ;;
    fuzz_settings_table) cp fuzz/corpus/settings/* "$corpus/" ;;
  esac
}
dict_for() {
  case "$1" in
    fuzz_ply) echo fuzz/ply.dict ;;
    fuzz_nr3d) echo fuzz/csv.dict ;;
    fuzz_view_options | fuzz_settings_table) echo fuzz/view.dict ;;
    fuzz_release_room_log) echo fuzz/room_log.dict ;;
    *) echo fuzz/json.dict ;;
  esac
}

mkdir -p "$BUILD/findings" "$BUILD/logs"
failed=()
for t in "${targets[@]}"; do
  corpus="$BUILD/corpus/$t"
  mkdir -p "$corpus"
  seed "$t" "$corpus"
  echo "== $t: ${SECONDS_PER_TARGET}s (log: $BUILD/logs/$t.log)"
  if ! "./$BUILD/fuzz/$t" "$corpus" -max_total_time="$SECONDS_PER_TARGET" -timeout="$TIMEOUT" -rss_limit_mb=2048 \
      -dict="$(dict_for "$t")" -print_final_stats=1 -artifact_prefix="$BUILD/findings/$t-" \
      >"$BUILD/logs/$t.log" 2>&1; then
    failed+=("$t")
    grep -E "ERROR|SUMMARY|runtime error" "$BUILD/logs/$t.log" | head -5 || true
  fi
  # The last status line carries the coverage (cov/ft) and the rate.
  grep -E "^#[0-9]+" "$BUILD/logs/$t.log" | tail -1 || true
  grep -E "stat::number_of_executed_units|stat::average_exec_per_sec" "$BUILD/logs/$t.log" || true
done

if [ ${#failed[@]} -gt 0 ]; then
  echo "fuzz: findings in ${failed[*]} (inputs in $BUILD/findings/)" >&2
  exit 1
fi
echo "fuzz: no findings in ${targets[*]}"
