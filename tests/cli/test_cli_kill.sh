# A run killed midway (SIGKILL, then SIGTERM) leaves nothing that looks
# complete (issue 4 §5): no summary.json, no output under its final name,
# at most hidden temporaries; and the next run into the folder succeeds and
# removes those temporaries. While it runs, no other process may write its
# folder; its lock dies with it.
source "$(dirname "$0")/lib.sh"
long_scenario "$work/long.yaml"
long_scenario "$work/short.yaml" 1

for sig in KILL TERM; do
  out="$work/out_$sig"
  "$viabot" run "$work/long.yaml" --out "$out" -q >"$work/$sig.out" 2>"$work/$sig.err" </dev/null &
  pid=$!
  background_pids="$pid"
  # Midway: the trajectory's temporary exists and has grown past 64 KiB.
  grown() {
    local f
    for f in "$out"/.trajectory.csv.viabot-tmp-*; do
      [[ -f "$f" ]] && (($(stat -c %s "$f") > 65536)) && return 0
    done
    return 1
  }
  if ! wait_for 120 grown; then
    fail "SIG$sig: the run wrote no 64 KiB of trajectory within 120 s"
    continue
  fi
  # A second run, or a plot, into the folder being written is refused
  # (exit 2), and the first run's temporaries are left alone (a second run
  # used to delete them and write its own files among the first one's).
  before="$(ls -A "$out" | LC_ALL=C sort)"
  run_viabot "second_$sig" run "$work/short.yaml" --out "$out" -q
  expect_status "second_$sig" 2
  expect_stderr "second_$sig" "output directory '.*out_$sig' is being written by another viabot process"
  run_viabot "plot_$sig" plot "$out"
  expect_status "plot_$sig" 2
  [[ "$(ls -A "$out" | LC_ALL=C sort)" == "$before" ]] || fail "SIG$sig: a refused run changed the folder being written"
  kill -0 "$pid" 2>/dev/null || fail "SIG$sig: the first run stopped when a second was refused"
  kill -"$sig" "$pid"
  rc=0
  wait "$pid" || rc=$?
  background_pids=""
  ((rc != 0)) || fail "SIG$sig: the killed run exited with status 0"
  expect_no_complete_run "$out" "SIG$sig"
  # Rerun: works, and no temporary of the killed run survives.
  run_viabot "rerun_$sig" run "$work/short.yaml" --out "$out" -q
  expect_status "rerun_$sig" 0
  [[ -f "$out/summary.json" ]] || fail "SIG$sig: the rerun wrote no summary.json"
  left="$(ls -A "$out" | grep viabot-tmp || true)"
  [[ -z "$left" ]] || fail "SIG$sig: temporaries of the killed run survived the rerun: $left"
done
finish
