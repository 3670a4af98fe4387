# Every command-line error path ends with exit status 2 and one clear message
# on stderr, and writes nothing.
source "$(dirname "$0")/lib.sh"
good="$src/scenarios/paper/fig4_elliptic.yaml"
cd "$work"

run_viabot nocmd
expect_status nocmd 2
expect_stderr nocmd 'subcommand'

# Regression (apps/viabot.cpp): an unknown command is named, not "A subcommand is required".
run_viabot unknown_command_is_named frobnicate
expect_status unknown_command_is_named 2
expect_stderr unknown_command_is_named "unknown command .frobnicate.; allowed: run, validate"

run_viabot unknown_opt run "$good" --out out --frobnicate
expect_status unknown_opt 2
expect_stderr unknown_opt 'frobnicate'
[[ -e out ]] && fail "unknown option: the output folder was created"

run_viabot unknown_opt_validate validate "$good" --no-such-option
expect_status unknown_opt_validate 2
expect_stderr unknown_opt_validate 'no-such-option'

run_viabot no_out run "$good"
expect_status no_out 2
expect_stderr no_out '--out'

run_viabot no_scenario validate
expect_status no_scenario 2
expect_stderr no_scenario 'scenario'

run_viabot bad_limit validate "$good" --max-samples lots
expect_status bad_limit 2
expect_stderr bad_limit 'max-samples'

# Whole-number options take the notation their help texts use ("default
# 5e7"), and refuse a fraction or a value out of range with what is allowed
# (apps/whole_number_option.hpp).
run_viabot limit_exponent validate "$good" --max-samples 5e7 --record-every 2e0
expect_status limit_exponent 0
run_viabot limit_fraction validate "$good" --max-samples 2.5
expect_status limit_fraction 2
expect_stderr limit_fraction "--max-samples: '2.5' is not a whole number; allowed: a whole number"
# Regression: --record-every 0 was answered "not in range 0.000000 to" a
# 309-digit number.
run_viabot record_every_zero validate "$good" --record-every 0
expect_status record_every_zero 2
expect_stderr record_every_zero "--record-every: '0' is out of range; allowed: a whole number at least 1"
run_viabot threads_fraction run "$good" --out out_threads --threads 1.5
expect_status threads_fraction 2
expect_stderr threads_fraction "--threads: '1.5' is not a whole number; allowed: a whole number from 1 to 1024"
[[ -e out_threads ]] && fail "--threads 1.5: the output folder was created"

for cmd in validate run; do
  run_viabot "missing_$cmd" $cmd "$work/does_not_exist.yaml" --out "$work/out_missing"
  [[ $cmd == validate ]] && run_viabot "missing_$cmd" validate "$work/does_not_exist.yaml"
  expect_status "missing_$cmd" 2
  expect_stderr "missing_$cmd" 'does_not_exist\.yaml'
  [[ $(wc -l <"$work/missing_$cmd.err") == 1 ]] || fail "missing file ($cmd): not one line: $(cat "$work/missing_$cmd.err")"
done
cmp -s "$work/missing_validate.err" "$work/missing_run.err" ||
  fail "missing file: validate and run disagree: $(cat "$work/missing_validate.err") / $(cat "$work/missing_run.err")"
[[ -e "$work/out_missing" ]] && fail "missing scenario: run created its output folder"

mkdir "$work/a_directory"
run_viabot dir_as_file validate "$work/a_directory"
expect_status dir_as_file 2
expect_stderr dir_as_file 'a_directory'

run_viabot bad_format run "$good" --out "$work/out_format" --format pdf
expect_status bad_format 2
expect_stderr bad_format 'pdf'
[[ -e "$work/out_format/summary.json" ]] && fail "bad --format: a summary.json was written"

# A --out that cannot name a folder is the user's to change: exit 2, one line
# naming it and what is allowed, for a run and a sweep alike. (Before, a path
# under a file and one under /proc gave exit 1, while a path that is a file
# gave 2.)
echo x >a_file
cat >sweep.yaml <<YAML
scenario: $good
runs: 2
fixed:
  duration: 1
YAML
for out in a_file/sub /proc/viabot-out; do
  for cmd in run sweep; do
    if [[ $cmd == run ]]; then run_viabot "bad_out_$cmd" run "$good" --out "$out" -q
    else run_viabot "bad_out_$cmd" sweep sweep.yaml --out "$out" -q; fi
    expect_status "bad_out_$cmd" 2
    expect_stderr "bad_out_$cmd" "^viabot: output directory '$out' cannot be used: .*; allowed: "
    [[ $(wc -l <"$work/bad_out_$cmd.err") == 1 ]] || fail "bad --out $out ($cmd): not one line: $(cat "$work/bad_out_$cmd.err")"
  done
