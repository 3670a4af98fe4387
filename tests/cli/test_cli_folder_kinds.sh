# Whose folder is whose (output_writer.hpp, rules 1, 2 and 8): a run and
# a sweep never take each other's folder for their own; a viabot command
# deletes or replaces only files that viabot wrote (the marker lists them),
# and a run that fails leaves a user's folder as it found it.
source "$(dirname "$0")/lib.sh"
scenario="$work/short.yaml"
long_scenario "$scenario" 2
cat >"$work/sweep.yaml" <<YAML
scenario: $scenario
runs: 3
base_seed: 5
parameters:
  robots[0].start[0]: {uniform: [0.5, 0.7]}
YAML
run_files="events.csv plot.png plot.svg replay.html sets.json summary.json trajectory.csv trajectory.json trajectory.mat"
cd "$work"

# files_listing DIR: tree_listing without the folder itself, whose time
# changes whenever a file is made in it and removed again.
files_listing() { tree_listing "$1" | grep -v '^\. '; }
# expect_unchanged NAME DIR LISTING: DIR's files, sizes and times are LISTING
# (from files_listing).
expect_unchanged() {
  if [[ "$(files_listing "$2")" == "$3" ]]; then pass; else fail "$1: the folder changed: $(diff <(echo "$3") <(files_listing "$2"))"; fi
}

# --- A sweep, or a merge, into a run's folder: refused, nothing deleted.
# (Before, both deleted the run's outputs without --force, with exit 0.)
run_viabot run_first run "$scenario" --out run_dir --plot --html --format mat,json -q
expect_status run_first 0
for f in $run_files; do [[ -f run_dir/$f ]] || fail "the run wrote no $f"; done
before="$(files_listing run_dir)"
run_viabot sweep_into_run sweep sweep.yaml --out run_dir -q
expect_status sweep_into_run 2
expect_stderr sweep_into_run "output directory 'run_dir' holds the output of a viabot run \(trajectory\.csv, summary\.json, events\.csv, sets\.json and 5 more files\), not of a sweep; .*--force to start over"
expect_unchanged sweep_into_run run_dir "$before"
run_viabot sweep_dir sweep sweep.yaml --out sweep_dir -q
expect_status sweep_dir 0
run_viabot merge_into_run sweep merge sweep_dir --out run_dir -q
expect_status merge_into_run 2
expect_stderr merge_into_run "holds the output of a viabot run .*not of a sweep"
expect_unchanged merge_into_run run_dir "$before"

# --- A run, or a sweep's replay, into a sweep's folder: refused, its
# summary kept. (Before, the run replaced summary.json and left runs.log
# and hist_*.png beside its own files.)
sweep_before="$(files_listing sweep_dir)"
run_viabot run_into_sweep run "$scenario" --out sweep_dir -q
expect_status run_into_sweep 2
expect_stderr run_into_sweep "output directory 'sweep_dir' holds the output of a viabot sweep \(runs\.log, summary\.json, runs\.csv, .*\), not of a run; choose another folder, or use --force to start over there"
run_viabot replay_into_sweep sweep replay sweep_dir --run 1 --out sweep_dir -q
expect_status replay_into_sweep 2
expect_stderr replay_into_sweep "holds the output of a viabot sweep .*not of a run"
run_viabot plot_sweep plot sweep_dir
expect_status plot_sweep 2
expect_stderr plot_sweep "holds the output of a viabot sweep .*viabot sweep replay sweep_dir --run K --out DIR"
expect_unchanged run_into_sweep sweep_dir "$sweep_before"

# Each kind in its own folder works as before: a sweep resumes (all its runs
# reused), a run reruns.
run_viabot resume sweep sweep.yaml --out sweep_dir
expect_status resume 0
grep -q "3 of 3 runs done (3 reused, 0 run now)" resume.out && pass || fail "resume: $(cat resume.out)"
run_viabot rerun run "$scenario" --out run_dir -q
expect_status rerun 0
left="$(ls -A run_dir | LC_ALL=C sort | tr '\n' ' ')"
[[ "$left" == ".viabot-run events.csv sets.json summary.json trajectory.csv " ]] || fail "rerun: stale files of the first run: $left"

# --force starts over: the other kind's files go, a user's file stays.
echo mine >sweep_dir/notes.txt
run_viabot run_forced run "$scenario" --out sweep_dir --force -q
expect_status run_forced 0
left="$(ls -A sweep_dir | LC_ALL=C sort | tr '\n' ' ')"
[[ "$left" == ".viabot-run events.csv notes.txt sets.json summary.json trajectory.csv " ]] || fail "run --force into a sweep's folder left: $left"

# --- --force into a user's folder lists what it wrote; a later plain run
# deletes only that. (Before, the later run deleted the user's plot.png and
# trajectory.json.)
mkdir ud
for f in plot.png trajectory.json notes.txt; do echo mine >ud/$f; done
run_viabot forced run "$scenario" --out ud --force -q
expect_status forced 0
run_viabot plain run "$scenario" --out ud -q
expect_status plain 0
for f in plot.png trajectory.json notes.txt; do
  [[ "$(cat ud/$f 2>/dev/null)" == mine ]] || fail "a plain run after --force deleted or changed the user's $f"
done
# Writing over the user's file needs --force, and is refused before the run
# starts: the previous run's summary is still there.
before="$(files_listing ud)"
run_viabot plain_plot run "$scenario" --out ud -q --plot
expect_status plain_plot 2
expect_stderr plain_plot "output directory 'ud': 'plot\.png' is there and viabot did not write it .*--force to replace it"
expect_unchanged plain_plot ud "$before"

# A --force run that fails leaves the user's folder as it found it: no
# marker, no file of its own, the user's summary.json kept. (Before, the
# marker stayed.)
cat >"$work/escapes.yaml" <<YAML
dt: 0.1
duration: 2
robots:
  - name: r
    model: {type: unicycle, v_max: 10, w_max: 1.0}
    start: [999999.5, 0, 0.0]
    behavior: {profile: forward}
YAML
mkdir ud2
echo mine >ud2/notes.txt
echo '{"mine": true}' >ud2/summary.json
before="$(files_listing ud2)"
run_viabot failing run escapes.yaml --out ud2 --force -q
expect_status failing 2
expect_unchanged failing ud2 "$before"

finish
