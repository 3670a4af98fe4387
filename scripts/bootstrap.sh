#!/usr/bin/env bash
# Installs the Debian packages viabot needs to build, test and benchmark.
#
# Idempotent: it asks dpkg which packages are already installed and runs
# apt-get only for the missing ones (after one `apt-get update`). Nothing is
# downloaded from anywhere but Debian's archive. Works as root; otherwise
# uses sudo when it is available.
#
# Usage: scripts/bootstrap.sh           install what is missing
#        scripts/bootstrap.sh --check   only report what is missing (exit 1 if any)
set -euo pipefail

# The one list of build, test and tool dependencies. Add a package on its own
# line; a layer that needs a new library adds it here and nowhere else.
PACKAGES=(
  build-essential
  cmake
  pkg-config
  libeigen3-dev
  libyaml-cpp-dev
  libcli11-dev
  libcairo2-dev
  nlohmann-json3-dev
  libgtest-dev
  libgmock-dev
  libbenchmark-dev
  clang                 # sanitizer build and libFuzzer
  libclang-rt-14-dev    # clang's sanitizer and fuzzer runtimes
  valgrind              # scripts/callgrind_step.sh
  libmatio-dev          # viabot run --format mat (trajectory.mat)
  doxygen               # the `docs` target: API documentation from the headers
  python3-dev           # the Python module (python/): headers for /usr/bin/python3
  pybind11-dev
  python3-numpy
  python3-pytest        # tests/python, run by ctest
  python3-matplotlib    # examples/python
  libopenmpi-dev        # viabot sweep over MPI ranks (optional at build time)
  openmpi-bin           # mpirun, for the MPI sweep tests
  chromium              # tests/replay: the HTML replay in headless Chromium
)

check_only=0
case "${1:-}" in
  --check) check_only=1 ;;
  "") ;;
  *) echo "bootstrap.sh: unknown argument '$1' (allowed: --check)" >&2; exit 2 ;;
esac

# tests/replay drives Chromium with playwright-core from npm, installed into
# tests/replay/node_modules exactly as tests/replay/package-lock.json pins it
# (`npm ci`). No browser is downloaded: the test uses Debian's chromium.
replay_dir="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)/tests/replay"
replay_npm_current() {
  [[ -f "$replay_dir/node_modules/playwright-core/package.json" ]] &&
    node -e 'const w = require(process.argv[1]).dependencies["playwright-core"];
             const h = require(process.argv[2]).version;
             process.exit(w === h ? 0 : 1)' \
      "$replay_dir/package.json" "$replay_dir/node_modules/playwright-core/package.json" 2>/dev/null
}
if ! replay_npm_current; then
  if ((check_only)); then
    echo "bootstrap: missing npm packages in tests/replay (playwright-core)"
    exit 1
  fi
  if ! command -v npm >/dev/null 2>&1; then
    echo "bootstrap: npm is not installed; it is needed for tests/replay (Node.js >= 20)" >&2
    exit 1
  fi
  echo "bootstrap: npm ci in tests/replay (playwright-core)"
  if ! (cd "$replay_dir" && PLAYWRIGHT_SKIP_BROWSER_DOWNLOAD=1 npm ci --no-audit --no-fund --ignore-scripts \
          --loglevel=error </dev/null); then
    echo "bootstrap: npm ci in $replay_dir failed" >&2
    exit 1
  fi
fi

is_installed() {
  [[ "$(dpkg-query -W -f='${db:Status-Status}' "$1" 2>/dev/null || true)" == installed ]]
}

missing=()
for pkg in "${PACKAGES[@]}"; do
  is_installed "$pkg" || missing+=("$pkg")
done

if ((${#missing[@]} == 0)); then
  echo "bootstrap: all ${#PACKAGES[@]} packages present"
  exit 0
fi
if ((check_only)); then
  echo "bootstrap: missing packages: ${missing[*]}"
  exit 1
fi

if ((EUID == 0)); then
  as_root=()
elif command -v sudo >/dev/null 2>&1; then
  as_root=(sudo)
else
  echo "bootstrap: missing packages (${missing[*]}) and not root, and sudo is not available;" \
       "install them as root: apt-get install ${missing[*]}" >&2
  exit 1
fi

echo "bootstrap: installing ${missing[*]}"
log="$(mktemp -t viabot-bootstrap.XXXXXX)"
trap 'rm -f "$log"' EXIT
export DEBIAN_FRONTEND=noninteractive
run_apt() {
  if ! "${as_root[@]}" env DEBIAN_FRONTEND=noninteractive "$@" >"$log" 2>&1 </dev/null; then
    echo "bootstrap: '$*' failed; its output:" >&2
    tail -n 40 "$log" >&2
    exit 1
  fi
}
run_apt apt-get update -q
run_apt apt-get install -y -q --no-install-recommends "${missing[@]}"

still=()
for pkg in "${missing[@]}"; do
  is_installed "$pkg" || still+=("$pkg")
done
if ((${#still[@]})); then
  echo "bootstrap: apt-get finished but these are still not installed: ${still[*]}" >&2
  exit 1
fi
echo "bootstrap: installed ${#missing[@]} package(s)"
