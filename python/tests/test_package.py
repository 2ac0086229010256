"""The package's structure: no import cycle among its modules, verdict logic without matplotlib,
and the paper's printed numbers in one place (standoff/paper_facts.json)."""
from __future__ import annotations

import ast
import json
import os
import re
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

import standoff
from standoff import facts

PACKAGE_DIR = Path(__file__).resolve().parents[1] / "standoff"  # the source tree's package
REPO = Path(__file__).resolve().parents[2]
PACKAGE_PARENT = str(Path(standoff.__file__).resolve().parents[1])  # the package under test


# -- the import graph, read with ast (lazy imports inside functions count too) -------------------
def _modules(package_dir: Path, package: str) -> dict[str, Path]:
    """module name -> source file, subpackages included (``pkg.sub`` is ``sub/__init__.py``)."""
    out = {}
    for path in sorted(package_dir.rglob("*.py")):
        parts = list(path.relative_to(package_dir).with_suffix("").parts)
        if parts[-1] == "__init__":
            parts = parts[:-1]
        out[".".join([package] + parts)] = path
    return out


def import_graph(package_dir: Path, package: str) -> dict[str, set[str]]:
    """module -> the package's modules it imports (anywhere in its source, including inside
    functions). Modules are ``package`` (its ``__init__``), ``package.<name>`` and the modules
    of its subpackages; compiled modules without a ``.py`` source (``_core``) are left out."""
    files = _modules(package_dir, package)
    graph: dict[str, set[str]] = {}
    for module, path in files.items():
        here = module if path.stem == "__init__" else module.rsplit(".", 1)[0]
        targets: set[str] = set()
        for node in ast.walk(ast.parse(path.read_text(encoding="utf-8"), filename=str(path))):
            if isinstance(node, ast.Import):
                targets.update(alias.name for alias in node.names)
            elif isinstance(node, ast.ImportFrom):
                if node.level:
                    up = here.split(".")
                    if node.level - 1 >= len(up):
                        raise AssertionError(f"{path.name}: import above the package: "
                                             f"{ast.unparse(node)}")
                    base = ".".join(up[:len(up) - (node.level - 1)])
                    if node.module:
                        base = f"{base}.{node.module}"
                else:
                    base = node.module or ""
                for alias in node.names:  # `from . import x`: x is the submodule imported
                    sub = f"{base}.{alias.name}"
                    targets.add(sub if sub in files else base)
        # importing pkg.sub.x runs pkg.sub too (unless it is a package the importer is in)
        for target in list(targets):
            parts = target.split(".")
            for n in range(2, len(parts)):
                parent = ".".join(parts[:n])
                if parent in files and not f"{module}.".startswith(f"{parent}."):
                    targets.add(parent)
        graph[module] = {t for t in targets if t in files and t != module}
    return graph


def all_imports(package_dir: Path, package: str = "standoff") -> dict[str, set[str]]:
    """module -> every top-level module name it imports (``matplotlib``, ``numpy``, ...)."""
    out = {}
    for module, path in _modules(package_dir, package).items():
        names = set()
        for node in ast.walk(ast.parse(path.read_text(encoding="utf-8"))):
            if isinstance(node, ast.Import):
                names.update(a.name.split(".")[0] for a in node.names)
            elif isinstance(node, ast.ImportFrom) and node.level == 0 and node.module:
                names.add(node.module.split(".")[0])
        out[module] = names
    return out


def find_cycles(graph: dict[str, set[str]]) -> list[list[str]]:
    """Every cycle found by depth-first search, each as [a, b, ..., a] (one per back edge)."""
    state: dict[str, int] = {}  # 1 on the stack, 2 done
    stack: list[str] = []
    cycles: list[list[str]] = []

    def visit(node: str) -> None:
        state[node] = 1
        stack.append(node)
        for target in sorted(graph.get(node, ())):
            if state.get(target) == 1:
                cycles.append(stack[stack.index(target):] + [target])
            elif target not in state:
                visit(target)
        stack.pop()
        state[node] = 2

    for node in sorted(graph):
        if node not in state:
            visit(node)
    return cycles


