#!/usr/bin/env bash
# Builds the browser explorer if needed (scripts/build-web.sh: incremental) and serves it on
# 127.0.0.1 until Ctrl-C. The page computes everything in the browser (the C++ library compiled
# to WebAssembly) and loads nothing from the network.
# Usage: scripts/explore.sh [--port PORT] [--no-build]    (PORT: default a free one, printed)
set -euo pipefail
cd "$(dirname "$0")/.."
port=0
build=1
while (($#)); do
  case $1 in
    --port) port=${2:?--port needs a number}; shift 2 ;;
    --no-build) build=0; shift ;;
    -h|--help) sed -n '2,5p' "$0" | sed 's/^# \{0,1\}//'; exit 0 ;;
    *) echo "explore: unknown argument '$1' (see --help)" >&2; exit 2 ;;
  esac
done
if [[ ! "$port" =~ ^[0-9]+$ ]] || ((port > 65535)); then
  echo "explore: --port = $port: must be an integer in [0, 65535] (0: a free port)" >&2
  exit 2
fi
page=${STANDOFF_WEB_BUILD_DIR:-build-web}/page
if ((build)); then
  bash scripts/build-web.sh "${STANDOFF_WEB_BUILD_DIR:-build-web}"
elif [[ ! -f "$page/standoff.js" ]]; then
  echo "explore: the page is not built ($page); run without --no-build" >&2
  exit 5  # not available here (docs/design.md, "Errors and exit codes")
fi
if ((port == 0)); then
  port=$(/usr/bin/python3 -c 'import socket; s = socket.socket(); s.bind(("127.0.0.1", 0)); print(s.getsockname()[1])')
fi
echo "explore: open http://127.0.0.1:$port/ (serving $page; Ctrl-C stops)"
exec /usr/bin/python3 -m http.server "$port" --bind 127.0.0.1 --directory "$page"
