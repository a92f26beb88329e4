#!/usr/bin/env bash
# Installs what hsm needs on Debian 12, then configures and builds a Release tree.
#   bash setup.sh                 -> ./build
#   BUILD_DIR=/tmp/b bash setup.sh -> /tmp/b
# apt is skipped when every package is already installed, so on a prepared
# machine this works offline and costs only the (incremental) build.
set -euo pipefail

cd "$(dirname "${BASH_SOURCE[0]}")"
BUILD_DIR="${BUILD_DIR:-build}"

# The libraries (Simbody 3.7, Eigen, TinyXML-2, GoogleTest, Google Benchmark,
# CLI11) and the tools. make is named explicitly: cmake only recommends it.
packages=(libsimbody-dev libeigen3-dev libtinyxml2-dev libgtest-dev libbenchmark-dev libcli11-dev nlohmann-json3-dev
          cmake make g++)
# The run report (docs/report.md): Node.js and npm bundle its page from report/ (three.js, uPlot, from
# the npm registry); the test suite opens reports in headless Chromium, and shows a run in
# Simbody's Visualizer under a virtual X display (Xvfb). A Node.js that did not come
# from Debian (NodeSource's package bundles npm) is used as it is: asking apt for npm would fight it.
packages+=(chromium xvfb xauth)
if ! command -v node >/dev/null || ! command -v npm >/dev/null; then
  packages+=(nodejs npm)
fi

missing=()
for p in "${packages[@]}"; do
  if ! dpkg -s "$p" 2>/dev/null | grep -q '^Status: install ok installed'; then
    missing+=("$p")
  fi
done

if ((${#missing[@]})); then
  echo "setup.sh: installing ${missing[*]}"
  sudo=()
  if [ "$(id -u)" -ne 0 ]; then
    command -v sudo >/dev/null || { echo "setup.sh: need root (or sudo) to install: ${missing[*]}" >&2; exit 1; }
    sudo=(sudo)
  fi
  export DEBIAN_FRONTEND=noninteractive
  "${sudo[@]}" apt-get update
  "${sudo[@]}" apt-get install -y "${packages[@]}"
else
  echo "setup.sh: all Debian packages already installed"
fi

# The report page's npm packages, exactly as report/package-lock.json pins them (skipped when
# they were installed from this very lock file).
if ! cmp -s report/package-lock.json report/node_modules/.hsm-installed-lock.json 2>/dev/null; then
  echo "setup.sh: installing the report page's npm packages (report/package-lock.json)"
  # No install scripts: esbuild's only fetches the platform binary that npm already installs as
  # its optional dependency, and nothing else needs one.
  (cd report && npm ci --ignore-scripts --no-audit --no-fund && cp package-lock.json node_modules/.hsm-installed-lock.json)
fi

# Release = -O2/-O3; the top-level CMakeLists strips -DNDEBUG (Debian's
# Simbody 3.7 must not be used from code compiled with NDEBUG).
cmake -S . -B "$BUILD_DIR" -DCMAKE_BUILD_TYPE=Release
cmake --build "$BUILD_DIR" -j2