def test_no_import_cycle_among_the_package_modules():
    graph = import_graph(PACKAGE_DIR, "standoff")
    assert {"standoff.checks", "standoff.facts", "standoff.figures", "standoff.report",
            "standoff.render", "standoff.tables"} <= set(graph)
    cycles = find_cycles(graph)
    assert not cycles, "import cycle(s): " + "; ".join(" -> ".join(c) for c in cycles)
    # the intended layering: facts, tables <- checks <- figures, report <- render
    assert graph["standoff.facts"] == set()
    # the checks package (one module per artifact) reaches outside itself only facts and tables
    outside = {t for m, targets in graph.items() if m.split(".")[:2] == ["standoff", "checks"]
               for t in targets if t.split(".")[:2] != ["standoff", "checks"]}
    assert outside == {"standoff.facts", "standoff.tables"}
    assert "standoff.figures" not in graph["standoff.report"]


def test_the_cycle_finder_finds_cycles(tmp_path):
    """The test above can fail: a lazy import inside a function closes a cycle."""
    package = tmp_path / "pkg"
    package.mkdir()
    (package / "__init__.py").write_text("")
    (package / "a.py").write_text("def f():\n    from . import b\n    return b\n")
    (package / "b.py").write_text("from .a import f\n")
    (package / "c.py").write_text("import pkg.a\nfrom pkg import b\nimport numpy\n")
    (package / "d.py").write_text("from . import c as see\n")
    graph = import_graph(package, "pkg")
    assert graph == {"pkg": set(), "pkg.a": {"pkg.b"}, "pkg.b": {"pkg.a"},
                     "pkg.c": {"pkg.a", "pkg.b"}, "pkg.d": {"pkg.c"}}
    assert find_cycles(graph) == [["pkg.a", "pkg.b", "pkg.a"]]
    (package / "a.py").write_text("x = 1\n")
    assert find_cycles(import_graph(package, "pkg")) == []


def test_verdict_logic_never_imports_matplotlib_in_its_source():
    imports = all_imports(PACKAGE_DIR)
    graph = import_graph(PACKAGE_DIR, "standoff")
    for start in ("standoff.facts", "standoff.tables", "standoff.checks", "standoff.report"):
        reach, todo = set(), [start]
        while todo:  # every package module it imports, directly or not
            module = todo.pop()
            if module not in reach:
                reach.add(module)
                todo += graph[module]
        offenders = sorted(m for m in reach if "matplotlib" in imports[m])
        assert not offenders and "standoff.figures" not in reach, (start, sorted(reach))
    assert "matplotlib" in imports["standoff.figures"]  # the scan sees it where it is


_PROBE = """
import json, sys
from pathlib import Path
import {module}
{work}
print(json.dumps(sorted(m for m in sys.modules if m.split(".")[0] == "matplotlib")))
"""


def _loaded_matplotlib(module: str, work: str = "") -> list[str]:
    env = dict(os.environ, PYTHONPATH=PACKAGE_PARENT)
    env.pop("MPLBACKEND", None)
    result = subprocess.run([sys.executable, "-c", _PROBE.format(module=module, work=work)],
                            capture_output=True, text=True, env=env, timeout=300)
    assert result.returncode == 0, result.stderr
    return json.loads(result.stdout.strip().splitlines()[-1])


@pytest.mark.parametrize("module", ["standoff", "standoff.facts", "standoff.tables",
                                    "standoff.checks", "standoff.report"])
def test_importing_the_verdict_logic_does_not_import_matplotlib(module):
    assert _loaded_matplotlib(module) == []


def test_grading_and_writing_a_report_does_not_import_matplotlib(artifact_dir):
    work = (f"from standoff import checks, report, tables\n"
            f"directory = Path({str(artifact_dir)!r})\n"
            f"outcomes = checks.run_checks(tables.load_all(directory))\n"
            f"assert len(outcomes) == len(checks.CHECKS)\n"
            f"report.write_report(directory)\n")
    assert _loaded_matplotlib("standoff.checks", work) == []
    assert (artifact_dir / "report.md").is_file()


def test_the_matplotlib_probe_sees_matplotlib():
    """The probe can fail: importing the figures does load matplotlib."""
    assert "matplotlib" in _loaded_matplotlib("standoff.figures")


def test_public_names_still_work():
    from standoff import figures, render, report
    for name in ("CHECKS", "run_checks", "table1_comparison", "CAPTIONS", "write_report",
                 "write_checklist", "summary", "summary_text", "grade", "grade_inequality",
                 "worst", "TABLE1_QUANTITIES", "PAPER_TABLE1", "POLICY_TEXT", "NoData",
                 "INEQ_MARGIN", "CHECKLIST_COLUMNS", *report.__all__):
        assert hasattr(report, name), name
    for name in ("FIGURES", "save_figure", "render", "PAPER_THRESHOLD", "PAPER_SETTLING_S",
                 "SETTLING_THRESHOLD_M", *figures.__all__):
        assert hasattr(figures, name), name
    assert list(figures.FIGURES) == list(report.CAPTIONS)
    assert callable(render.main)


