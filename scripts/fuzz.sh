#!/usr/bin/env bash
# Builds the libFuzzer harnesses (Clang, ASan + UBSan; fuzz/CMakeLists.txt) and runs each for a
# bounded time.
# Usage: scripts/fuzz.sh [SECONDS] [BUILD_DIR] [HARNESS...]   (defaults: 60 s, build-fuzz, all)
#   The longer run, an hour of the scenario fuzzer that also simulates each parsed scenario:
#     STANDOFF_FUZZ_SIMULATE=1 scripts/fuzz.sh 3600 build-fuzz scenario
#   * seeds: fuzz/seeds.py (examples/, the test fixtures) and fuzz/regression/NAME/;
#   * the growing corpus is kept in BUILD_DIR/fuzz-corpus/NAME (reused by the next run);
#   * a crash, leak, timeout (> 1 s), out-of-memory or contract violation is written to
#     BUILD_DIR/fuzz-artifacts/NAME/ and the script fails; once the bug is fixed, copy the file
#     into fuzz/regression/NAME/, and tests/fuzz replays it in every build from then on;
#   * a run that has fewer than STANDOFF_FUZZ_MIN_EXECUTIONS executions (default 100000) after
#     SECONDS goes on until it has them; if it has not after STANDOFF_FUZZ_MAX_SECONDS (default
#     3 x SECONDS) it fails: the run was too short to mean anything.
# Prints "fuzz_NAME: N executions in S s (R exec/s)" per harness; exit status 1 if any failed.
# With STANDOFF_FUZZ_COUNTS=FILE it also writes "<harnesses passed> <harnesses failed>" there.
set -euo pipefail
cd "$(dirname "$0")/.."
seconds=${1:-60}
build_dir=${2:-build-fuzz}
shift $(( $# < 2 ? $# : 2 ))
min_executions=${STANDOFF_FUZZ_MIN_EXECUTIONS:-100000}
max_seconds=${STANDOFF_FUZZ_MAX_SECONDS:-$((3 * seconds))}

if [[ ! -f "$build_dir/CMakeCache.txt" ]]; then
  launcher=()
  command -v ccache >/dev/null && launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache)
  CC=clang CXX=clang++ cmake -S . -B "$build_dir" -G Ninja -DSTANDOFF_FUZZ=ON \
    -DCMAKE_BUILD_TYPE=Debug -DCMAKE_CXX_FLAGS_DEBUG="-O1 -g1" "${launcher[@]}" \
    -DSTANDOFF_BUILD_BENCHMARKS=OFF -DSTANDOFF_BUILD_PYTHON=OFF -DSTANDOFF_BUILD_TESTS=OFF \
    -DPython3_EXECUTABLE=/usr/bin/python3 >/dev/null
fi
harnesses=("$@")
if ((${#harnesses[@]} == 0)); then
  mapfile -t harnesses <"$build_dir/fuzz/harnesses.txt"
fi
cmake --build "$build_dir" --parallel "$(nproc)" --target "${harnesses[@]/#/fuzz_}"

failed=0
passed=0
failures=0
for name in "${harnesses[@]}"; do
  work=$build_dir/fuzz-work/$name
  rm -rf "$work"
  mkdir -p "$work/seeds" "$build_dir/fuzz-corpus/$name" "$build_dir/fuzz-artifacts/$name"
  /usr/bin/python3 fuzz/seeds.py "$name" . "$work/seeds" 2>/dev/null
  log=$work/fuzz.log
  status=0
  executions=0
  started=$SECONDS
  # -timeout=1: an input running longer than 1 s is a hang. -rss_limit_mb: the default 2 GB,
  # said explicitly. -print_final_stats: the execution count. A run shorter than
  # min_executions goes on (from the grown corpus) until it has them or max_seconds have passed.
  for attempt in first more; do
    if [[ $attempt == first ]]; then
      limits=(-max_total_time="$seconds")
    else
      ((status == 0 && executions < min_executions)) || break
      left=$((max_seconds - (SECONDS - started)))
      ((left > 0)) || break
      limits=(-max_total_time="$left" -runs=$((min_executions - executions)))
    fi
    ASAN_OPTIONS=detect_leaks=1:allocator_may_return_null=0 \
    UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 \
      "$build_dir/fuzz/fuzz_$name" "${limits[@]}" -timeout=1 -rss_limit_mb=2048 \
        -max_len=4096 -print_final_stats=1 -dict="fuzz/$name.dict" \
        -artifact_prefix="$build_dir/fuzz-artifacts/$name/" \
        "$build_dir/fuzz-corpus/$name" "$work/seeds" >>"$log" 2>&1 || status=$?
    done_now=$(sed -n 's/^stat::number_of_executed_units: *//p' "$log" | tail -1)
    executions=$((executions + ${done_now:-0}))
  done
  elapsed=$((SECONDS - started))
  rate=$((executions / (elapsed > 0 ? elapsed : 1)))
  if ((status != 0)); then
    grep -E "contract violated|ERROR: |SUMMARY: |Test unit written|runtime error" "$log" >&2 ||
      tail -30 "$log" >&2
    echo "fuzz_$name: FAILED after $executions executions (log: $log)" >&2
    failed=1
  elif ((executions < min_executions)); then
    echo "fuzz_$name: only $executions executions in $elapsed s ($rate exec/s)," \
         "fewer than $min_executions (log: $log)" >&2
    failed=1
  else
    echo "fuzz_$name: $executions executions in $elapsed s ($rate exec/s), no failure" >&2
    passed=$((passed + 1))
    continue
  fi
  failures=$((failures + 1))
done
if [[ -n ${STANDOFF_FUZZ_COUNTS:-} ]]; then echo "$passed $failures" >"$STANDOFF_FUZZ_COUNTS"; fi
exit "$failed"
