#!/usr/bin/env bash
# Builds the libFuzzer targets (fuzz/) with clang, ASan and UBSan, and runs
# each for a bounded time, starting from a seed corpus made of the ready
# scenarios (scenarios/**.yaml, tests/data/good/*.yaml) for the loader and of
# fixed byte strings for the numeric targets.
#
# Usage: scripts/fuzz.sh [SECONDS_PER_TARGET] [TARGET...]
#   SECONDS_PER_TARGET   default 60
#   TARGET               fuzz_scenario_loader fuzz_polytope fuzz_automaton_step
#                        fuzz_output_numbers (default: all)
# Environment:
#   VIABOT_FUZZ_BUILD_DIR  build directory (default: build-fuzz/ in the source tree)
#   VIABOT_FUZZ_CORPUS     where the growing corpora live (default: BUILD/corpus/TARGET)
#   VIABOT_FUZZ_RUNS       stop each target after this many executions, or
#                          at SECONDS_PER_TARGET, whichever comes first: the
#                          same amount of exploration on a fast machine as on
#                          a slow one
#   VIABOT_FUZZ_SEED       libFuzzer's -seed (default 1: runs from a fresh
#                          corpus start with the same inputs, though they
#                          drift apart after some hundreds, as libFuzzer is
#                          not exactly reproducible; 0 = random, for long runs
#                          that should explore anew)
#   VIABOT_JOBS            parallel build jobs (default: nproc)
# Output: per target one line "fuzz: TARGET: N executions in S s, corpus C, no finding"
# (the executions are libFuzzer's own count). A finding prints libFuzzer's
# report and the crash input's path (BUILD/findings/TARGET/) and fails.
# Exit status: 0 when every target ran without a finding.
set -euo pipefail

root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="${VIABOT_FUZZ_BUILD_DIR:-$root/build-fuzz}"
jobs="${VIABOT_JOBS:-$(nproc)}"
seconds="${1:-60}"
shift || true
all_targets=(fuzz_scenario_loader fuzz_polytope fuzz_automaton_step fuzz_output_numbers)
targets=("$@")
((${#targets[@]})) || targets=("${all_targets[@]}")
[[ "$seconds" =~ ^[0-9]+$ ]] || { echo "fuzz.sh: SECONDS_PER_TARGET must be a whole number (got '$seconds')" >&2; exit 2; }
[[ "${VIABOT_FUZZ_RUNS:-1}" =~ ^[1-9][0-9]*$ ]] || { echo "fuzz.sh: VIABOT_FUZZ_RUNS must be a whole number > 0 (got '$VIABOT_FUZZ_RUNS')" >&2; exit 2; }
for t in "${targets[@]}"; do
  [[ " ${all_targets[*]} " == *" $t "* ]] || { echo "fuzz.sh: unknown target '$t' (allowed: ${all_targets[*]})" >&2; exit 2; }
done

mkdir -p "$build"
# A tree already configured for fuzzing (scripts/test.sh's sanitizer tree) is
# reused as it is; otherwise a minimal one is configured here.
if grep -q '^VIABOT_FUZZ:BOOL=ON$' "$build/CMakeCache.txt" 2>/dev/null &&
   grep -q '^VIABOT_SANITIZE:BOOL=ON$' "$build/CMakeCache.txt"; then
  echo "== fuzz: build $build (configured already)"
else
  echo "== fuzz: configure and build $build"
  if ! CC=clang CXX=clang++ cmake -S "$root" -B "$build" -DCMAKE_BUILD_TYPE=RelWithDebInfo \
        -DVIABOT_FUZZ=ON -DVIABOT_SANITIZE=ON -DVIABOT_BUILD_TESTS=OFF -DVIABOT_BUILD_BENCH=OFF \
        -DVIABOT_BUILD_EXAMPLES=OFF -DVIABOT_BUILD_PYTHON=OFF >"$build/configure.log" 2>&1; then
    cat "$build/configure.log" >&2
    echo "fuzz.sh: configure failed" >&2
    exit 1
  fi
fi
if ! cmake --build "$build" -j "$jobs" --target "${targets[@]}" >"$build/fuzz-build.log" 2>&1; then
  grep -E -A3 'error:|undefined reference' "$build/fuzz-build.log" >&2 || tail -n 40 "$build/fuzz-build.log" >&2
  echo "fuzz.sh: build failed (full log: $build/fuzz-build.log)" >&2
  exit 1
fi

# seed_corpus TARGET DIR: the seeds, copied into DIR (kept across runs, so a
# longer run goes on from what earlier ones found).
seed_corpus() {
  local target="$1" dir="$2"
  mkdir -p "$dir"
  case "$target" in
    fuzz_scenario_loader)
      local f
      while IFS= read -r -d '' f; do
        cp -f "$f" "$dir/seed_$(echo "$f" | sed "s|^$root/||; s|/|_|g")"
      done < <(find "$root/scenarios" "$root/tests/data/good" -name '*.yaml' -print0)
      ;;
    *)
      # Numeric targets: a few structured byte strings (every choice byte,
      # small and large numbers); the fuzzer grows the rest.
      local i
      for i in 0 1 2 3 4 5 8 16 32 48 63; do
        python3 -c "
import struct, sys
vals = [1.0, 0.5, 2.0, -1.0, 3.0, 10.0, 0.1, 0.0, 1e-3, 5.0, -2.0, 4.0, 1.5, 0.25, 7.0, -3.0, 0.75, 2.5]
sys.stdout.buffer.write(bytes([$i, 3, 2, 1]) + b''.join(struct.pack('<d', v) for v in vals))
" >"$dir/seed_values_$i"
      done
      ;;
  esac
}

status=0
for target in "${targets[@]}"; do
  corpus="${VIABOT_FUZZ_CORPUS:-$build/corpus}/$target"
  findings="$build/findings/$target"
  mkdir -p "$findings"
  seed_corpus "$target" "$corpus"
  log="$build/$target.log"
  limit=(-max_total_time="$seconds" -seed="${VIABOT_FUZZ_SEED:-1}")
  [[ -n "${VIABOT_FUZZ_RUNS:-}" ]] && limit+=(-runs="$VIABOT_FUZZ_RUNS")
  # One slow input (a hang) is a finding too: -timeout per execution.
  # -rss_limit_mb: the limits promise no runaway memory.
  rc=0
  ASAN_OPTIONS=detect_leaks=1:abort_on_error=1 UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 \
    "$build/fuzz/$target" "${limit[@]}" -timeout=10 -rss_limit_mb=2048 -max_len=16384 \
      -print_final_stats=1 -artifact_prefix="$findings/" "$corpus" >"$log" 2>&1 || rc=$?
  execs="$(sed -n 's/^stat::number_of_executed_units: *//p' "$log" | tail -n1)"
  secs="$(grep -o 'Done [0-9]* runs in [0-9]* second' "$log" | tail -n1 | awk '{print $5}')"
  size="$(find "$corpus" -type f | wc -l)"
  if ((rc != 0)); then
    grep -v -E '^#[0-9]+' "$log" | tail -n 60 >&2
    echo "fuzz: $target: FINDING after ${execs:-?} executions (log: $log, inputs: $findings/)" >&2
    status=1
  else
    echo "fuzz: $target: ${execs:-?} executions in ${secs:-$seconds} s, corpus $size, no finding"
  fi
done
exit "$status"