# -- the paper's facts: one file, read by Python and the C++ Table 1 test ----------------------
def test_facts_come_from_the_data_file():
    record = json.loads(facts.FACTS_FILE.read_text(encoding="utf-8"))
    assert facts.FACTS == record
    for policy, row in record["table1"]["rows"].items():
        assert facts.PAPER_TABLE1[policy] == tuple(row[q[0]] for q in facts.TABLE1_QUANTITIES)
    assert facts.SEC4_CROSSINGS == tuple(record["sec4"]["crossings"]["x"])
    # every paper figure's caption from the file; "info" (beyond the paper) is facts.py's own
    assert set(facts.CAPTIONS) == set(record["figures"]) | {"info"}
    # installed with the package: the package under test has its own copy beside facts.py
    assert (Path(standoff.__file__).parent / "paper_facts.json").is_file()


def test_a_broken_facts_file_is_reported_clearly(tmp_path):
    with pytest.raises(facts.FactsError, match="cannot be read"):
        facts.load_facts(tmp_path / "absent.json")
    (tmp_path / "bad.json").write_text("{\"table1\": ")
    with pytest.raises(facts.FactsError, match="bad.json: not valid JSON"):
        facts.load_facts(tmp_path / "bad.json")


#: Files that may hold a copy of Table 1: none. The C++ library compiles paper_facts.json in
#: (standoff::paper::paper_facts()); test_cpp_artifacts_print_the_same_paper_numbers checks it.
KNOWN_COPIES: set[str] = set()


def test_no_new_copy_of_the_table1_numbers():
    """Python code, the C++ library, the tests, examples and benchmarks read the paper's Table 1
    from paper_facts.json (the C++ side compiles it in); no file spells its numbers."""
    roots = [REPO / "python", REPO / "src", REPO / "include", REPO / "apps", REPO / "tests",
             REPO / "examples", REPO / "bench", REPO / "fuzz"]
    if not (REPO / "tests").is_dir():
        pytest.skip("the C++ tests are not beside this checkout")
    distinctive = sorted({f"{v:.{facts.TABLE1_DECIMALS}f}" for row in facts.PAPER_TABLE1.values()
                          for v in row} - {"90.0", "300.0"})
    pattern = re.compile(r"(?<![\d.])(" + "|".join(map(re.escape, distinctive)) + r")(?![\d])")
    found = []
    for root in roots:
        for path in sorted(root.rglob("*")):
            if path.suffix not in (".py", ".cpp", ".hpp", ".toml") or "__pycache__" in path.parts:
                continue
            if "regression" in path.parts:  # fuzz/regression/: raw fuzz inputs, not text
                continue
            relative = path.relative_to(REPO).as_posix()
            if relative in KNOWN_COPIES:
                continue
            for number, line in enumerate(path.read_text(encoding="utf-8").splitlines(), 1):
                if pattern.search(line):
                    found.append(f"{relative}:{number}: {line.strip()}")
    assert not found, ("the paper's Table 1 numbers are hard-coded (read them from "
                       "standoff.facts / python/standoff/paper_facts.json):\n" + "\n".join(found))


def test_cpp_artifacts_print_the_same_paper_numbers():
    """table1.csv's paper_* columns and sec4.csv's paper_value come from the C++ side; they
    must equal the facts file (the report would flag a mismatch row by row)."""
    core = pytest.importorskip("standoff._core", reason="needs the compiled standoff._core")
    table1 = core.compute_artifact("table1")["table1"]
    for i, policy in enumerate(table1["policy"]):
        printed = tuple(float(table1["paper_" + q[0]][i]) for q in facts.TABLE1_QUANTITIES)
        assert printed == facts.PAPER_TABLE1[policy], policy
    assert list(table1["policy"]) == list(facts.PAPER_TABLE1)
    sec4 = core.compute_artifact("sec4")["sec4"]
    quantity = np.array(sec4["quantity"])
    crossings = sec4["paper_value"][quantity == "crossing"]
    assert set(crossings) == set(facts.SEC4_CROSSINGS)
    assert set(sec4["sigma_hat"][quantity == "crossing"]) == set(facts.SEC4_CROSSINGS_SIGMA_HAT)
    assert sec4["paper_value"][quantity == "phase_range_threshold"].tolist() == \
        [facts.PHASE_RANGE_THRESHOLD]
