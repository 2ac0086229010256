#!/usr/bin/env bash
# `pip install .` and `pip install -e .` into fresh venvs with Debian's system site packages
# (numpy, matplotlib), reusing the release build's CMake folder so nothing is compiled twice;
# then the README's Python example and `standoff --version` from each venv, with no PYTHONPATH.
# Usage: pip_install.sh SOURCE_DIR BINARY_DIR WORK_DIR
set -euo pipefail
source_dir=$1 binary_dir=$2 work=$3
rm -rf "$work" && mkdir -p "$work/src"
# A copy of the tracked files, so that pip's in-tree build leaves the checkout alone.
if git -C "$source_dir" rev-parse >/dev/null 2>&1; then
  (cd "$source_dir" && git ls-files -z --cached --others --exclude-standard |
     xargs -0 cp --parents -t "$work/src")
else
  cp -r "$source_dir/." "$work/src" && rm -rf "$work/src"/build*
fi
unset PYTHONPATH
# The README's Python example, as written there (the first ```python block).
/usr/bin/python3 - "$source_dir/README.md" "$work/example.py" <<'PY'
import re, sys
text = open(sys.argv[1]).read()
block = re.search(r"```python\n(.*?)```", text, re.S)
if not block:
    sys.exit("README.md has no ```python block")
open(sys.argv[2], "w").write(block.group(1))
PY
for mode in regular editable; do
  venv="$work/venv-$mode"
  /usr/bin/python3 -m venv --system-site-packages "$venv"
  flags=(--no-build-isolation --no-deps --no-index --quiet --disable-pip-version-check)
  [[ $mode == editable ]] && flags+=(-e)
  echo "== pip install ${flags[*]} ." >&2
  (cd "$work/src" && STANDOFF_CMAKE_BUILD_DIR="$binary_dir" "$venv/bin/pip" install "${flags[@]}" .)
  version=$("$venv/bin/standoff" --version)
  [[ $version =~ ^[0-9]+\.[0-9]+ ]] || { echo "standoff --version printed '$version'" >&2; exit 1; }
  location=$(cd "$work" && "$venv/bin/python" -c "import standoff; print(standoff.__file__)")
  case $mode in
    regular) expected="$venv/" ;;
    editable) expected="$work/src/python/standoff/" ;;
  esac
  [[ $location == "$expected"* ]] || { echo "$mode: standoff imported from $location" >&2; exit 1; }
  (cd "$work/src" && MPLBACKEND=Agg "$venv/bin/python" "$work/example.py" > "$work/example-$mode.txt")
  grep -q "final eta_hat" "$work/example-$mode.txt" || { cat "$work/example-$mode.txt" >&2; exit 1; }
  # The console script's tool renders with its own package.
  (cd "$work" && STANDOFF_VERBOSE_PYTHON=1 "$venv/bin/standoff" reproduce --only table1 \
      --out "$work/render-$mode" 2> "$work/render-$mode.log")
  grep -q "rendering with the Python package in" "$work/render-$mode.log"
  [[ -f "$work/render-$mode/report.html" ]]
  echo "$mode install: standoff $version, package at $location" >&2
done
echo "pip install: ok" >&2
