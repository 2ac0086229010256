#!/usr/bin/env bash
# Sets up a fresh Debian machine and runs standoff's tests. Two tiers:
#
#   bash scripts/test.sh          the README's test command (measured times: docs/testing.md):
#     release (GCC, Ninja, -O3, warnings are errors; the `build` folder of scripts/build-config.sh):
#             the library, the CLI, the Python module and one GoogleTest executable per module;
#             every unit, property and fuzz-regression test (CTest, label unit), beside the
#             integration tests (the find_package consumer, pip install) and the pytest suite.
#   bash scripts/test.sh --full   what CI runs (.ci/run): all of the above, and
#     bench     the Google Benchmark programs (compiled, not run) in the same release folder;
#     sanitize  (GCC, Ninja, ASan + UBSan, -O1, warnings are errors): the library, the CLI and one
#               GoogleTest executable per module; the unit, property, MPI and fuzz-regression tests;
#     fuzz      (Clang, libFuzzer, ASan + UBSan): the library and the harnesses; each fuzzer for
#               STANDOFF_FUZZ_SECONDS (default 60 s, scripts/fuzz.sh), beside the sanitizer tests;
#     web       (emscripten): the explorer's WebAssembly build and its headless-Chromium test
#               (scripts/test-web.sh), beside the sanitizer build.
# Prints each phase's wall time and ends with one line, "N passed, M failed", counting CTest
# tests (every build), pytest tests, the browser test's checks and fuzzers (a build that fails
# counts as one failure); the exit status is non-zero when M > 0. Logs and JUnit files are in
# build-results/.
#
# A new phase is one line: `phase NAME COMMAND...` runs in the foreground, `phase_background
# NAME COMMAND...` beside what follows (wait_phases collects them), e.g. a browser test beside
# the sanitizer build. A phase's tests are counted from the JUnit files "$results/NAME*.xml" and
# from "$results/NAME.counts" ("<passed> <failed>"); a phase with neither counts as one test; a
# build (setup, NAME_configure, NAME_build) counts only when it fails.
set -uo pipefail
cd "$(dirname "$0")/.."
full=0
case ${1:-} in
  --full) full=1 ;;
  "") ;;
  -h | --help) sed -n '2,20p' "$0" | sed 's/^# \{0,1\}//'; exit 0 ;;
  *) echo "test.sh: unknown argument '$1': expected nothing or --full" >&2; exit 2 ;;
esac
jobs=$(nproc)
source scripts/build-config.sh
export STANDOFF_FUZZ_SECONDS=${STANDOFF_FUZZ_SECONDS:-60}
results=$PWD/build-results
rm -rf "$results"
mkdir -p "$results"
start_all=$SECONDS

# ---- the phase runner ------------------------------------------------------------------------
# Each phase leaves $results/NAME.status ("<exit status> <seconds>") and $results/NAME.log.
run_phase() {
  local name=$1
  shift
  local start=$SECONDS status=0
  "$@" >"$results/$name.log" 2>&1 || status=$?
  echo "$status $((SECONDS - start))" >"$results/$name.status"
  if ((status == 0)); then
    echo "== $name: ok ($((SECONDS - start)) s)" >&2
  else
    echo "== $name: FAILED (exit $status, $((SECONDS - start)) s; log $results/$name.log)" >&2
    tail -25 "$results/$name.log" | sed "s/^/   $name| /" >&2
  fi
  return "$status"
}
phase() { echo "== $1 ..." >&2; run_phase "$@"; }
background=()
phase_background() {
  echo "== $1 (in the background) ..." >&2
  run_phase "$@" &
  background+=($!)
}
wait_phases() {
  local pid
  for pid in "${background[@]}"; do wait "$pid"; done
  background=()
}
phase_ok() { [[ -f "$results/$1.status" ]] && [[ $(cut -d' ' -f1 "$results/$1.status") == 0 ]]; }

# "<passed> <failed>" of a JUnit file (CTest or pytest).
junit_counts() {
  /usr/bin/python3 - "$1" <<'PY'
import sys, xml.etree.ElementTree as ET
try:
    root = ET.parse(sys.argv[1]).getroot()
except (OSError, ET.ParseError):
    print("0 0"); sys.exit()
suites = [root] if root.tag == "testsuite" else root.findall("testsuite")
total = sum(int(s.get("tests", 0)) for s in suites)
bad = sum(int(s.get("failures", 0)) + int(s.get("errors", 0)) for s in suites)
skipped = sum(int(s.get("skipped", 0) or 0) for s in suites)
print(total - bad - skipped, bad)
PY
}

