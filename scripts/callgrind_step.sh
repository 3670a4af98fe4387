#!/usr/bin/env bash
# Instructions per iteration of viabot's benchmarks, counted by callgrind:
# stable where wall-clock timings are not (a noisy or shared machine).
#
# Usage: scripts/callgrind_step.sh [FILTER] [N]
#   FILTER  a --benchmark_filter regex (default: all benchmarks)
#   N       iterations of the measured run (default 2048; benchmarks that cycle
#           through K inputs give exact per-iteration counts when 3N/4 is a
#           multiple of K: the geometry benchmarks cycle through 64). A
#           benchmark that reports a counter "cycle" = K (bench_step.cpp) is
#           run with K·ceil(N/(4K)) and four times as many iterations, whole
#           cycles both.
# Environment: VIABOT_BUILD_DIR (default build/), where viabot_bench is built
#   (the script builds it there in Release if it is missing).
#
# Each benchmark that FILTER matches is run twice under
# `valgrind --tool=callgrind`, with N/4 and N iterations (fixed through
# VIABOT_BENCH_ITERATIONS; see bench/bench_support.hpp). Program start-up,
# benchmark set-up and reporting are the same in both runs, so
#   (Ir(N) − Ir(N/4)) / (N − N/4)
# is the instruction count of one iteration alone.
set -euo pipefail

root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="${VIABOT_BUILD_DIR:-$root/build}"
filter="${1:-.}"
n="${2:-2048}"
if ! [[ "$n" =~ ^[0-9]+$ ]] || ((n < 8)); then
  echo "callgrind_step.sh: N='$n' must be an integer >= 8" >&2
  exit 2
fi
base=$((n / 4))
command -v valgrind >/dev/null || { echo "callgrind_step.sh: valgrind is missing: run scripts/bootstrap.sh" >&2; exit 1; }

bench="$build/bench/viabot_bench"
if [[ ! -x "$bench" ]]; then
  cmake -S "$root" -B "$build" -DCMAKE_BUILD_TYPE=Release >/dev/null
  cmake --build "$build" --target viabot_bench -j "$(nproc)" >/dev/null
fi

mapfile -t names < <("$bench" --benchmark_list_tests=true --benchmark_filter="$filter")
if ((${#names[@]} == 0)); then
  echo "callgrind_step.sh: no benchmark matches '$filter'" >&2
  exit 1
fi

work="$(mktemp -d -t viabot-callgrind.XXXXXX)"
trap 'rm -rf "$work"' EXIT

# total_ir NAME ITERATIONS: callgrind's total instruction count of one run.
total_ir() {
  local name="$1" iterations="$2" out="$work/callgrind.out"
  rm -f "$out"
  # Anchored and escaped, so that BM_X/15 does not also run BM_X/150; a
  # fixed iteration count appends "/iterations:N" to the name.
  local regex
  regex="^$(printf '%s' "$name" | sed 's/[][\.*^$(){}?+|]/\\&/g')(/iterations:[0-9]+)?\$"
  VIABOT_BENCH_ITERATIONS="$iterations" valgrind --tool=callgrind --callgrind-out-file="$out" \
    "$bench" --benchmark_filter="$regex" >"$work/run.log" 2>&1 || {
    cat "$work/run.log" >&2
    echo "callgrind_step.sh: the run of $name failed" >&2
    exit 1
  }
  if ! grep -q "/iterations:$iterations " "$work/run.log"; then
    echo "callgrind_step.sh: $name did not run a fixed $iterations iterations;" \
         "register it with VIABOT_BENCHMARK (bench/bench_support.hpp)" >&2
    exit 1
  fi
  # The totals line of the profile is "summary: <Ir>" (or "totals:").
  awk '/^(summary|totals):/ {print $2; exit}' "$out"
}

# cycle_of NAME: the benchmark's "cycle" counter (the number of inputs it
# cycles through), or 0. With it, both runs cover whole cycles of inputs:
# base = K·ceil(N/(4K)) and 4·base iterations, so the difference is exact.
cycle_of() {
  local name="$1" regex
  regex="^$(printf '%s' "$name" | sed 's/[][\.*^$(){}?+|]/\\&/g')(/iterations:[0-9]+)?\$"
  VIABOT_BENCH_ITERATIONS=1 "$bench" --benchmark_filter="$regex" 2>/dev/null |
    sed -n 's/.*cycle=\([0-9.]*\)\(k\?\).*/\1 \2/p' | head -1 |
    awk '{ v = $1; if ($2 == "k") v *= 1000; printf "%d\n", v + 0.5 }'
}

printf '%-48s %10s %14s\n' "benchmark" "runs" "Ir/iteration"
for name in "${names[@]}"; do
  k="$(cycle_of "$name")"
  b="$base"; top="$n"
  if [[ -n "$k" ]] && ((k > 0)); then
    b=$(( (n / 4 + k - 1) / k * k )); top=$((4 * b))
  fi
  low="$(total_ir "$name" "$b")"
  high="$(total_ir "$name" "$top")"
  awk -v name="$name" -v lo="$low" -v hi="$high" -v d="$((top - b))" -v runs="$b/$top" \
    'BEGIN { printf "%-48s %10s %14.1f\n", name, runs, (hi - lo) / d }'
done
