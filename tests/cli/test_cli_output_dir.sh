# Output folder safety through the program (issue 4 §5): a non-empty folder
# no viabot run made is refused unless --force, and left untouched; a rerun
# into viabot's own folder replaces the run; nothing is ever written outside
# the folder, not even through a symbolic link planted in it.
source "$(dirname "$0")/lib.sh"
scenario="$work/short.yaml"
long_scenario "$scenario" 2
mkdir -p "$work/tree/foreign" "$work/tree/cwd"
echo "precious" >"$work/tree/foreign/notes.txt"
echo "outside" >"$work/tree/victim.txt"
cd "$work/tree/cwd"

# A foreign non-empty folder: refused, exit 2, the message says --force; its
# content is untouched and no summary appears.
before="$(tree_listing "$work/tree")"
run_viabot foreign run "$scenario" --out "$work/tree/foreign" -q
expect_status foreign 2
expect_stderr foreign 'force'
expect_stderr foreign 'foreign'
[[ "$(tree_listing "$work/tree")" == "$before" ]] || fail "a refused run changed files: $(diff <(echo "$before") <(tree_listing "$work/tree"))"

# With --force it writes, keeps the foreign file, marks the folder, and a
# symlink planted at an output name is replaced, not written through.
ln -s ../victim.txt "$work/tree/foreign/trajectory.csv"
run_viabot forced run "$scenario" --out "$work/tree/foreign" --force -q
expect_status forced 0
[[ -f "$work/tree/foreign/summary.json" ]] || fail "--force: no summary.json"
[[ "$(cat "$work/tree/foreign/notes.txt")" == precious ]] || fail "--force: the foreign notes.txt changed"
[[ "$(cat "$work/tree/victim.txt")" == outside ]] || fail "a run wrote through a symbolic link to a file outside its folder"
[[ -L "$work/tree/foreign/trajectory.csv" ]] && fail "the planted symbolic link is still there"
[[ -e "$work/tree/foreign/.viabot-run" ]] || fail "--force: the folder is not marked as viabot's"
pass

# A new folder, then a rerun into it: accepted without --force, and only the
# folder changed (nothing in the working directory or next to the folder).
before="$(tree_listing "$work/tree" | grep -v -E '^\./own( |/)|^\. ')"
run_viabot first run "$scenario" --out "$work/tree/own" -q --plot
expect_status first 0
[[ -f "$work/tree/own/plot.png" ]] || fail "first run: no plot.png"
old_summary="$(cat "$work/tree/own/summary.json")"
run_viabot rerun run "$scenario" --out "$work/tree/own" -q
expect_status rerun 0
[[ -e "$work/tree/own/plot.png" ]] && fail "rerun: a stale plot.png of an older run survived"
[[ -f "$work/tree/own/summary.json" ]] || fail "rerun: no summary.json"
after="$(tree_listing "$work/tree" | grep -v -E '^\./own( |/)|^\. ')"
[[ "$before" == "$after" ]] || fail "files changed outside the output folder: $(diff <(echo "$before") <(echo "$after"))"
extra="$(ls -A "$work/tree/own" | grep -v -x -E '\.viabot-run|trajectory\.csv|events\.csv|sets\.json|summary\.json' || true)"
[[ -z "$extra" ]] || fail "unexpected files in the output folder: $extra"

# A rerun deletes the old summary.json before it writes anything else: stop
# a long rerun as soon as its first temporary exists; the old summary (and the
# old trajectory) must already be gone.
long_scenario "$work/long.yaml"
[[ -n "$old_summary" ]] || fail "first run wrote an empty summary"
"$viabot" run "$work/long.yaml" --out "$work/tree/own" -q >/dev/null 2>&1 &
pid=$!
background_pids="$pid"
tmp_exists() { compgen -G "$work/tree/own/.trajectory.csv.viabot-tmp-*" >/dev/null; }
if wait_for 60 tmp_exists; then
  kill -KILL "$pid"
  wait "$pid" 2>/dev/null
  expect_no_complete_run "$work/tree/own" "rerun stopped midway"
else
  fail "rerun: no temporary trajectory appeared within 60 s"
  kill -KILL "$pid"
fi
background_pids=""

# `replay --out FILE` replaces only a replay viabot wrote: a user's file of
# that name is refused, untouched, unless --force.
run_viabot replay_run run "$scenario" --out "$work/tree/replayed" -q
expect_status replay_run 0
echo "my own page" >"$work/tree/page.html"
run_viabot replay_foreign replay "$work/tree/replayed" --out "$work/tree/page.html" -q
expect_status replay_foreign 2
expect_stderr replay_foreign "page\.html' exists and is not a replay viabot wrote"
[[ "$(cat "$work/tree/page.html")" == "my own page" ]] || fail "replay --out overwrote a user's file"
run_viabot replay_forced replay "$work/tree/replayed" --out "$work/tree/page.html" --force -q
expect_status replay_forced 0
run_viabot replay_again replay "$work/tree/replayed" --out "$work/tree/page.html" -q
expect_status replay_again 0
grep -q 'content="viabot replay"' "$work/tree/page.html" && pass || fail "replay --out --force wrote no replay"
finish
