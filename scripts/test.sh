#!/usr/bin/env bash
# Sets up a fresh Debian machine and runs every test standoff has:
#   1. the release build (warnings are errors): GoogleTest suite, the find_package consumer,
#      and the pytest suite of the Python package;
#   2. the same GoogleTest suite built with AddressSanitizer and UndefinedBehaviorSanitizer.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
jobs=$(nproc)

echo "== release build (warnings as errors)" >&2
bash scripts/build.sh build -DSTANDOFF_WARNINGS_AS_ERRORS=ON
ctest --test-dir build --output-on-failure --parallel "$jobs"
if compgen -G "python/tests/test_*.py" >/dev/null; then
  echo "== pytest" >&2
  PYTHONPATH="$PWD/build/python" /usr/bin/python3 -m pytest -q python/tests
fi

echo "== sanitizer build (ASan + UBSan)" >&2
# -O1 -g1: sanitizer builds compile much faster than -O2 -g and still catch what they catch.
bash scripts/build.sh build-sanitize -DCMAKE_BUILD_TYPE=Debug -DCMAKE_CXX_FLAGS_DEBUG="-O1 -g1" -DSTANDOFF_SANITIZE=ON \
  -DSTANDOFF_WARNINGS_AS_ERRORS=ON -DSTANDOFF_BUILD_BENCHMARKS=OFF -DSTANDOFF_BUILD_PYTHON=OFF
ASAN_OPTIONS=detect_leaks=1 UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 \
  ctest --test-dir build-sanitize --output-on-failure --parallel "$jobs" -L unit
echo "== all tests passed" >&2
