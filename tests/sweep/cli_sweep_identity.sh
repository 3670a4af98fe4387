#!/usr/bin/env bash
# The `viabot sweep` program end to end: byte-identical runs.csv and
# summary.json for 1 thread, 2 threads, 4 shards merged, a sweep resumed
# after an interruption and, when the build has MPI and mpirun exists,
# mpirun -np 1, 2 and 4.
#
# Usage: cli_sweep_identity.sh VIABOT SCENARIOS_DIR WORK_DIR MODE
#   MODE  local   threads, shards, resume, replay
#         mpi     mpirun ranks (exit 77 = skipped when there is no mpirun or no MPI path)
set -euo pipefail
viabot="$1" scenarios="$2" work="$3" mode="$4"
rm -rf "$work"
mkdir -p "$work"
cat >"$work/sweep.yaml" <<YAML
scenario: $scenarios/paper/fig4_elliptic.yaml
runs: 16
base_seed: 31
fixed:
  duration: 2
parameters:
  robots[0].start[0]: {uniform: [-0.8, 0.8]}
  robots[0].start[1]: {uniform: [-0.8, 0.8]}
  robots[0].start[2]: {uniform: [-3, 3]}
YAML

same() {  # same DIR_A DIR_B: runs.csv and summary.json byte for byte
  cmp "$1/runs.csv" "$2/runs.csv"
  cmp "$1/summary.json" "$2/summary.json"
}

"$viabot" sweep "$work/sweep.yaml" --out "$work/ref" -q

if [[ "$mode" == local ]]; then
  "$viabot" sweep "$work/sweep.yaml" --out "$work/t2" --threads 2 -q
  same "$work/ref" "$work/t2"
  for i in 0 1 2 3; do
    "$viabot" sweep "$work/sweep.yaml" --out "$work/shard$i" --shard-index "$i" --shard-count 4 -q
  done
  out="$("$viabot" sweep merge "$work"/shard{0,1,2,3} --out "$work/merged" -q)"
  [[ -z "$out" ]] || { echo "sweep merge -q printed: $out" >&2; exit 1; }
  same "$work/ref" "$work/merged"
  # Interrupted after 6 runs, resumed: 10 more runs, the same bytes.
  "$viabot" sweep "$work/sweep.yaml" --out "$work/resume" --max-new-runs 6 -q
  [[ ! -e "$work/resume/summary.json" ]]
  out="$("$viabot" sweep "$work/sweep.yaml" --out "$work/resume" --threads 2)"
  [[ "$out" == *"16 of 16 runs done (6 reused, 10 run now)"* ]] || { echo "unexpected: $out" >&2; exit 1; }
  same "$work/ref" "$work/resume"
  out="$("$viabot" sweep replay "$work/ref" --run 3 --out "$work/replay")"
  [[ "$out" == "viabot: replayed run 3 ("*") -> $work/replay" ]] || { echo "unexpected: $out" >&2; exit 1; }
  [[ -s "$work/replay/trajectory.csv" && -s "$work/replay/plot.png" && -s "$work/replay/summary.json" ]]
  # Invalid input is exit status 2.
  status=0
  "$viabot" sweep "$work/sweep.yaml" --out "$work/bad" --shard-index 5 --shard-count 2 -q 2>/dev/null || status=$?
  [[ $status == 2 ]] || { echo "bad shard: exit $status, expected 2" >&2; exit 1; }
  # A scenario that no run can load (an unknown behavior, on a line that no
  # value of the sweep replaces) is refused at its own line, before any
  # folder is made: exit 2, not a sweep of failed runs.
  sed 's/behavior: elliptic$/behavior: eliptic/' "$scenarios/paper/fig4_elliptic.yaml" >"$work/misspelt.yaml"
  line="$(grep -n 'behavior: eliptic' "$work/misspelt.yaml" | cut -d: -f1)"
  sed "s|^scenario: .*|scenario: misspelt.yaml|" "$work/sweep.yaml" >"$work/misspelt_sweep.yaml"
  status=0
  err="$("$viabot" sweep "$work/misspelt_sweep.yaml" --out "$work/misspelt" -q 2>&1)" || status=$?
  [[ $status == 2 ]] || { echo "misspelt scenario: exit $status, expected 2 ($err)" >&2; exit 1; }
  [[ "$err" == *"misspelt.yaml:$line:"*"every run would fail"* ]] || { echo "unexpected: $err" >&2; exit 1; }
  [[ ! -e "$work/misspelt" ]] || { echo "misspelt scenario: the folder was made" >&2; exit 1; }
  echo "local: threads, shards merged, resume and replay agree"
  exit 0
fi

command -v mpirun >/dev/null 2>&1 || { echo "mpirun not found: skipped"; exit 77; }
if ! "$viabot" sweep --help | grep -q "This build has MPI: yes"; then echo "no MPI in this build: skipped"; exit 77; fi
for np in 1 2 4; do
  mpirun --oversubscribe --allow-run-as-root --mca mpi_yield_when_idle 1 -np "$np" \
    "$viabot" sweep "$work/sweep.yaml" --out "$work/np$np" -q
  same "$work/ref" "$work/np$np"
done
# Resume under MPI: 5 runs, then the rest over 2 ranks.
mpirun --oversubscribe --allow-run-as-root -np 2 "$viabot" sweep "$work/sweep.yaml" --out "$work/mpires" --max-new-runs 5 -q
out="$(mpirun --oversubscribe --allow-run-as-root -np 2 "$viabot" sweep "$work/sweep.yaml" --out "$work/mpires")"
[[ "$out" == *"(5 reused, 11 run now)"* ]] || { echo "unexpected: $out" >&2; exit 1; }
same "$work/ref" "$work/mpires"
echo "mpi: -np 1, 2, 4 and a resumed run agree with the single process"
