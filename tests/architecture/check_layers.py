#!/usr/bin/env python3
"""The one-way module order of docs/design.md ("Dependencies"), checked on the sources.

Every `#include "standoff/..."` in include/standoff and src must point at a module at the same or
a lower layer; peers on one layer (analysis and paper) must not include each other. Two more rules
of docs/design.md: no two C++ files of the library and its front ends share a name, and the
umbrella header standoff/standoff.hpp includes every public header. Exits 1 and names each
problem otherwise. Run by CTest (architecture_layers).
"""
import pathlib
import re
import sys

# Layer of each module (docs/design.md); a header's module is its folder, or its file for the
# top-level headers. io/ is split: its table headers sit below paper, the scenario-file reader on
# top.
LAYERS = {
    "error": 0, "version": 0, "parallel": 0,
    "kinematics": 1, "sensing": 1,
    "geodesy": 1,  # the site and its local east-north-up frame (GeographicLib)
    "terrain": 1,  # the elevation grid, line of sight, GDAL's loader (on geodesy)
    "flight_cost": 1,  # effort, power and energy of the commands (on kinematics)
    "information": 2,
    "guidance": 3,
    "policies": 4,
    "scenario": 5,
    "simulation": 6,
    "io/table": 7, "io/run_tables": 7,
    "io/map_export": 7,  # GeoJSON/KML/CZML of a run (on geodesy and the tables)
    "analysis": 8,
    "optimal": 8,  # the open-loop optimum (NLopt): on simulation, policies and information
    "estimation": 8,  # measurement simulation, EKF/UKF/MLE, Monte Carlo (on simulation, tables)
    "paper": 9,  # builds on analysis (Figs. 5-7) and on the tables
    "io/scenario_file": 10, "io/toml_shim": 10,  # the reader and its toml++ patches
    "studies": 11,  # sweep specs, the sweep executor and its SQLite store, recommend
    "standoff": 12,  # the umbrella header
}
PEERS: set = set()  # modules on one layer that must not include each other (none today)


def module_of(relative: str) -> str:
    path = pathlib.PurePosixPath(relative)
    stem = path.with_suffix("").as_posix()
    if stem.startswith("io/"):
        return stem
    return path.parts[0] if len(path.parts) > 1 else path.stem


#: The folders whose C++ files must have names unique among them all.
SOURCE_FOLDERS = ("include/standoff", "src", "apps", "python/bindings", "web/src")


def duplicate_names(root: pathlib.Path) -> list:
    seen: dict = {}
    for folder in SOURCE_FOLDERS:
        for source in sorted((root / folder).rglob("*.[ch]pp")):
            seen.setdefault(source.name, []).append(source.relative_to(root).as_posix())
    return [f"file name {name} is used {len(paths)} times: {', '.join(paths)}"
            for name, paths in sorted(seen.items()) if len(paths) > 1]


def umbrella_omissions(root: pathlib.Path) -> list:
    base = root / "include" / "standoff"
    umbrella = base / "standoff.hpp"
    included = set(re.findall(r'#include\s+"standoff/([^"]+)"', umbrella.read_text()))
    return [f"{umbrella}: does not include standoff/{header}" for header in
            (p.relative_to(base).as_posix() for p in sorted(base.rglob("*.hpp")))
            if header != "standoff.hpp" and header not in included]


def main(root: pathlib.Path) -> int:
    problems = []
    include = re.compile(r'#include\s+"standoff/([^"]+)"')
    for base in (root / "include" / "standoff", root / "src"):
        for source in sorted(base.rglob("*.[ch]pp")):
            own = module_of(source.relative_to(base).as_posix())
            if own not in LAYERS:
                problems.append(f"{source}: module {own!r} is not in the layer table")
                continue
            for number, line in enumerate(source.read_text().splitlines(), 1):
                match = include.search(line)
                if not match:
                    continue
                target = module_of(match.group(1))
                if target not in LAYERS:
                    problems.append(f"{source}:{number}: includes unknown module {target!r}")
                elif LAYERS[target] > LAYERS[own]:
                    problems.append(f"{source}:{number}: {own} (layer {LAYERS[own]}) includes "
                                    f"{target} (layer {LAYERS[target]}), which sits above it")
                elif target != own and {own, target} <= PEERS:
                    problems.append(f"{source}:{number}: peers {own} and {target} must not "
                                    "include each other")
    problems += duplicate_names(root) + umbrella_omissions(root)
    for problem in problems:
        print(problem)
    print(f"{len(problems)} layering problem(s)")
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main(pathlib.Path(sys.argv[1]) if len(sys.argv) > 1 else pathlib.Path.cwd()))
