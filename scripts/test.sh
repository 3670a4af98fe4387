#!/usr/bin/env bash
# The test command of the README: installs what is missing, builds viabot in
# Release and runs the whole test suite with ctest; then builds it again with
# clang, ASan and UBSan, runs the whole suite there, and runs each fuzz
# target for about a minute.
#
# Usage: scripts/test.sh
# Environment:
#   VIABOT_BUILD_DIR   build directory (default: build/ in the source tree)
#   VIABOT_JOBS        parallel build jobs (default: nproc)
#   VIABOT_TEST_JOBS   parallel ctest jobs (default: 2, the machine's cores)
#   VIABOT_SANITIZE_STAGE=0, VIABOT_FUZZ_STAGE=0   skip those stages (below)
#   VIABOT_FUZZ_RUNS     executions per fuzz target (default 150000)
#   VIABOT_FUZZ_SECONDS  time cap per fuzz target (default 150 s)
# Output: one line per stage, the compiler's diagnostics, the failing tests in
# full and ctest's summary. Full logs stay in the build directory.
# Exit status: 0 when everything built and every test passed.
set -euo pipefail

root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="${VIABOT_BUILD_DIR:-$root/build}"
jobs="${VIABOT_JOBS:-$(nproc)}"
test_jobs="${VIABOT_TEST_JOBS:-2}"

step() { printf '== %s\n' "$*"; }

bootstrap() {
  step "bootstrap"
  "$root/scripts/bootstrap.sh"
}

# configure_and_build DIR [cmake args...]: the log goes to DIR/build.log;
# warnings and errors are shown, progress lines are not.
configure_and_build() {
  local dir="$1"
  shift
  mkdir -p "$dir"
  step "configure $dir $*"
  if ! cmake -S "$root" -B "$dir" "$@" >"$dir/configure.log" 2>&1; then
    cat "$dir/configure.log" >&2
    echo "test.sh: configure of $dir failed" >&2
    return 1
  fi
  step "build $dir (-j$jobs)"
  local status=0
  cmake --build "$dir" -j "$jobs" >"$dir/build.log" 2>&1 || status=$?
  grep -E -A3 'warning:|error:|Error [0-9]+|undefined reference' "$dir/build.log" || true
  if ((status != 0)); then
    echo "test.sh: build of $dir failed (full log: $dir/build.log)" >&2
    return "$status"
  fi
}

# run_ctest DIR: every test; passing tests are summarized, failing ones shown
# with their output, then ctest's own summary line.
run_ctest() {
  local dir="$1" status=0
  step "ctest $dir (-j$test_jobs)"
  ctest --test-dir "$dir" --output-on-failure -j "$test_jobs" >"$dir/ctest.log" 2>&1 || status=$?
  # The Python suite's own count (ctest hides the output of passing tests).
  grep -h -E '^[0-9]+ passed' "$dir/Testing/Temporary/LastTest.log" 2>/dev/null | sed 's/^/pytest: /' || true
  grep -v -E '^ *[0-9]+/[0-9]+ Test +#[0-9]+: .* Passed ' "$dir/ctest.log" \
    | grep -v -E '^(Test project|Internal ctest changing| *Start +[0-9]+:)' || true
  return "$status"
}

# Stage: the Release build and the full test suite.
release_tests() {
  configure_and_build "$build" -DCMAKE_BUILD_TYPE=Release
  run_ctest "$build"
}

# Stage: the whole tree built with clang, AddressSanitizer and
# UndefinedBehaviorSanitizer (-DVIABOT_SANITIZE=ON: -fno-sanitize-recover=all,
# so every UBSan finding aborts its test) in build-asan/, and every test run
# there. The same tree carries the libFuzzer targets (-DVIABOT_FUZZ=ON), so
# that the fuzz stage below needs no third build. Left out, each with its
# reason:
#   - the Python module and its tests (VIABOT_BUILD_PYTHON=OFF): an ASan
#     module cannot be loaded into the uninstrumented python3 interpreter;
#   - the benchmarks (VIABOT_BUILD_BENCH=OFF): they are timing tools, not
#     tests, and ctest does not run them.
# Tests that cannot run under ASan skip themselves (the counting allocator's
# malloc tests: ASan replaces malloc). Suppressions, each with its reason,
# are in scripts/sanitizers/ (LeakSanitizer: lsan.supp; all in system
# libraries: fontconfig, Open MPI), and the options with them (options.sh).
# Switch: VIABOT_SANITIZE_STAGE=0 skips it (and the fuzz stage, which uses
# its tree).
asan_dir="${VIABOT_ASAN_BUILD_DIR:-$root/build-asan}"
sanitizer_tests() {
  if [[ "${VIABOT_SANITIZE_STAGE:-1}" == 0 ]]; then
    step "sanitizer stage skipped (VIABOT_SANITIZE_STAGE=0)"
    return 0
  fi
  CC=clang CXX=clang++ configure_and_build "$asan_dir" -DCMAKE_BUILD_TYPE=RelWithDebInfo -DVIABOT_SANITIZE=ON \
    -DVIABOT_FUZZ=ON -DVIABOT_BUILD_PYTHON=OFF -DVIABOT_BUILD_BENCH=OFF
  (
    # shellcheck source=scripts/sanitizers/options.sh
    source "$root/scripts/sanitizers/options.sh"
    run_ctest "$asan_dir"
  )
}

# Stage: each fuzz target (fuzz/) from its seed corpus, by scripts/fuzz.sh,
# built in the sanitizer stage's tree (clang, ASan + UBSan + libFuzzer).
# Each runs a fixed number of executions (VIABOT_FUZZ_RUNS, default 150000:
# about a minute here) with libFuzzer's seed fixed, so that a faster machine
# does not explore further than the one the stage was checked on (a 60 s
# limit let CI's machine go past inputs this one had not reached). libFuzzer
# is not exactly reproducible even so: two runs agree for some hundreds of
# inputs, then drift apart. A time cap (VIABOT_FUZZ_SECONDS, default 150 s)
# bounds a slow machine. Longer, fresh exploration is scripts/fuzz.sh's job
# (docs/reliability.md).
# Switch: VIABOT_FUZZ_STAGE=0 skips it.
fuzz_runs() {
  if [[ "${VIABOT_FUZZ_STAGE:-1}" == 0 || "${VIABOT_SANITIZE_STAGE:-1}" == 0 ]]; then
    step "fuzz stage skipped (VIABOT_FUZZ_STAGE=0 or VIABOT_SANITIZE_STAGE=0)"
    return 0
  fi
  local runs="${VIABOT_FUZZ_RUNS:-150000}" cap="${VIABOT_FUZZ_SECONDS:-150}"
  step "fuzz ($runs executions per target, at most $cap s each)"
  VIABOT_FUZZ_RUNS="$runs" VIABOT_JOBS="$jobs" VIABOT_FUZZ_BUILD_DIR="$asan_dir" "$root/scripts/fuzz.sh" "$cap"
}

# Each stage is a function that returns non-zero on failure; later stages
# are added here, each behind its own switch.
main() {
  bootstrap
  release_tests
  sanitizer_tests
  fuzz_runs
}

main "$@"
