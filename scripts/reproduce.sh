#!/usr/bin/env bash
# Sets up a fresh Debian machine, builds standoff and reproduces the paper: every figure and
# table as CSV + JSON + PNG + SVG, and the report, in OUT (default: out/paper).
# Usage: scripts/reproduce.sh [OUT]
set -euo pipefail
cd "$(dirname "$0")/.."
out=${1:-out/paper}
bash scripts/setup.sh
bash scripts/build.sh build
./build/standoff reproduce --out "$out"
echo "report: $out/report.html (and $out/report.md)" >&2
