#!/usr/bin/env bash
# The README's main job: the paper's first simulation (Fig. 4), one unicycle
# with the elliptic profile in the regular 15-gon of radius 0.3 m. Installs
# what is missing, builds the example program fig4_elliptic in Release and
# runs it; it prints where the robot entered the set and that it never left.
# Then runs the same scenario file with the viabot program and writes the plot
# to out/fig4/plot.png.
#
# Usage: scripts/run_fig4.sh [extra arguments for `viabot run`]
# Environment: VIABOT_BUILD_DIR (default build/), VIABOT_JOBS (default nproc),
# VIABOT_FIG4_OUT (default out/fig4).
set -euo pipefail

root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="${VIABOT_BUILD_DIR:-$root/build}"
jobs="${VIABOT_JOBS:-$(nproc)}"

"$root/scripts/bootstrap.sh" >/dev/null
mkdir -p "$build"
if ! cmake -S "$root" -B "$build" -DCMAKE_BUILD_TYPE=Release >"$build/configure.log" 2>&1; then
  cat "$build/configure.log" >&2
  echo "run_fig4.sh: configure failed" >&2
  exit 1
fi
if ! cmake --build "$build" --target fig4_elliptic viabot_cli -j "$jobs" >"$build/build-fig4.log" 2>&1; then
  grep -E -A3 'error|Error' "$build/build-fig4.log" >&2 || tail -n 40 "$build/build-fig4.log" >&2
  echo "run_fig4.sh: building fig4_elliptic failed (full log: $build/build-fig4.log)" >&2
  exit 1
fi
# The library alone: where the robot entered, and that it never left.
"$build/examples/fig4_elliptic"
# The viabot program: the same scenario from its file, with the plot.
out="${VIABOT_FIG4_OUT:-$root/out/fig4}"
"$build/bin/viabot" run "$root/scenarios/paper/fig4_elliptic.yaml" --out "$out" --plot "$@"
echo "plot: $out/plot.png (and plot.svg); trajectory: $out/trajectory.csv; summary: $out/summary.json"
