"""Render standoff's tables into figures and the report.

    python3 -m standoff.render DIR [--only fig5,fig6]

Draws every figure whose table is in DIR (or only those listed; an artifact name such as
``fig9_settling`` selects the figure that draws it), saves DIR/<figure>.png and .svg, and writes
DIR/report.html, DIR/report.md and DIR/checklist.csv from every table present.  Progress goes to
stderr.  The figures are drawn by ``--jobs`` worker processes (default: one per available core;
each figure is independent, so the files are the same whatever the count).  Exit status: 0 on success, 1 if a table could not be read or a figure failed, 2 (one
line on stderr) for a missing DIR or an unknown artifact name.

On a folder written by ``standoff simulate`` (run.json, trajectory.csv, information.csv) it
draws the run plot instead, DIR/run.png and DIR/run.svg (:mod:`standoff.run_plot`), and writes
no paper report.  On a folder written by ``standoff montecarlo`` (run.json, montecarlo.csv) it
draws the Monte Carlo plot, DIR/montecarlo.png and .svg (:mod:`standoff.montecarlo_plot`). On a
folder written by ``standoff budget`` (run.json, budget.csv) it draws the error-budget bar chart,
DIR/budget.png and .svg (:mod:`standoff.budget_plot`).
"""
from __future__ import annotations

import argparse
import multiprocessing
import os
import sys
import time
from pathlib import Path
from typing import Sequence

PROG = "standoff.render"


class _Parser(argparse.ArgumentParser):
    def error(self, message: str):  # one line, exit 2
        sys.stderr.write(f"{PROG}: error: {message} (usage: python3 -m {PROG} DIR "
                         "[--only fig5,fig6])\n")
        raise SystemExit(2)


def _fail(message: str) -> int:
    sys.stderr.write(f"{PROG}: error: {message}\n")
    return 2


def _progress(message: str) -> None:
    sys.stderr.write(f"{PROG}: {message}\n")
    sys.stderr.flush()


def main(argv: Sequence[str] | None = None) -> int:
    parser = _Parser(prog=PROG, description=__doc__.split("\n\n")[0])
    parser.add_argument("directory", metavar="DIR", help="folder written by standoff reproduce")
    parser.add_argument("--only", metavar="NAMES", default=None,
                        help="comma-separated figures/artifacts to render (default: all present)")
    parser.add_argument("--jobs", metavar="N", type=int, default=None,
                        help="worker processes drawing the figures (default: one per available "
                             "core; 1: in this process)")
    args = parser.parse_args(argv)
    if args.jobs is not None and args.jobs < 1:
        return _fail(f"--jobs {args.jobs}: must be an integer >= 1")

    directory = Path(args.directory)
    if not directory.is_dir():
        return _fail(f"folder '{directory}' does not exist" if not directory.exists()
                     else f"'{directory}' is not a folder")

    from .tables import ARTIFACTS, load_all, present_artifacts  # numpy only
    from . import figures, report  # matplotlib
    from . import budget_plot, montecarlo_plot, run_plot

    single = [(run_plot.is_run_directory, run_plot.save_run_plot, "run plot", "a simulate"),
              (montecarlo_plot.is_montecarlo_directory, montecarlo_plot.save_montecarlo_plot,
               "montecarlo plot", "a montecarlo"),
              (budget_plot.is_budget_directory, budget_plot.save_budget_plot, "budget plot",
               "a budget")]
    for recognise, save, what, folder in single:
        if not recognise(directory) or present_artifacts(directory):
            continue
        if args.only is not None:
            return _fail(f"--only selects paper figures; {folder} folder has one plot")
        start = time.perf_counter()
        try:
            paths = save(directory)
        except Exception as error:  # one line, like the figures
            _progress(f"{what}: failed: {type(error).__name__}: {error}")
            return 1
        _progress(f"{what}: wrote {', '.join(p.name for p in paths)} "
                  f"({time.perf_counter() - start:.1f} s)")
        return 0

    selected: list[str] | None = None
    if args.only is not None:
        names = [n.strip() for n in args.only.split(",") if n.strip()]
        if not names:
            return _fail("--only needs at least one name")
        known = list(figures.FIGURES) + [a for a in ARTIFACTS if a not in figures.FIGURES]
        unknown = [n for n in names if n not in known]
        if unknown:
            return _fail(f"unknown artifact '{unknown[0]}' (known: {', '.join(known)})")
        selected = []
        for name in names:
            if name in figures.FIGURES:
                selected.append(name)
            else:  # an artifact without a figure of its own name
                selected += [f for f, (_fn, arts) in figures.FIGURES.items() if name in arts]
        selected = list(dict.fromkeys(selected))

    errors: dict[str, str] = {}
    tables = load_all(directory, errors=errors)
    for name, message in errors.items():
        _progress(f"cannot read {name}.csv: {message}")
    failures = len(errors)

    work = []
    for name, (function, sources) in figures.FIGURES.items():
        if selected is not None and name not in selected:
            continue
        present = [s for s in sources if s in tables]
        if not present:
            if selected is not None:
                _progress(f"{name}: skipped, {' / '.join(s + '.csv' for s in sources)} missing")
            continue
        work.append(name)
    for name, outcome in _draw_figures(work, tables, directory, args.jobs):
        if isinstance(outcome, str):  # keep going: one bad table must not lose the others
            failures += 1
            _progress(f"{name}: failed: {outcome}")
        else:
            names, seconds = outcome
            _progress(f"{name}: wrote {', '.join(names)} ({seconds:.1f} s)")

    result = report.write_report(directory, tables, errors)
    _progress(f"report: wrote {result['html'].name}, {result['markdown'].name}, "
              f"{result['checklist'].name}")
    _progress(report.summary_text(result["summary"]))
    if result["missing"]:
        _progress(f"missing artifacts: {', '.join(result['missing'])}")
    return 1 if failures else 0


# The tables of the figure being drawn, set in the parent before the workers fork (so they are
# not pickled) and read by _draw_one in each worker.
_TABLES: dict = {}


def _draw_one(job: tuple[str, str]):
    """Draw and save one figure; (name, (file names, seconds)) or (name, "Kind: message")."""
    from . import figures
    name, directory = job
    function, sources = figures.FIGURES[name]
    present = [s for s in sources if s in _TABLES]
    start = time.perf_counter()
    try:
        fig = function({s: _TABLES[s] for s in present} if len(sources) > 1
                       else _TABLES[present[0]])
        paths = figures.save_figure(fig, directory, name)
    except Exception as error:
        return name, f"{type(error).__name__}: {error}"
    return name, ([p.name for p in paths], time.perf_counter() - start)


def _available_cores() -> int:
    try:
        return max(1, len(os.sched_getaffinity(0)))
    except AttributeError:  # not Linux
        return max(1, os.cpu_count() or 1)


def _draw_figures(names: list[str], tables: dict, directory: Path, jobs: int | None):
    """Yield (name, outcome) for every figure in ``names``, drawn by ``jobs`` processes (forked,
    so they share the loaded tables; the heaviest figures are not known in advance, so the
    pool hands out one figure at a time)."""
    global _TABLES
    _TABLES = tables
    workers = min(jobs or _available_cores(), len(names))
    try:
        if workers <= 1 or "fork" not in multiprocessing.get_all_start_methods():
            for name in names:
                yield _draw_one((name, str(directory)))
            return
        with multiprocessing.get_context("fork").Pool(workers) as pool:
            yield from pool.imap_unordered(_draw_one, [(n, str(directory)) for n in names],
                                           chunksize=1)
    finally:
        _TABLES = {}


if __name__ == "__main__":
    sys.exit(main())
