#!/usr/bin/env bash
# The one build-folder convention (scripts/build-config.sh): a new folder is configured with
# Ninja, and a folder configured earlier with another generator (as scripts/reproduce.sh did
# before the convention) is configured again without a generator clash, keeping its generator.
# Configure steps only (no compilation). Usage: build_folder.sh SOURCE_DIR WORK_DIR
set -euo pipefail
source_dir=$1
work=$2
rm -rf "$work"
mkdir -p "$work"
cd "$source_dir"
STANDOFF_CCACHE=0 source scripts/build-config.sh
options=(-DSTANDOFF_BUILD_TESTS=OFF -DSTANDOFF_BUILD_BENCHMARKS=OFF -DSTANDOFF_BUILD_PYTHON=OFF)
generator_of() { sed -n 's/^CMAKE_GENERATOR:INTERNAL=//p' "$1/CMakeCache.txt"; }

standoff_configure "$work/new" "${options[@]}" >"$work/new.log" 2>&1 || { cat "$work/new.log"; exit 1; }
[[ $(generator_of "$work/new") == Ninja ]] || { echo "a new folder is not Ninja: $(generator_of "$work/new")"; exit 1; }

cmake -S . -B "$work/old" -G "Unix Makefiles" -DCMAKE_BUILD_TYPE=Release "${options[@]}" >"$work/old.log" 2>&1 \
  || { cat "$work/old.log"; exit 1; }
# What reproduce.sh then test.sh do to one folder: configure it again, twice, with their options.
standoff_configure "$work/old" "${options[@]}" >>"$work/old.log" 2>&1 || { cat "$work/old.log"; exit 1; }
standoff_configure "$work/old" "${options[@]}" -DSTANDOFF_BUILD_UNIT_TESTS=ON >>"$work/old.log" 2>&1 \
  || { cat "$work/old.log"; exit 1; }
[[ $(generator_of "$work/old") == "Unix Makefiles" ]] || { echo "the old folder changed generator"; exit 1; }
# The scripts configure through the convention, never with a generator of their own.
if grep -nE 'cmake -S \. -B build( |$)' scripts/reproduce.sh scripts/build.sh scripts/test.sh; then
  echo "a script configures 'build' outside scripts/build-config.sh"
  exit 1
fi
echo "build folder convention: ok"
