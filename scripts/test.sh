#!/usr/bin/env bash
# The test command of the README: installs what is missing, builds viabot in
# Release and runs the whole test suite with ctest.
#
# Usage: scripts/test.sh
# Environment:
#   VIABOT_BUILD_DIR   build directory (default: build/ in the source tree)
#   VIABOT_JOBS        parallel build jobs (default: nproc)
#   VIABOT_TEST_JOBS   parallel ctest jobs (default: 2, the machine's cores)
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
  grep -v -E '^ *[0-9]+/[0-9]+ Test +#[0-9]+: .* Passed ' "$dir/ctest.log" \
    | grep -v -E '^(Test project|Internal ctest changing| *Start +[0-9]+:)' || true
  return "$status"
}

# Stage: the Release build and the full test suite.
release_tests() {
  configure_and_build "$build" -DCMAKE_BUILD_TYPE=Release
  run_ctest "$build"
}

# Each stage is a function that returns non-zero on failure; later stages
# (the sanitizer build, bounded fuzz runs) are added here, each behind its own
# switch once it exists.
main() {
  bootstrap
  release_tests
}

main "$@"
