#!/usr/bin/env bash
# Runs the randomized tests over fresh cases: the unit suite and the Python
# tests once per seed offset (VIABOT_TEST_SEED_OFFSET,
# tests/support/test_seed.hpp and its port in tests/python/conftest.py), so
# that every property test draws new cases of the kinds it was written for.
# The default suite (scripts/test.sh) runs offset 0, the cases the tests
# were checked with; this looks for the case a fixed seed never meets.
#
# Usage: scripts/soak.sh [FIRST_OFFSET] [LAST_OFFSET]
#   offsets FIRST … LAST (default 1 … 20), each a whole number ≥ 1
# Environment:
#   VIABOT_BUILD_DIR   a configured and built tree (default: build/); it is
#                      built first if needed (cmake --build). The sanitizer
#                      tree of scripts/test.sh (build-asan/) soaks too, with
#                      its stage's options (scripts/sanitizers/options.sh)
#   VIABOT_TEST_JOBS   parallel ctest jobs (default 2)
# Output: one line per offset, "soak: offset K: N tests passed" or the
# failing tests with their output; a failure reproduces with
#   VIABOT_TEST_SEED_OFFSET=K ctest --test-dir BUILD -R TEST --output-on-failure
# Exit status: 0 when every offset passed; 1 when some test failed; 2 on bad
# arguments.
set -euo pipefail

root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="${VIABOT_BUILD_DIR:-$root/build}"
test_jobs="${VIABOT_TEST_JOBS:-2}"
first="${1:-1}"
last="${2:-20}"
for n in "$first" "$last"; do
  [[ "$n" =~ ^[1-9][0-9]{0,8}$ ]] || {
    echo "soak.sh: offsets must be whole numbers from 1 to 999999999 (got '$n')" >&2
    exit 2
  }
done
((first <= last)) || { echo "soak.sh: FIRST_OFFSET ($first) must not exceed LAST_OFFSET ($last)" >&2; exit 2; }
[[ -f "$build/CMakeCache.txt" ]] || {
  echo "soak.sh: $build is not a configured build tree (run scripts/test.sh, or set VIABOT_BUILD_DIR)" >&2
  exit 2
}

if ! cmake --build "$build" -j "$(nproc)" >"$build/soak-build.log" 2>&1; then
  tail -n 40 "$build/soak-build.log" >&2
  echo "soak.sh: build failed (full log: $build/soak-build.log)" >&2
  exit 1
fi

# A sanitizer tree (scripts/test.sh's build-asan/) runs with the options
# and suppressions its stage uses.
# shellcheck source=scripts/sanitizers/options.sh
source "$root/scripts/sanitizers/options.sh"

status=0
for ((k = first; k <= last; ++k)); do
  log="$build/soak-offset-$k.log"
  if VIABOT_TEST_SEED_OFFSET="$k" ctest --test-dir "$build" -L '^(unit|python)$' -j "$test_jobs" \
       --output-on-failure >"$log" 2>&1; then
    echo "soak: offset $k: $(sed -n 's/.*tests failed out of \([0-9]*\).*/\1/p' "$log" | head -n1) tests passed"
  else
    status=1
    echo "soak: offset $k: FAILED (full log: $log)"
    grep -E '^ *[0-9]+/[0-9]+ Test +#[0-9]+: .*\*\*\*' "$log" || true
  fi
done
exit "$status"
