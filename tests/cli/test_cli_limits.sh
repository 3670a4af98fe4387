# Resource limits (issue 4 §2): past a limit the answer is a clear refusal
# (exit 2) before any work, fast and without an output folder; the option
# raising the limit makes the same file acceptable.
source "$(dirname "$0")/lib.sh"
long_scenario "$work/huge.yaml" 1e7  # 1e9 samples at dt 0.01
cd "$work"

# The refusal comes before any work: bounded by `timeout`, no folder made.
status=0
timeout 20 "$viabot" run "$work/huge.yaml" --out "$work/out_huge" -q >"$work/huge.out" 2>"$work/huge.err" || status=$?
expect_status huge 2
expect_stderr huge 'samples'
expect_stderr huge 'max-samples|max_samples'
[[ -e "$work/out_huge" ]] && fail "a refused run created its output folder"

run_viabot huge_validate validate "$work/huge.yaml"
expect_status huge_validate 2
cmp -s "$work/huge.err" "$work/huge_validate.err" || fail "validate and run disagree on the sample limit"

# Raising the sample limit alone meets the next limit, the output size
# (1e9 rows of ~160 bytes); raising both is accepted.
run_viabot huge_samples validate "$work/huge.yaml" --max-samples 2000000000
expect_status huge_samples 2
expect_stderr huge_samples 'output'
run_viabot huge_ok validate "$work/huge.yaml" --max-samples 2000000000 --max-output-bytes 1000000000000
expect_status huge_ok 0

# Facets and robots.
cat >"$work/facets.yaml" <<YAML
dt: 0.01
duration: 1
sets:
  arena: {polygon: {facets: 64, radius: 1}}
robots:
  - {name: a, model: {type: unicycle, v_max: 0.1, w_max: 1}, start: [0, 0, 0], behavior: {set: arena}}
  - {name: b, model: {type: unicycle, v_max: 0.1, w_max: 1}, start: [0.5, 0, 0], behavior: {set: arena}}
YAML
run_viabot facets validate "$work/facets.yaml" --max-facets 16
expect_status facets 2
expect_stderr facets 'facets'
expect_stderr facets 'facets[.]yaml:[0-9]+:[0-9]+: '
run_viabot robots validate "$work/facets.yaml" --max-robots 1
expect_status robots 2
expect_stderr robots 'robots'
run_viabot small_ok validate "$work/facets.yaml" --max-facets 64 --max-robots 2
expect_status small_ok 0

# A limit lowered on the command line is enforced on run too.
run_viabot samples_low run "$work/facets.yaml" --out "$work/out_low" --max-samples 10 -q
expect_status samples_low 2
expect_stderr samples_low 'samples'
[[ -e "$work/out_low" ]] && fail "a run refused by --max-samples created its output folder"

# The output estimate counts the rows that will be written (every K-th
# sample and the last, or none): 101 samples of 160 bytes are over a limit
# of 4000 bytes, 26 rows (K = 4) too, 21 rows (K = 5) and none are not.
cat >"$work/rows.yaml" <<YAML
dt: 0.01
duration: 1
limits: {max_output_bytes: 4000}
robots:
  - {name: a, model: {type: unicycle, v_max: 0.1, w_max: 1}, start: [0, 0, 0], behavior: {profile: forward}}
YAML
run_viabot rows_all run "$work/rows.yaml" --out "$work/out_rows_all" -q
expect_status rows_all 2
expect_stderr rows_all 'max_output_bytes'
expect_stderr rows_all 'record-every'
run_viabot rows_4 run "$work/rows.yaml" --out "$work/out_rows_4" -q --record-every 4
expect_status rows_4 2
run_viabot rows_5 run "$work/rows.yaml" --out "$work/out_rows_5" -q --record-every 5
expect_status rows_5 0
[[ $(wc -l <"$work/out_rows_5/trajectory.csv") -eq 22 ]] || fail "--record-every 5 did not write 21 rows and the header"
run_viabot rows_none run "$work/rows.yaml" --out "$work/out_rows_none" -q --no-trajectory
expect_status rows_none 0
# validate takes the same options and agrees with run.
run_viabot rows_all_validate validate "$work/rows.yaml"
expect_status rows_all_validate 2
cmp -s "$work/rows_all.err" "$work/rows_all_validate.err" || fail "validate and run disagree on the output limit"
run_viabot rows_4_validate validate "$work/rows.yaml" --record-every 4
expect_status rows_4_validate 2
run_viabot rows_5_validate validate "$work/rows.yaml" --record-every 5
expect_status rows_5_validate 0
run_viabot rows_none_validate validate "$work/rows.yaml" --no-trajectory
expect_status rows_none_validate 0

# Nonsense limit values are refused as such.
run_viabot limit_negative validate "$work/facets.yaml" --max-samples -5
expect_status limit_negative 2
# The coordinate range's edge: robots that start near ±1e6 m with no set of
# their own (the whole plane, drawn clipped to a box) run, and the drawing
# box stays within the range (it used to reach past it, and the run stopped
# at its first set with a refusal that printed 1e+06 as beyond 1e+06). They
# end on the edge, 5e-10 m past it by rounding, which the run allows.
cat >"$work/edge.yaml" <<YAML
dt: 0.1
duration: 1
robots:
  - {name: east, model: {type: unicycle, v_max: 0.5, w_max: 1}, start: [999999.5, 0, 0], behavior: {profile: forward}}
  - {name: west, model: {type: unicycle, v_max: 0.5, w_max: 1}, start: [-999999.5, 0, 3.14159], behavior: {profile: forward}}
YAML
run_viabot edge run "$work/edge.yaml" --out "$work/out_edge" -q
expect_status edge 0
[[ -f "$work/out_edge/summary.json" ]] || fail "the run at the coordinate range's edge did not complete"
clips="$(grep -o '"clip":\[[^]]*\]' "$work/out_edge/sets.json" | sort -u)"
[[ "$clips" == '"clip":[-1000000.0,-1000000.0,1000000.0,1000000.0]' ]] ||
  fail "the drawing box is not the scene's grown box within the range: $clips"

# A duration that is not a whole number of samples: refused where it is
# written, by validate and run alike, with durations that would do.
sed -e 's/^duration: 1$/duration: 1.05/' "$work/edge.yaml" >"$work/fraction.yaml"
run_viabot fraction run "$work/fraction.yaml" --out "$work/out_fraction" -q
expect_status fraction 2
expect_stderr fraction 'fraction.yaml:2:11: duration must be a whole multiple of dt = 0.1 s \(got 1.05\); allowed: 1 or 1.1 s'
[[ -e "$work/out_fraction" ]] && fail "a refused run created its output folder"
run_viabot fraction_validate validate "$work/fraction.yaml"
expect_status fraction_validate 2
cmp -s "$work/fraction.err" "$work/fraction_validate.err" || fail "validate and run disagree on the duration"
finish
