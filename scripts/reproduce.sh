#!/usr/bin/env bash
# Sets up a fresh Debian machine, builds standoff and reproduces the paper: every figure and
# table as CSV + JSON + PNG + SVG, and the report, in OUT (default: out/paper).
# Usage: scripts/reproduce.sh [OUT]
#
# Builds only what the reproduction runs: the library, the `standoff` command and the Python
# module (not the test programs or benchmarks; scripts/test.sh builds everything). The build
# tree is the same `build` folder scripts/test.sh uses, so a later test run reuses these objects.
set -euo pipefail
cd "$(dirname "$0")/.."
out=${1:-out/paper}
STANDOFF_SKIP_NPM=1 bash scripts/setup.sh  # no npm ci: the web page is not built here
jobs=$(nproc)
# Up-front estimate: about 10 core-minutes for these targets from scratch (the issue's full first
# run, tests and benchmarks included, was about 12 minutes on 2 cores, half of it tests).
estimate=$(( (10 + jobs - 1) / jobs ))
echo "reproduce: building the library, the standoff command and the Python module (no tests," \
  "no benchmarks) with ${jobs} job(s): about ${estimate} min from scratch on an idle machine," \
  "longer on a busy one; a rebuild compiles only what changed" >&2
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release -DPython3_EXECUTABLE=/usr/bin/python3 >/dev/null
# Targets: the CLI (pulls in the library and copies the Python package) and the compiled module.
targets=(standoff_cli _core)
# The build tool prints its own progress ([ 42%] or [17/46]) on the terminal.
start=$(date +%s)
cmake --build build --parallel "$jobs" --target "${targets[@]}"
echo "reproduce: build done in $(( $(date +%s) - start )) s; computing the paper's artifacts" >&2
./build/standoff reproduce --out "$out"
echo "report: $out/report.html (and $out/report.md)" >&2
