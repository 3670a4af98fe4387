#!/usr/bin/env bash
# Sweep throughput: runs per second of `viabot sweep` on randomized Fig. 4
# runs (scenarios/sweeps/fig4_random_start.yaml: random start pose and
# v_max, duration 10 s = 1000 steps), with 1 and 2 threads, and the
# speed-up; optionally with mpirun -np 2.
#
# Usage: scripts/sweep_throughput.sh [RUNS] [BUILD_DIR]
#   RUNS       runs per measurement (default 10000, the sweep file's count)
#   BUILD_DIR  a Release build with bin/viabot (default build/)
# Output: one line per configuration, "threads=T runs=N seconds=S runs/s=R",
# then the speed-up. The outputs of the configurations are compared byte for
# byte as a side check. Not a test: timings depend on the machine and its load.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
runs="${1:-10000}"
build="${2:-$root/build}"
viabot="$build/bin/viabot"
[[ -x "$viabot" ]] || { echo "sweep_throughput.sh: no $viabot (build it first)" >&2; exit 2; }
work="$(mktemp -d -t viabot-sweep-bench.XXXXXX)"
trap 'rm -rf "$work"' EXIT
sed -e "s|^scenario: .*|scenario: $root/scenarios/paper/fig4_elliptic.yaml|" -e "s|^runs: .*|runs: $runs|" \
  "$root/scenarios/sweeps/fig4_random_start.yaml" >"$work/sweep.yaml"

cpu_log="$work/cpu"
measure() {  # measure NAME COMMAND...: prints wall seconds; appends "NAME user+sys" to $cpu_log
  local name="$1"
  shift
  local t0 t1 TIMEFORMAT='%U %S'
  t0="$(date +%s.%N)"
  { time "$@" >/dev/null; } 2>"$work/time.$name"
  t1="$(date +%s.%N)"
  awk -v n="$name" '{ printf "%s %.3f\n", n, $1 + $2 }' "$work/time.$name" >>"$cpu_log"
  awk -v a="$t0" -v b="$t1" 'BEGIN { printf "%.3f", b - a }'
}

div() { awk -v a="$1" -v b="$2" 'BEGIN { printf "%.6f", a / b }'; }

declare -A secs
for threads in 1 2; do
  secs[$threads]="$(measure "t$threads" "$viabot" sweep "$work/sweep.yaml" --out "$work/t$threads" --threads "$threads" -q)"
  printf 'threads=%d runs=%d seconds=%.2f runs/s=%.1f\n' "$threads" "$runs" "${secs[$threads]}" \
    "$(div "$runs" "${secs[$threads]}")"
done
awk '{ printf "%s: CPU (user+sys) %.2f s\n", $1, $2 }' "$cpu_log"
echo "load average: $(cut -d' ' -f1-3 /proc/loadavg) (a loaded machine lowers the wall-clock speed-up)"
printf 'speed-up 1 -> 2 threads: %.2fx\n' "$(div "${secs[1]}" "${secs[2]}")"
cmp "$work/t1/runs.csv" "$work/t2/runs.csv" && cmp "$work/t1/summary.json" "$work/t2/summary.json" \
  && echo "outputs byte-identical"
if command -v mpirun >/dev/null 2>&1 && "$viabot" sweep --help | grep -q "This build has MPI: yes"; then
  s="$(measure mpi mpirun --allow-run-as-root --oversubscribe -np 2 "$viabot" sweep "$work/sweep.yaml" --out "$work/mpi2" -q)"
  printf 'mpirun -np 2 runs=%d seconds=%.2f runs/s=%.1f\n' "$runs" "$s" "$(div "$runs" "$s")"
  cmp "$work/t1/runs.csv" "$work/mpi2/runs.csv" && cmp "$work/t1/summary.json" "$work/mpi2/summary.json" \
    && echo "mpi outputs byte-identical"
fi
