#!/usr/bin/env bash
# Configures and builds standoff into BUILD_DIR (default: build), with the build-folder convention
# every script shares (scripts/build-config.sh: Release, Ninja, warnings as errors). Extra
# arguments go to cmake's configure step.
# Usage: scripts/build.sh [BUILD_DIR] [-DOPTION=VALUE ...]
set -euo pipefail
cd "$(dirname "$0")/.."
source scripts/build-config.sh
build_dir=${1:-build}
shift || true
standoff_configure "$build_dir" "$@" >/dev/null
cmake --build "$build_dir" --parallel "$(nproc)"
