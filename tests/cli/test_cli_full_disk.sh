# A full disk (issue 4 §5), simulated by a file-size limit (RLIMIT_FSIZE via
# `ulimit -f`) with SIGXFSZ ignored, so that the write fails with EFBIG the
# way a full disk fails with ENOSPC: exit status 1, one clear message naming
# the file, and nothing that looks complete (the temporary is removed too).
source "$(dirname "$0")/lib.sh"
long_scenario "$work/run.yaml" 60  # 6001 rows, ~0.5 MB of trajectory
for limit_kib in 64 1; do
  out="$work/out_$limit_kib"
  st=0
  (
    trap '' XFSZ
    ulimit -f "$limit_kib"
    exec "$viabot" run "$work/run.yaml" --out "$out" -q
  ) >"$work/full_$limit_kib.out" 2>"$work/full_$limit_kib.err" </dev/null || st=$?
  status=$st
  expect_status "full_$limit_kib" 1
  expect_stderr "full_$limit_kib" 'File too large|No space left'
  expect_stderr "full_$limit_kib" "$(printf '%s' "$out" | sed 's/[.]/[.]/g')"
  [[ $(wc -l <"$work/full_$limit_kib.err") == 1 ]] || fail "limit $limit_kib KiB: not one line: $(cat "$work/full_$limit_kib.err")"
  expect_no_complete_run "$out" "limit $limit_kib KiB"
  left="$(ls -A "$out" 2>/dev/null | grep viabot-tmp || true)"
  [[ -z "$left" ]] || fail "limit $limit_kib KiB: the temporary was not removed: $left"
done
finish
