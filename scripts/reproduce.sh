#!/usr/bin/env bash
# Sets up a fresh Debian machine, builds standoff and reproduces the paper: every figure and
# table as CSV + JSON + PNG + SVG, and the report, in OUT (default: out/paper).
# Usage: scripts/reproduce.sh [OUT]
#
# Builds only what the reproduction runs: the library, the `standoff` command and the Python
# module (not the test programs or benchmarks). The build folder is the one every script uses
# (`build`, scripts/build-config.sh), so a later `scripts/test.sh` reuses these objects.
set -euo pipefail
cd "$(dirname "$0")/.."
out=${1:-out/paper}
bash scripts/setup.sh --product
source scripts/build-config.sh
jobs=$(nproc)
standoff_configure build >/dev/null
# Targets: the CLI (pulls in the library and copies the Python package) and the compiled module.
targets=(standoff_cli _core)

# Up-front estimate from what is left to compile: the CPU seconds of these targets' translation
# units from scratch (446 CPU s measured with the unity build, docs/testing.md "Where the build
# time goes"), scaled by the share of compile steps still to do and divided over the cores (a
# busy machine takes longer).
full_build_cpu_s=450
all_steps=0
left_steps=0
while read -r object; do  # every compile step of the targets; "left" when its object is missing
  all_steps=$((all_steps + 1))
  [[ -f "build/$object" ]] || left_steps=$((left_steps + 1))
done < <(ninja -C build -t commands "${targets[@]}" 2>/dev/null | grep -- ' -c ' |
         sed -n 's/.* -o \([^ ]*\) .*/\1/p')
if ((all_steps > 0 && left_steps > 0)); then
  estimate_s=$((full_build_cpu_s * left_steps / all_steps / jobs + 10))
  echo "reproduce: building the library, the standoff command and the Python module" \
    "(${left_steps} of ${all_steps} files to compile, ${jobs} job(s)): about" \
    "$(((estimate_s + 30) / 60)) min on an idle machine (load now: $(cut -d' ' -f1 /proc/loadavg))" >&2
fi
# The build tool prints its own progress ([17/46]) on the terminal.
start=$(date +%s)
cmake --build build --parallel "$jobs" --target "${targets[@]}"
echo "reproduce: build done in $(($(date +%s) - start)) s; computing the paper's artifacts" >&2
./build/standoff reproduce --out "$out"
echo "report: $out/report.html (and $out/report.md)" >&2
