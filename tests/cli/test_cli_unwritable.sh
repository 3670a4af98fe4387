# An output folder without write permission (issue 4 §5): exit status 1, a
# message naming the folder and the system's reason, and nothing written.
# Root ignores permission bits, so as root the program runs as the
# unprivileged user nobody (65534) through setpriv; skipped (77) when that
# is not possible.
source "$(dirname "$0")/lib.sh"
long_scenario "$work/short.yaml" 1
chmod 644 "$work/short.yaml"
as_user=()
if ((EUID == 0)); then
  command -v setpriv >/dev/null || { echo "SKIP: root without setpriv"; exit 77; }
  as_user=(setpriv --reuid=65534 --regid=65534 --clear-groups)
  # nobody must be able to run the binary and read the scenario.
  "${as_user[@]}" test -x "$viabot" || { echo "SKIP: nobody cannot execute $viabot"; exit 77; }
fi

mkdir -p "$work/ro" "$work/ro_existing"
chmod 555 "$work/ro" "$work/ro_existing"
for case in new existing; do
  if [[ $case == new ]]; then out="$work/ro/out"; else out="$work/ro_existing"; fi
  st=0
  "${as_user[@]}" "$viabot" run "$work/short.yaml" --out "$out" -q >"$work/$case.out" 2>"$work/$case.err" </dev/null || st=$?
  status=$st
  expect_status "$case" 1
  expect_stderr "$case" "$(printf '%s' "$work/ro" | sed 's/[.]/[.]/g')"
  expect_stderr "$case" '[Pp]ermission denied'
  [[ $(wc -l <"$work/$case.err") == 1 ]] || fail "$case: not one line: $(cat "$work/$case.err")"
done
[[ -z "$(ls -A "$work/ro")" ]] || fail "files appeared in the read-only folder: $(ls -A "$work/ro")"
[[ -z "$(ls -A "$work/ro_existing")" ]] || fail "files appeared in the read-only folder: $(ls -A "$work/ro_existing")"

# A folder that becomes read-only after a first run: the rerun cannot delete
# the old summary, and must say so (exit 1) rather than leave it looking new.
if ((EUID == 0)); then
  mkdir "$work/owned" && chown 65534:65534 "$work/owned"
else
  mkdir "$work/owned"
fi
"${as_user[@]}" "$viabot" run "$work/short.yaml" --out "$work/owned" -q >/dev/null 2>&1 || fail "first run into owned folder failed"
chmod 555 "$work/owned"
st=0
"${as_user[@]}" "$viabot" run "$work/short.yaml" --out "$work/owned" -q >"$work/rerun.out" 2>"$work/rerun.err" </dev/null || st=$?
status=$st
expect_status rerun 1
expect_stderr rerun '[Pp]ermission denied'
chmod 755 "$work/owned"
finish