# ---- the phases ------------------------------------------------------------------------------
# A compiler cache when one is installed (STANDOFF_CCACHE=0 turns it off; scripts/build-config.sh):
# a fresh CI machine has none, so this changes nothing there; on a developer machine a second run
# rebuilds almost nothing.
launcher=("${standoff_launcher[@]}")
# The release folder of every script (scripts/build-config.sh); the benchmarks only in --full.
release_configure() {
  standoff_configure build -DSTANDOFF_BUILD_UNIT_TESTS=ON -DSTANDOFF_BUILD_BENCHMARKS=$( ((full)) && echo ON || echo OFF)
}
# -O1 -g1: sanitizer builds compile much faster than -O2 -g and still catch what they catch.
sanitize_configure() {
  cmake -S . -B build-sanitize -G Ninja "${launcher[@]}" -DCMAKE_BUILD_TYPE=Debug -DCMAKE_CXX_FLAGS_DEBUG="-O1 -g1" \
    -DSTANDOFF_SANITIZE=ON -DSTANDOFF_WARNINGS_AS_ERRORS=ON -DSTANDOFF_BUILD_BENCHMARKS=OFF \
    -DSTANDOFF_BUILD_PYTHON=OFF -DPython3_EXECUTABLE=/usr/bin/python3
}
# The libFuzzer build (Clang, ASan + UBSan): the library and the harnesses only.
fuzz_configure() {
  CC=clang CXX=clang++ cmake -S . -B build-fuzz -G Ninja "${launcher[@]}" -DSTANDOFF_FUZZ=ON \
    -DCMAKE_BUILD_TYPE=Debug -DCMAKE_CXX_FLAGS_DEBUG="-O1 -g1" -DSTANDOFF_BUILD_TESTS=OFF \
    -DSTANDOFF_BUILD_BENCHMARKS=OFF -DSTANDOFF_BUILD_PYTHON=OFF -DPython3_EXECUTABLE=/usr/bin/python3
}
release_tests() {  # the integration tests, then pytest against the release module
  local status=0
  ctest --test-dir build --output-on-failure -L integration \
    --output-junit "$results/release_tests-ctest.xml" || status=1
  # The default tier leaves out the checks on the full-size reproduce (marker full_size,
  # python/tests/test_verdicts.py); --full runs every test.
  local selection=()
  ((full)) || selection=(-m "not full_size")
  PYTHONPATH="$PWD/build/python" /usr/bin/python3 -m pytest -q -p no:cacheprovider python/tests \
    "${selection[@]}" --junitxml="$results/release_tests-pytest.xml" || status=1
  return "$status"
}
web_test() {  # "web: N passed, M failed" -> web.counts
  local status=0 summary
  summary=$(STANDOFF_CLI="$PWD/build/standoff" bash scripts/test-web.sh) || status=$?
  echo "$summary"
  if [[ $summary =~ ^web:\ ([0-9]+)\ passed,\ ([0-9]+)\ failed ]]; then
    echo "${BASH_REMATCH[1]} ${BASH_REMATCH[2]}" >"$results/web.counts"
  fi
  return "$status"
}
sanitize_ctest() {
  ASAN_OPTIONS=detect_leaks=1 UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 \
    ctest --test-dir build-sanitize --output-on-failure --parallel "$jobs" -L unit \
    --output-junit "$results/sanitize_ctest.xml"
}

release_ctest() {  # every unit, property and fuzz-regression test against the release build
  ctest --test-dir build --output-on-failure --parallel "$jobs" -L unit \
    --output-junit "$results/release_ctest.xml"
}

# Clang, libFuzzer, emscripten, chromium and npm only for --full (scripts/setup.sh).
setup_scope=()
((full)) || setup_scope=(--product)
phase setup bash scripts/setup.sh "${setup_scope[@]}" || { echo "0 passed, 1 failed"; exit 1; }
phase release_configure release_configure &&
  phase release_build cmake --build build --parallel "$jobs"
if phase_ok release_build; then
  # The integration tests and pytest (pip and the consumer build little) beside the unit tests,
  # and, in --full, beside the browser test and the sanitizer build.
  phase_background release_tests release_tests
  if ((full)); then
    phase_background web web_test
  else
    phase release_ctest release_ctest
  fi
fi
if ((full)); then
  # The release unit tests beside the sanitizer build (both builds' tests run).
  if phase_ok release_build; then phase_background release_ctest release_ctest; fi
  phase sanitize_configure sanitize_configure &&
    phase sanitize_build cmake --build build-sanitize --parallel "$jobs"
  phase fuzz_configure fuzz_configure &&
    phase fuzz_build cmake --build build-fuzz --parallel "$jobs" --target standoff_fuzzers
  # The fuzzers (one core) beside the sanitizer tests.
  if phase_ok fuzz_build; then
    STANDOFF_FUZZ_COUNTS="$results/fuzz.counts" \
      phase_background fuzz bash scripts/fuzz.sh "$STANDOFF_FUZZ_SECONDS" build-fuzz
  fi
  if phase_ok sanitize_build; then phase sanitize_ctest sanitize_ctest; fi
fi
wait_phases

# ---- the summary -----------------------------------------------------------------------------
passed=0
failed=0
table=""
for status_file in "$results"/*.status; do
  name=$(basename "$status_file" .status)
  read -r status seconds <"$status_file"
  table+=$(printf '\n  %-20s %5d s  %s' "$name" "$seconds" "$( ((status == 0)) && echo ok || echo FAILED)")
  case $name in
    setup | *_configure | *_build) ((status == 0)) || failed=$((failed + 1)); continue ;;
  esac
  phase_passed=0 phase_failed=0
  for counts in "$results/$name"*.xml "$results/$name.counts"; do
    [[ -f $counts ]] || continue
    if [[ $counts == *.xml ]]; then
      read -r p f <<<"$(junit_counts "$counts")"
    else
      read -r p f <"$counts"
    fi
    phase_passed=$((phase_passed + p)) phase_failed=$((phase_failed + f))
  done
  # A failed phase whose counted tests all passed (a crash, a build step inside it): one failure.
  ((status != 0 && phase_failed == 0)) && phase_failed=1
  ((status == 0 && phase_passed + phase_failed == 0)) && phase_passed=1
  passed=$((passed + phase_passed)) failed=$((failed + phase_failed))
done
if [[ -f "$results/fuzz.log" ]]; then grep -E '^fuzz_' "$results/fuzz.log" | sed 's/^/== /' >&2; fi
echo "== phase times:$table" >&2
echo "== total: $((SECONDS - start_all)) s" >&2
echo "$passed passed, $failed failed"
((failed == 0))