done
expect_stderr bad_out_run "the file system there takes no new folders"
run_viabot bad_out_file run "$good" --out a_file/sub -q
expect_stderr bad_out_file "'a_file' is a file, not a folder"
[[ "$(cat a_file)" == x ]] || fail "a refused --out changed the file in its way"
ln -s "$work/nowhere" a_link
run_viabot bad_out_link run "$good" --out a_link/sub -q
expect_status bad_out_link 2
expect_stderr bad_out_link "output directory 'a_link/sub' cannot be used: 'a_link' is a symbolic link to nothing"
rm a_file a_link sweep.yaml

# A tampered output folder: `viabot plot` and `viabot replay` refuse a
# coordinate no run writes, naming the file, the line or set, the field and
# what is allowed (exit 2). Before, a vertex of 1e308 failed in the drawing
# library with its own message (exit 1), and x = 1e308 was drawn.
run_viabot tamper_run run "$good" --out tampered -q
expect_status tamper_run 0
cp -r tampered tampered_sets
sed -i -E '3s/"vertices":\[\[[^]]*\]/"vertices":[[1e308,1e308],[-1e308,0],[0,-1e308]/' tampered_sets/sets.json
grep -q '1e308,1e308' tampered_sets/sets.json || fail "the test did not tamper sets.json"
run_viabot tamper_sets plot tampered_sets
expect_status tamper_sets 2
expect_stderr tamper_sets "^viabot: tampered_sets/sets.json: set 0 \(robot 'robot', behavior 'elliptic'\): 'vertices'\[0\]\[0\] is 1e\+308, beyond what a set of viabot's can reach; allowed: \|x\| <= 1e22 m for a bounded set"
cp -r tampered tampered_trajectory
sed -i -E '3s/^([^,]*,[^,]*),[^,]*,/\1,1e308,/' tampered_trajectory/trajectory.csv
for cmd in plot replay; do
  run_viabot "tamper_trajectory_$cmd" $cmd tampered_trajectory
  expect_status "tamper_trajectory_$cmd" 2
  expect_stderr "tamper_trajectory_$cmd" "^viabot: tampered_trajectory/trajectory.csv:3: field 'x' is '1e308', beyond the coordinate range; allowed: \|x\| <= 1000000.000001 m"
done
run_viabot tamper_untouched plot tampered
expect_status tamper_untouched 0
rm -r tampered tampered_sets tampered_trajectory

# A set that only the run builds, beyond the coordinate range: an intercept
# disk of radius 1e6 m about the intruder's estimate (every number in the
# file within range). `validate` runs the first step and refuses it with the
# run's message, naming the file, the robot and the instant; before, it
# called the file valid and `run` then failed.
sed 's/radius: 0.05/radius: 1e6/' "$src/scenarios/surveillance/intercept.yaml" >far_disk.yaml
grep -q 'radius: 1e6' far_disk.yaml || fail "the test did not change the intercept radius"
for cmd in validate run; do
  run_viabot "far_disk_$cmd" $cmd far_disk.yaml --out out_far_disk
  [[ $cmd == validate ]] && run_viabot "far_disk_$cmd" validate far_disk.yaml
  expect_status "far_disk_$cmd" 2
  expect_stderr "far_disk_$cmd" "^viabot: far_disk.yaml: robot 'i1' at t = 0 s \(supervisor\): Polytope::regular_polygon: radius = 1082392.265235926 must be finite with \|value\| <= kMaxCoordinate"
done
expect_no_complete_run out_far_disk "a run whose first set is out of range"
# The run made the folder and failed: it takes the folder back (rule 8 of
# output_writer.hpp); before, the folder stayed with only the marker in it.
[[ -e out_far_disk ]] && fail "the failed run left the folder it created: $(ls -A out_far_disk | tr '\n' ' ')"
rm -rf far_disk.yaml out_far_disk

run_viabot help --help
expect_status help 0

# Nothing but the test's own files appeared in the working directory.
left="$(ls -A "$work" | grep -v -E '\.(out|err)$|^a_directory$' || true)"
[[ -z "$left" ]] || fail "files left in the working directory: $left"
finish
