# Every ready scenario (scenarios/paper, scenarios/surveillance) through
# `viabot run --plot --html --format mat,json`, twice (issue 4 §6, §7):
#  - determinism: both runs give the same files, byte for byte, all of them;
#  - numerical health: no NaN or Inf in any number of any text output
#    (CSV, JSON), and the run reports completion.
# Runs are shortened to at most VIABOT_CLI_MAX_DURATION simulated seconds
# (default 30; 0 = the full scenario) to keep the suite fast, also under the
# sanitizers.
source "$(dirname "$0")/lib.sh"
max_duration="${VIABOT_CLI_MAX_DURATION:-30}"
count=0
# A number field that is NaN or Inf in CSV or JSON ("nan", "-inf",
# "Infinity", ...); self-checked on a few lines first.
nonfinite='(^|[\[,: ])[-+]?(nan|inf|infinity)([\],} ]|$)'
printf '1,nan,2\n[1, -inf]\n{"a": Infinity}\n' | grep -c -i -P "$nonfinite" | grep -qx 3 || fail "the NaN/Inf pattern is broken"
printf 'robot,infinite_loop,info\n' | grep -q -i -P "$nonfinite" && fail "the NaN/Inf pattern matches words"
for scenario in "$src"/scenarios/paper/*.yaml "$src"/scenarios/surveillance/*.yaml; do
  name="$(basename "$scenario" .yaml)"
  copy="$work/$name.yaml"
  # The copy sits in the temporary folder: ready scenarios reference no
  # external file (checked), so nothing else needs to move.
  grep -q trajectory_file "$scenario" && { fail "$name references a file; the test cannot shorten it"; continue; }
  awk -v max="$max_duration" '
    /^duration:/ && max > 0 { if ($2 + 0 > max + 0) { print "duration: " max; next } }
    { print }' "$scenario" >"$copy"
  for k in 1 2; do
    run_viabot "${name}_$k" run "$copy" --out "$work/$name.$k" --plot --html --format mat,json -q
    expect_status "${name}_$k" 0
  done
  a="$work/$name.1" b="$work/$name.2"
  [[ -f "$a/summary.json" ]] || { fail "$name: no summary.json"; continue; }
  grep -q '"completed": true' "$a/summary.json" || fail "$name: summary.json does not say completed"
  if [[ "$(ls -A "$a")" != "$(ls -A "$b")" ]]; then
    fail "$name: the two runs wrote different files: $(ls -A "$a" | tr '\n' ' ') / $(ls -A "$b" | tr '\n' ' ')"
  fi
  for f in $(ls -A "$a"); do
    cmp -s "$a/$f" "$b/$f" || fail "$name: $f differs between two runs"
  done
  for f in "$a"/*.csv "$a"/*.json; do
    hits="$(grep -n -i -m3 -P "$nonfinite" "$f")"
    [[ $? -le 1 ]] || fail "grep failed on $f"
    [[ -z "$hits" ]] || fail "$name: $(basename "$f") holds a NaN or Inf: $hits"
  done
  count=$((count + 1))
  pass
done
((count >= 6)) || fail "only $count ready scenarios checked"
echo "[ ready ] $count scenarios: two runs byte-identical (all files), no NaN/Inf"
finish
