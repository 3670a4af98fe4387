# Shared helpers of the CLI tests (sourced). Each test script is called by
# ctest as:  bash SCRIPT VIABOT_BINARY SOURCE_DIR
# and drives the built program like a user would, in its own temporary
# folder (removed at exit). A failed check prints what was expected and what
# happened, and the script exits 1 at the end; exit 77 means skipped.
set -uo pipefail

viabot="${1:?usage: SCRIPT VIABOT_BINARY SOURCE_DIR}"
src="${2:?usage: SCRIPT VIABOT_BINARY SOURCE_DIR}"
[[ -x "$viabot" ]] || { echo "not an executable: $viabot" >&2; exit 1; }
viabot="$(cd "$(dirname "$viabot")" && pwd)/$(basename "$viabot")"
src="$(cd "$src" && pwd)"
work="$(mktemp -d -t viabot-cli.XXXXXX)"
chmod 755 "$work"  # the unprivileged-user tests must reach it
failures=0
checks=0
cleanup() {
  # Kill any run a test left behind (by its PID), then remove the folder
  # (make read-only parts writable first).
  local p
  for p in ${background_pids:-}; do kill -KILL "$p" 2>/dev/null || true; done
  chmod -R u+w "$work" 2>/dev/null || true
  rm -rf "$work"
}
trap cleanup EXIT

fail() {
  echo "FAIL: $*" >&2
  failures=$((failures + 1))
}
pass() { checks=$((checks + 1)); }

# run_viabot NAME ARGS...: runs viabot, stores the exit status in $status and
# the output in $work/NAME.out / $work/NAME.err.
run_viabot() {
  local name="$1"
  shift
  status=0
  "$viabot" "$@" >"$work/$name.out" 2>"$work/$name.err" </dev/null || status=$?
}

# expect_status NAME WANT: the last run_viabot's status.
expect_status() {
  if [[ "$status" != "$2" ]]; then
    fail "$1: exit status $status, expected $2; stderr: $(head -c 600 "$work/$1.err")"
  else
    pass
  fi
}

# expect_stderr NAME REGEX (Perl syntax, the corpus's ECMAScript subset).
expect_stderr() {
  if grep -q -P -- "$2" "$work/$1.err"; then
    pass
  else
    fail "$1: stderr does not match /$2/: $(head -c 600 "$work/$1.err")"
  fi
}

# expect_no_complete_run DIR: nothing in DIR looks like a complete output:
# no summary.json, and no file of a run's under its final name other than
# the marker (only hidden temporaries may remain).
expect_no_complete_run() {
  local dir="$1" what="$2" f
  [[ -e "$dir/summary.json" ]] && fail "$what: $dir/summary.json exists"
  for f in trajectory.csv events.csv sets.json plot.png plot.svg replay.html trajectory.mat trajectory.json; do
    [[ -e "$dir/$f" ]] && fail "$what: $dir/$f exists under its final name"
  done
  pass
}

# tree_listing DIR: every path under DIR with its size and modification
# time, for "nothing changed outside" checks.
tree_listing() { (cd "$1" && find . -printf '%p %s %T@ %m\n' | LC_ALL=C sort); }

# long_scenario FILE [DURATION]: one unicycle in the Fig. 4 set for a long
# time (default 5000 s at dt 0.01: 500 001 samples, minutes of writing), so a
# run is certainly still going when the test stops it.
long_scenario() {
  cat >"$1" <<YAML
dt: 0.01
duration: ${2:-5000}
sets:
  arena: {polygon: {facets: 15, radius: 0.3}}
behaviors:
  elliptic: {set: arena, profile: {sum: [forward, turn_left]}}
robots:
  - name: robot
    model: {type: unicycle, v_max: 0.1, w_max: 1.0}
    start: [0.6, 0.4, 0.0]
    behavior: elliptic
YAML
}

# wait_for TIMEOUT_S COMMAND...: polls COMMAND every 20 ms until it succeeds;
# fails after TIMEOUT_S.
wait_for() {
  local limit=$(($1 * 50)) i=0
  shift
  until "$@"; do
    i=$((i + 1))
    ((i > limit)) && return 1
    sleep 0.02
  done
}

finish() {
  if ((failures > 0)); then
    echo "$failures check(s) failed, $checks passed" >&2
    exit 1
  fi
  echo "all $checks checks passed"
  exit 0
}
