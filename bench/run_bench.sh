#!/usr/bin/env bash
# Runs the render benchmarks (5 repetitions each) and prints the [perf] table as Markdown:
# target, median, min-max over the repetitions, pass/fail. `make bench` calls this; paste a run into
# bench/RESULTS.md. Usage: bench/run_bench.sh [path/to/seeground_bench] [extra benchmark flags...]
set -euo pipefail

bench="${1:-build/seeground_bench}"
shift || true
if [ ! -x "$bench" ]; then
  echo "run_bench.sh: $bench not found; build first (make build)" >&2
  exit 2
fi

# Targets in ms, from issue [perf]: 1000x1000 colour + depth, 3 px splats, this machine.
target_of() {
  case "$1" in
    points/*/40000) echo 3 ;;
    points/*/200000) echo 8 ;;
    points/*/1000000) echo 30 ;;
    mesh_scannet/*) echo 30 ;;
    *) echo "" ;;
  esac
}

model=$(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2- | sed 's/^ *//')
echo "Machine: $(nproc) cores, ${model:-unknown CPU}, $(date -u '+%Y-%m-%d %H:%M UTC'), load average $(cut -d' ' -f1-3 /proc/loadavg) before the run"
echo

out=$("$bench" --benchmark_repetitions=5 --benchmark_report_aggregates_only=true "$@" 2>/dev/null)

echo "| benchmark | target | median | min - max | result |"
echo "|---|---:|---:|---:|:---:|"
# Aggregate lines look like "points/cpu/40000/real_time_median  1.23 ms  0.61 ms  5 ..."; collect
# median, min and max per benchmark, then print in the order the benchmarks ran.
echo "$out" | awk '
  $1 ~ /_(median|min|max)$/ && $3 == "ms" {
    name = $1; stat = name; sub(/.*_/, "", stat); sub(/\/real_time_[a-z]+$/, "", name); sub(/_[a-z]+$/, "", name)
    if (!(name in seen)) { seen[name] = 1; order[++n] = name }
    value[name, stat] = $2
  }
  END { for (i = 1; i <= n; ++i) print order[i], value[order[i], "median"], value[order[i], "min"], value[order[i], "max"] }
' | while read -r name median min max; do
  target=$(target_of "$name")
  if [ -z "$target" ]; then
    echo "| $name | - | $median ms | $min - $max ms | - |"
  else
    result=$(awk -v m="$median" -v t="$target" 'BEGIN { print (m <= t) ? "pass" : "FAIL" }')
    echo "| $name | $target ms | $median ms | $min - $max ms | $result |"
  fi
done
