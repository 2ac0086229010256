#!/usr/bin/env bash
# The browser explorer's test: builds the WebAssembly module and the page (scripts/build-web.sh),
# installs the npm packages (npm ci in web/), and drives the page in headless Chromium with
# puppeteer-core (web/tests/explorer_test.mjs), comparing what it shows with the standoff CLI.
# Prints one line "web: N passed, M failed" (each check's line is in the log it names on
# failure) and exits non-zero on failure. Skips, loudly and with exit 0, only when a package is
# missing (emscripten, node/npm, chromium); bash scripts/setup.sh installs them.
# Environment: STANDOFF_CLI (default build/standoff; built with cmake if build/ is configured
# and it is missing), STANDOFF_WEB_BUILD_DIR (default build-web), STANDOFF_CHROMIUM
# (default /usr/bin/chromium).
set -uo pipefail
cd "$(dirname "$0")/.."
build_dir=${STANDOFF_WEB_BUILD_DIR:-build-web}
cli=${STANDOFF_CLI:-build/standoff}
chromium=${STANDOFF_CHROMIUM:-/usr/bin/chromium}
artifacts="$build_dir/test-artifacts"
log="$artifacts/web-test.log"

skip() {
  echo "==================================================================" >&2
  echo "web: SKIPPED: $1" >&2
  echo "     install it with: bash scripts/setup.sh" >&2
  echo "==================================================================" >&2
  echo "web: 0 passed, 0 failed (SKIPPED: $1)"
  exit 0
}
fail() {
  echo "web: $1" >&2
  echo "web: 0 passed, 1 failed ($1)"
  exit 1
}

command -v emcc >/dev/null || skip "emscripten is not installed (Debian package emscripten)"
[[ -d /usr/share/nodejs/acorn ]] || skip "node-acorn is not installed (emscripten's optimizer needs it)"
command -v node >/dev/null || skip "node is not installed (Debian package nodejs)"
command -v npm >/dev/null || skip "npm is not installed (Debian package npm)"
[[ -x "$chromium" ]] || skip "chromium is not installed at $chromium (Debian package chromium)"

if [[ ! -x "$cli" ]]; then
  [[ -f build/CMakeCache.txt ]] || fail "no standoff CLI at $cli; build it first (bash scripts/build.sh)"
  cmake --build build --target standoff_cli --parallel "$(nproc)" >&2 || fail "building the standoff CLI failed"
fi
mkdir -p "$artifacts"
bash scripts/build-web.sh "$build_dir" >"$artifacts/build-web.log" 2>&1 \
  || { tail -30 "$artifacts/build-web.log" >&2; fail "the WebAssembly build failed (log: $artifacts/build-web.log)"; }
if [[ ! -d web/node_modules/puppeteer-core || web/package-lock.json -nt web/node_modules/.package-lock.json ]]; then
  (cd web && npm ci --no-audit --no-fund --loglevel=error) >"$artifacts/npm-ci.log" 2>&1 \
    || { tail -20 "$artifacts/npm-ci.log" >&2; fail "npm ci in web/ failed (log: $artifacts/npm-ci.log)"; }
fi

STANDOFF_CHROMIUM="$chromium" node web/tests/explorer_test.mjs "$build_dir/page" "$(realpath "$cli")" \
  "$(realpath "$artifacts")" >"$log" 2>&1
status=$?
summary=$(grep -E '^web: [0-9]+ passed, [0-9]+ failed' "$log" | tail -1)
if [[ $status -ne 0 || -z "$summary" ]]; then
  cat "$log" >&2
  echo "${summary:-web: 0 passed, 1 failed (the browser test did not finish; log: $log)}"
  exit 1
fi
grep '^info ' "$log" >&2
echo "$summary"
