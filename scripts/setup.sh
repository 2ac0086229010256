#!/usr/bin/env bash
# Installs what standoff needs on a Debian 12 machine, from Debian's archive only.
# Idempotent: when everything is present it checks and returns in well under a second.
# Usage: scripts/setup.sh [--product]
#   (nothing)  everything: the product, its tests, and what `scripts/test.sh --full` adds
#              (Clang's sanitizers and libFuzzer; emscripten, chromium and npm for the browser
#              explorer and its test)
#   --product  only what builds and tests the product: the library, the CLI, the Python module,
#              their unit, integration and Python tests (scripts/reproduce.sh, scripts/test.sh)
set -euo pipefail
full=1
case ${1:-} in
  --product) full=0 ;;
  "") ;;
  *) echo "setup: unknown argument '$1': expected nothing or --product" >&2; exit 2 ;;
esac
packages=(
  build-essential cmake pkg-config git ninja-build
  libeigen3-dev libcli11-dev libtomlplusplus-dev nlohmann-json3-dev libfmt-dev
  googletest libgtest-dev libgmock-dev libbenchmark-dev
  pybind11-dev python3-dev python3-numpy python3-matplotlib python3-pytest
  python3-pip python3-venv python3-setuptools
  libsqlite3-dev libopenmpi-dev openmpi-bin
  libgeographiclib-dev  # [site]: WGS-84 and the local east-north-up frame
  libgdal-dev gdal-bin  # [terrain]: elevation rasters in any format and CRS GDAL reads
  # Tests: GDAL makes the terrain tests' rasters and reads the map files (GeoJSON, KML) back;
  # pyproj is the independent conversion of [site] positions.
  python3-gdal python3-pyproj
  # NLopt: the SLSQP/MMA optimiser of `standoff optimize` (docs/optimum.md); optional at build time
  libnlopt-dev libnlopt-cxx-dev
)
# scripts/test.sh --full: Clang's sanitizers and libFuzzer; the browser explorer (web/,
# scripts/test-web.sh): emscripten compiles the library to WebAssembly, its optimizer needs
# node's acorn parser, chromium runs the browser test, npm installs the page's packages.
web=$full
if ((full)); then packages+=(clang libfuzzer-14-dev emscripten node-acorn chromium); fi
missing=()
for package in "${packages[@]}"; do
  status=$(dpkg-query -W -f='${Status}' "$package" 2>/dev/null || true)
  [[ "$status" == "install ok installed" ]] || missing+=("$package")
done
# npm (with node) only when no npm is on PATH: a node from another source (e.g. nodesource)
# brings its own npm, which Debian's npm package would conflict with.
if [[ $web != 0 ]]; then command -v npm >/dev/null || missing+=(npm); fi

# The explorer's npm packages (uPlot, puppeteer-core), at the versions web/package-lock.json pins.
install_npm_packages() {
  [[ $web != 0 ]] || return 0
  local web_dir
  web_dir="$(cd "$(dirname "$0")/.." && pwd)/web"
  if [[ -f "$web_dir/package-lock.json" ]] && command -v npm >/dev/null &&
     [[ ! -f "$web_dir/node_modules/.package-lock.json" || "$web_dir/package-lock.json" -nt "$web_dir/node_modules/.package-lock.json" ]]; then
    echo "setup: npm ci in web/ (uPlot, puppeteer-core)" >&2
    (cd "$web_dir" && npm ci --no-audit --no-fund --loglevel=error) \
      || echo "setup: npm ci failed in web/; the browser explorer's test will be skipped" >&2
  fi
}
if ((${#missing[@]} == 0)); then
  install_npm_packages
  exit 0
fi
echo "setup: installing ${missing[*]}" >&2
sudo_cmd=()
if [[ $(id -u) -ne 0 ]]; then
  if ! command -v sudo >/dev/null; then
    echo "setup: missing packages (${missing[*]}) and not root, and sudo is not installed;" \
         "run this script as root or install them with apt-get" >&2
    exit 1
  fi
  sudo_cmd=(sudo)
fi
export DEBIAN_FRONTEND=noninteractive
if ! "${sudo_cmd[@]}" apt-get install -y -q --no-install-recommends "${missing[@]}" >/tmp/standoff-apt.log 2>&1; then
  "${sudo_cmd[@]}" apt-get update -q >>/tmp/standoff-apt.log 2>&1
  "${sudo_cmd[@]}" apt-get install -y -q --no-install-recommends "${missing[@]}" >>/tmp/standoff-apt.log 2>&1 \
    || { echo "setup: apt-get failed; see /tmp/standoff-apt.log" >&2; tail -20 /tmp/standoff-apt.log >&2; exit 1; }
fi
install_npm_packages
