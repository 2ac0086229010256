"""The ``standoff`` console script of a pip installation: runs the bundled C++ command.

`pip install .` puts the command-line tool at ``standoff/bin/standoff`` inside the package; this
wrapper replaces itself with it (same arguments, same exit status). Rendering (``standoff
reproduce``) then uses this interpreter unless ``STANDOFF_PYTHON`` says otherwise, so a venv's
packages are the ones seen.
"""
from __future__ import annotations

import os
import pathlib
import sys


def main() -> None:
    tool = pathlib.Path(__file__).resolve().parent / "bin" / "standoff"
    if not tool.exists():
        sys.exit(f"standoff: the command-line tool is missing from this installation ({tool}); "
                 "reinstall with `pip install --no-build-isolation .`")
    os.environ.setdefault("STANDOFF_PYTHON", sys.executable)
    os.execv(str(tool), [str(tool), *sys.argv[1:]])


if __name__ == "__main__":
    main()
