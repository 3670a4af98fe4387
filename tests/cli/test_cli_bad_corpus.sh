# Every malformed scenario of tests/data/bad/ through the program (issue 4
# §1): `validate` and `run` both exit with status 2, print the same single
# message, which matches the file's "# expect: REGEX" line and names the
# file with a line and column; and `run` leaves no summary.json (nor any
# other output under a final name).
source "$(dirname "$0")/lib.sh"
count=0
for f in "$src"/tests/data/bad/*.yaml; do
  name="$(basename "$f" .yaml)"
  expect="$(head -n1 "$f" | sed -n 's/^# expect: //p')"
  [[ -n "$expect" ]] || { fail "$name: first line is not '# expect: REGEX'"; continue; }
  run_viabot "v_$name" validate "$f"
  expect_status "v_$name" 2
  expect_stderr "v_$name" "$expect"
  # FILE:LINE:COLUMN: of the scenario or of a file it references (which
  # then names the scenario too).
  expect_stderr "v_$name" "[.](yaml|csv):[0-9]+:[0-9]+: "
  expect_stderr "v_$name" "$(basename "$f" | sed 's/[.]/[.]/g')"
  [[ $(wc -l <"$work/v_$name.err") == 1 ]] || fail "$name: validate printed more than one line: $(cat "$work/v_$name.err")"
  out="$work/out_$name"
  run_viabot "r_$name" run "$f" --out "$out"
  expect_status "r_$name" 2
  cmp -s "$work/v_$name.err" "$work/r_$name.err" ||
    fail "$name: validate and run disagree: '$(cat "$work/v_$name.err")' vs '$(cat "$work/r_$name.err")'"
  expect_no_complete_run "$out" "$name"
  [[ -e "$out" ]] && fail "$name: run created its output folder for a scenario it refused"
  count=$((count + 1))
done
((count >= 45)) || fail "only $count malformed scenarios found in $src/tests/data/bad (at least 45 expected)"
echo "[ corpus ] $count malformed scenarios checked through validate and run"
finish
