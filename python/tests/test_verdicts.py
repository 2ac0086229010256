"""Verdicts pinned on the real outputs.

Every paper artifact is computed through the library (``standoff._core.compute_artifact`` for
each name of ``artifact_catalog()``, default options -- the tables ``standoff reproduce``
writes; the two costly studies beyond the paper, ``estimators`` and ``info``, are computed once,
by ``standoff reproduce`` itself, and checked against the library at reduced sizes), graded by
:mod:`standoff.checks`, and each checklist row's verdict and headline numbers
(``Outcome.headline``: the unrounded numbers behind the verdict) are compared with
``python/tests/data/expected_verdicts.json``.  A change in the science that moves a number or
flips a verdict fails here, with a row-by-row diff.

Two tiers (docs/testing.md): the paper's own rows are pinned on tables computed in memory
(about a second), in every run of the suite; the rows of the two costly studies, and the checks
that need every full-size table, are marked ``full_size`` and need `standoff reproduce` at its
default sizes (about a minute of CPU): ``scripts/test.sh`` deselects them (``-m "not
full_size"``), ``scripts/test.sh --full`` (CI) runs them.

Regenerate the file (a person must then review its diff before it is committed)::

    STANDOFF_UPDATE_EXPECTATIONS=1 PYTHONPATH=build-py/python /usr/bin/python3 -m pytest -q python/tests/test_verdicts.py

Tolerance: numbers agree when ``|a - b| <= RTOL * max(|a|, |b|) + ATOL`` with ``RTOL = 1e-9``
and ``ATOL = 1e-12``.  The computation is deterministic double arithmetic: the same build gives
bit-identical numbers, and another compiler, libm or SIMD width changes them only by round-off
-- about 1e-15 relative for sums and closed forms, ~1e-13 through the closed-loop trajectories
(they are contracting, so round-off does not grow; see tests/simulation/table1_test.cpp), and at
most ~1e-11 relative for the derived ratios of small 1 - η̂ (fig11.rad_improves).  1e-9 leaves
two or more orders of magnitude above that, while any change of a model, gain, sample or formula
moves these numbers by far more than 1e-6.  ``ATOL`` covers headline numbers that are zero up
to round-off (fig5.flat's phase effect, fig7.closed_form's residuals, ~1e-16), whose exact
value is meaningless.
"""
from __future__ import annotations

import copy
import json
import math
import os
import subprocess
from pathlib import Path
from typing import Any, Mapping, Sequence

import numpy as np
import pytest

import standoff
from standoff import attainment
from standoff.checks import (CHECKS, FALLS_SHORT, INFO_CHECKS, REPRODUCED, Outcome,
                             run_checks, run_info_checks)
from standoff.tables import Table, load_all

EXPECTED = Path(__file__).resolve().parent / "data" / "expected_verdicts.json"
SHOWN = "python/tests/data/expected_verdicts.json"
UPDATE_VARIABLE = "STANDOFF_UPDATE_EXPECTATIONS"
REGENERATE = (f"{UPDATE_VARIABLE}=1 PYTHONPATH=build-py/python /usr/bin/python3 -m pytest -q "
              "python/tests/test_verdicts.py")
RTOL = 1e-9
ATOL = 1e-12


def _core():
    try:
        from standoff import _core
    except ImportError as error:  # the pinning must not vanish silently
        pytest.fail(f"standoff._core is not importable ({error}): build it and run with "
                    "PYTHONPATH=build-py/python", pytrace=False)
    return _core


#: Artifacts that take tens of seconds (Monte Carlo, one info run per sigma_hat): computed once,
#: through the CLI (cli_tables); the library's in-memory path is compared with the CLI's at
#: reduced sizes in test_the_costly_artifacts_are_what_the_library_computes.
COSTLY = {"estimators": ("estimators",), "info": ("info_dominance", "info_sensors", "info_ranges")}


def cli_path() -> Path:
    cli = Path(os.environ.get("STANDOFF_CLI") or
               Path(standoff.__file__).resolve().parents[2] / "standoff")
    if not cli.is_file():
        pytest.fail(f"the standoff CLI is not at {cli} (set STANDOFF_CLI)", pytrace=False)
    return cli


def reproduce(out: Path, *options: str) -> None:
    result = subprocess.run([str(cli_path()), "reproduce", "--out", str(out), "--no-render",
                             *options], capture_output=True, text=True, timeout=900)
    assert result.returncode == 0, result.stderr


def compute_tables(skip: Sequence[str] = ()) -> dict[str, Table]:
    """Every artifact's tables (but those in ``skip``), computed in memory with the CLI's
    default options."""
    core = _core()
    tables: dict[str, Table] = {}
    for name in core.artifact_catalog():
        if name in skip:
            continue
        for table_name, columns in core.compute_artifact(name).items():
            tables[table_name] = Table(columns, name=table_name)
    return tables


@pytest.fixture(scope="module")
def paper_tables() -> dict[str, Table]:
    """The paper's own artifacts (every one but the costly studies), in memory."""
    return compute_tables(skip=COSTLY)


@pytest.fixture(scope="module")
def paper_outcomes(paper_tables) -> list[Outcome]:
    return run_checks(paper_tables)


def paper_expectations() -> dict[str, Any]:
    """The stored expectations restricted to the paper's checklist rows (CHECKS)."""
    expected = load_expectations()
    ids = {check.id for check in CHECKS}
    return dict(expected, rows=[row for row in expected["rows"] if row["id"] in ids])


@pytest.fixture(scope="module")
def cli_tables(tmp_path_factory) -> dict[str, Table]:
    """Every table as `standoff reproduce --no-render` writes it (default options)."""
    out = tmp_path_factory.mktemp("reproduce")
    reproduce(out)
    errors: dict[str, str] = {}
    tables = load_all(out, errors=errors)
    assert not errors
    return tables


@pytest.fixture(scope="module")
def real_tables(cli_tables, paper_tables) -> dict[str, Table]:
    tables = dict(paper_tables)
    for names in COSTLY.values():
        tables.update({name: cli_tables[name] for name in names})
    return tables


def grade_all(tables) -> list[Outcome]:
    """The paper's checklist, then the info policy's bar (beyond the paper), both pinned."""
    return run_checks(tables) + run_info_checks(tables)


@pytest.fixture(scope="module")
def real_outcomes(real_tables) -> list[Outcome]:
    return grade_all(real_tables)


@pytest.fixture(scope="module")
def bound_outcomes(real_tables) -> list[Outcome]:
    """The rows of the report's "Is the bound attained?" section (estimators.csv)."""
    return attainment.run_attainment_checks(real_tables)


# -- the expectation file ---------------------------------------------------------------------
def _encode(value: float) -> float | str:
    """JSON has no nan/inf: they are stored as the strings "nan", "inf", "-inf"."""
    return value if math.isfinite(value) else repr(value)


def _decode(value: float | str) -> float:
    return float(value)


_BOUND_HEADLINE = ("RMSE/sqrt(CRLB) position at k = 450, its standard error, velocity ratio, "
                   "ANEES at k = 450, epochs outside the ANEES band, runs diverged at k = 450")


def _rows_record(outcomes: Sequence[Outcome], headline_is: Mapping[str, str]) -> list[dict]:
    return [{"id": o.id, "verdict": o.verdict, "headline": [_encode(v) for v in o.headline],
             "headline_is": headline_is.get(o.id, _BOUND_HEADLINE), "standoff": o.standoff}
            for o in outcomes]


def expectation_record(outcomes: Sequence[Outcome],
                       bound: Sequence[Outcome] = ()) -> dict[str, Any]:
    headline_is = {c.id: c.headline for c in CHECKS + INFO_CHECKS}
    return {
        "_readme": [
            "Expected verdict and headline numbers of every checklist row on the real outputs",
            "(standoff._core.compute_artifact for every artifact, default options, graded by",
            "standoff.checks), compared by python/tests/test_verdicts.py. Numbers are unrounded;",
            "'standoff' is the checklist text, stored for the reviewer and not compared.",
            "Written by the command below. A PERSON MUST REVIEW THE DIFF of this file (git diff)",
            "before committing it: a changed verdict or number means the science changed.",
        ],
        "regenerate": REGENERATE,
        "tolerance": {"rtol": RTOL, "atol": ATOL,
                      "rule": "|a - b| <= rtol * max(|a|, |b|) + atol (see test_verdicts.py)"},
        "rows": _rows_record(outcomes, headline_is),
        # "Is the bound attained?" (standoff.attainment on estimators.csv): not paper
        # statements, so kept apart from the checklist rows.
        "estimator_rows": _rows_record(bound, headline_is),
    }


def load_expectations(path: Path = EXPECTED) -> dict[str, Any]:
    if not path.is_file():
        pytest.fail(f"{SHOWN} is missing; create it with\n  {REGENERATE}\nand review it",
                    pytrace=False)
    return json.loads(path.read_text(encoding="utf-8"))


def write_expectations(outcomes: Sequence[Outcome], bound: Sequence[Outcome] = (),
                       path: Path = EXPECTED) -> None:
    path.parent.mkdir(parents=True, exist_ok=True)
    text = json.dumps(expectation_record(outcomes, bound), indent=1, ensure_ascii=False,
                      allow_nan=False)
    temporary = path.with_name(f".{path.name}.tmp-{os.getpid()}")
    temporary.write_text(text + "\n", encoding="utf-8")
    os.replace(temporary, path)


def _close(a: float, b: float, rtol: float, atol: float) -> bool:
    if math.isnan(a) or math.isnan(b):
        return math.isnan(a) and math.isnan(b)
    if math.isinf(a) or math.isinf(b):
        return a == b
    return abs(a - b) <= rtol * max(abs(a), abs(b)) + atol


def differences(expected: Mapping[str, Any], outcomes: Sequence[Outcome],
                rtol: float = RTOL, atol: float = ATOL, key: str = "rows") -> list[str]:
    """Readable lines, one block per checklist row that differs (empty if none). ``key``: the
    list of the expectation file compared ("rows" or "estimator_rows")."""
    wanted = {row["id"]: row for row in expected.get(key, [])}
    got = {o.id: o for o in outcomes}
    blocks: list[str] = []
    for check_id in list(wanted) + [i for i in got if i not in wanted]:
        if check_id not in got:
            blocks.append(f"  {check_id}: expected ({wanted[check_id]['verdict']}), but there is "
                          "no such checklist row any more")
            continue
        outcome = got[check_id]
        if check_id not in wanted:
            blocks.append(f"  {check_id}: new checklist row ({outcome.verdict}, headline "
                          f"{list(outcome.headline)}), not in the expectation file")
            continue
        row, lines = wanted[check_id], []
        if row["verdict"] != outcome.verdict:
            lines.append(f"    verdict:  expected {row['verdict']!r}, got {outcome.verdict!r}")
        numbers = [_decode(v) for v in row["headline"]]
        if len(numbers) != len(outcome.headline):
            lines.append(f"    headline: expected {len(numbers)} numbers {numbers}, got "
                         f"{len(outcome.headline)} {list(outcome.headline)}")
        else:
            for i, (a, b) in enumerate(zip(numbers, outcome.headline)):
                if not _close(a, b, rtol, atol):
                    scale = max(abs(a), abs(b))
                    relative = abs(a - b) / scale if scale and math.isfinite(scale) else math.inf
                    lines.append(f"    headline[{i}]: expected {a!r}, got {b!r} (relative "
                                 f"difference {relative:.2g})")
        if lines:
            if row.get("headline_is"):
                lines.append(f"    (headline = {row['headline_is']})")
            if row.get("standoff") != outcome.standoff:
                lines.append(f"    standoff: expected {row.get('standoff')!r}, got "
                             f"{outcome.standoff!r}")
            blocks.append(f"  {check_id}\n" + "\n".join(lines))
    if rows_out_of_order(expected, outcomes, key) and not blocks:
        blocks.append("  the checklist rows are in another order: "
                      + ", ".join(o.id for o in outcomes))
    return blocks


def rows_out_of_order(expected: Mapping[str, Any], outcomes: Sequence[Outcome],
                      key: str = "rows") -> bool:
    return [row["id"] for row in expected.get(key, [])] != [o.id for o in outcomes]


def report_text(blocks: Sequence[str], total: int) -> str:
    return (f"{len(blocks)} of {total} checklist rows differ from {SHOWN} (numbers compared with "
            f"rtol {RTOL:g}, atol {ATOL:g}):\n" + "\n".join(blocks) +
            f"\nIf the science changed on purpose, regenerate the file with\n  {REGENERATE}\n"
            f"and have a person review the diff (git diff {SHOWN}) before committing it.")


# -- the pinning --------------------------------------------------------------------------------
def test_the_paper_verdicts_match_the_expectations(paper_outcomes):
    """The paper's checklist (every statement but the studies beyond it), on tables computed in
    memory: the default tier's pinning; the full one below adds the costly studies."""
    if os.environ.get(UPDATE_VARIABLE) == "1":
        pytest.skip(f"{UPDATE_VARIABLE}=1: written by the full-size test")
    assert [o.id for o in paper_outcomes] == [c.id for c in CHECKS]
    blocks = differences(paper_expectations(), paper_outcomes)
    assert not blocks, report_text(blocks, len(paper_outcomes))


@pytest.mark.full_size
def test_verdicts_on_the_real_outputs_match_the_expectations(real_outcomes, bound_outcomes):
    assert len(real_outcomes) == len(CHECKS) + len(INFO_CHECKS)
    if os.environ.get(UPDATE_VARIABLE) == "1":
        old = None
        if EXPECTED.is_file():
            expected = load_expectations()
            old = differences(expected, real_outcomes) + differences(
                expected, bound_outcomes, key="estimator_rows")
        write_expectations(real_outcomes, bound_outcomes)
        changed = ("no row changed" if old == [] else "new file" if old is None else
                   report_text(old, len(real_outcomes)))
        pytest.skip(f"{UPDATE_VARIABLE}=1: rewrote {SHOWN} ({changed}); review "
                    f"`git diff {SHOWN}` before committing it")
    expected = load_expectations()
    assert expected["tolerance"] == {"rtol": RTOL, "atol": ATOL,
                                     "rule": expectation_record([])["tolerance"]["rule"]}
    blocks = differences(expected, real_outcomes)
    assert not blocks, report_text(blocks, len(real_outcomes))


@pytest.mark.full_size
def test_bound_verdicts_on_the_real_outputs_match_the_expectations(bound_outcomes):
    """The "Is the bound attained?" rows: 4 policies x 3 σ̂ x (EKF prior, EKF measurements,
    MLE), each verdict and headline pinned like the checklist's."""
    if os.environ.get(UPDATE_VARIABLE) == "1":
        pytest.skip(f"{UPDATE_VARIABLE}=1: written by the test above")
    assert len(bound_outcomes) == 4 * 3 * 3
    blocks = differences(load_expectations(), bound_outcomes, key="estimator_rows")
    assert not blocks, report_text(blocks, len(bound_outcomes))


@pytest.mark.full_size
def test_a_changed_bound_row_is_a_difference_and_its_verdict_can_flip(real_tables,
                                                                      bound_outcomes):
    expected = load_expectations()
    table = Table(real_tables["estimators"], name="estimators")
    ratio = table["position_ratio"].copy()
    first = next(i for i, o in enumerate(bound_outcomes) if o.verdict == attainment.ATTAINED)
    # 4 standard errors above 1: no longer "attained"; 0.8 of the bound: "below the bound".
    ratio[first] = 1.0 + 4.0 * table["position_ratio_se"][first]
    table["position_ratio"] = ratio
    changed = attainment.run_attainment_checks({"estimators": table})
    [block] = differences(expected, changed, key="estimator_rows")
    assert block.startswith(f"  {bound_outcomes[first].id}\n    verdict:  expected 'attained', "
                            "got 'nearly attained'"), block
    ratio[first] = 0.8
    assert attainment.run_attainment_checks({"estimators": table})[first].verdict == \
        attainment.BELOW


@pytest.mark.full_size
def test_the_real_outputs_are_graded_by_every_check(real_outcomes):
    """Every row is computed on the real tables (none says "not computed"), so the pinning
    covers every check."""
    assert [o.id for o in real_outcomes] == [c.id for c in CHECKS + INFO_CHECKS]
    assert all(not o.verdict.startswith("not computed") and o.headline for o in real_outcomes), \
        [(o.id, o.verdict, o.detail) for o in real_outcomes if not o.headline]


# -- the pinning can fail -------------------------------------------------------------------------
def test_a_changed_number_or_verdict_is_a_difference(paper_outcomes):
    real_outcomes = paper_outcomes
    expected = expectation_record(real_outcomes)
    assert differences(expected, real_outcomes) == []
    row = next(r for r in expected["rows"] if r["id"] == "table1.gvf")
    within = copy.deepcopy(expected)
    next(r for r in within["rows"] if r["id"] == "table1.gvf")["headline"][0] *= 1 + 1e-11
    assert differences(within, real_outcomes) == []  # round-off is no difference
    beyond = copy.deepcopy(expected)
    next(r for r in beyond["rows"] if r["id"] == "table1.gvf")["headline"][0] *= 1 + 1e-8
    [block] = differences(beyond, real_outcomes)
    assert block.startswith("  table1.gvf\n    headline[0]: expected ") and \
        "relative difference 1e-08" in block and row["headline_is"] in block
    flipped = copy.deepcopy(expected)
    next(r for r in flipped["rows"] if r["id"] == "fig9.settling")["verdict"] = "approximately"
    [block] = differences(flipped, real_outcomes)
    assert f"verdict:  expected 'approximately', got '{REPRODUCED}'" in block
    dropped = copy.deepcopy(expected)
    dropped["rows"] = [r for r in dropped["rows"] if r["id"] != "fig5.flat"]
    [block] = differences(dropped, real_outcomes)
    assert block.startswith("  fig5.flat: new checklist row")
    extra = copy.deepcopy(expected)
    extra["rows"].append(dict(row, id="table1.ideal"))
    [block] = differences(extra, real_outcomes)
    assert "table1.ideal: expected" in block and "no such checklist row" in block


def test_a_perturbed_table_fails_the_pinning(paper_tables):
    """A change in the science as small as 1e-7 relative, in one table value, fails the
    comparison with the stored file -- on that row only."""
    tables = dict(paper_tables)
    table1 = Table(paper_tables["table1"], name="table1")
    table1["min_gamma_deg"] = table1["min_gamma_deg"] * (1 + 1e-7)
    tables["table1"] = table1
    blocks = differences(paper_expectations(), run_checks(tables))
    assert [b.split("\n")[0].strip() for b in blocks] == ["table1.gvf", "table1.gvf_rad",
                                                          "table1.rad"], blocks
    assert all("headline[0]" in b and "verdict" not in b.split("(headline")[0] for b in blocks)


@pytest.mark.full_size
def test_the_cli_tables_grade_the_same(cli_tables, real_outcomes, bound_outcomes):
    """What the test pins (the paper's tables in memory) is what users grade: `standoff
    reproduce --no-render` writes tables whose checklist is identical, text and numbers."""
    from_files = grade_all(cli_tables)
    assert [(o.id, o.verdict, o.standoff, o.detail, o.headline) for o in from_files] == \
        [(o.id, o.verdict, o.standoff, o.detail, o.headline) for o in real_outcomes]
    bound_from_files = attainment.run_attainment_checks(cli_tables)
    assert [(o.id, o.verdict, o.detail, o.headline) for o in bound_from_files] == \
        [(o.id, o.verdict, o.detail, o.headline) for o in bound_outcomes]


@pytest.mark.full_size
def test_the_costly_artifacts_are_what_the_library_computes(tmp_path):
    """The estimators and info tables that the pinning takes from the CLI equal the library's
    in-memory ones, bit for bit, at reduced sizes (10 Monte Carlo runs, 3 sigma_hat samples):
    the CLI adds only the writing. The CLI computes on two threads, the library here on one, so
    this also checks that the tables do not depend on the thread count."""
    core = _core()
    reproduce(tmp_path, "--only", "estimators,info", "--estimator-runs", "10", "--mle-runs", "10",
              "--info-sigma-points", "3", "--threads", "2")
    from_files = load_all(tmp_path)
    in_memory = {**core.compute_artifact("estimators", estimator_runs=10, mle_runs=10, threads=1),
                 **core.compute_artifact("info", info_sigma_points=3, threads=1)}
    for names in COSTLY.values():
        for name in names:
            memory = Table(in_memory[name], name=name)
            assert list(from_files[name]) == list(memory), name
            for column in memory:
                a, b = np.asarray(from_files[name][column]), np.asarray(memory[column])
                if a.dtype.kind in "fc":
                    np.testing.assert_array_equal(a, b, err_msg=f"{name}.{column}")
                else:
                    assert list(a) == list(b), f"{name}.{column}"


def test_the_estimators_table_is_what_the_library_computes(tmp_path):
    """The default tier's check of the CLI's costly-study path (the full-size one is above):
    `standoff reproduce --only estimators` at 10 runs on two threads equals the library's
    in-memory table on one thread, bit for bit."""
    core = _core()
    reproduce(tmp_path, "--only", "estimators", "--estimator-runs", "10", "--mle-runs", "10",
              "--threads", "2")
    from_file = load_all(tmp_path)["estimators"]
    memory = Table(core.compute_artifact("estimators", estimator_runs=10, mle_runs=10,
                                         threads=1)["estimators"], name="estimators")
    assert list(from_file) == list(memory)
    for column in memory:
        a, b = np.asarray(from_file[column]), np.asarray(memory[column])
        if a.dtype.kind in "fc":
            np.testing.assert_array_equal(a, b, err_msg=column)
        else:
            assert list(a) == list(b), column


# -- the report explains its deviations ---------------------------------------------------------
@pytest.mark.full_size
def test_every_row_not_reproduced_says_why_in_the_report(real_tables, real_outcomes, tmp_path):
    """Each row whose verdict is not "reproduced" carries one sentence of why, and that sentence
    is in report.html and report.md themselves (not a path into the repository)."""
    from standoff.checks import CALIBRATED, WHY
    from standoff.report import write_report
    paper = [o for o in real_outcomes if not o.id.startswith("info.")]
    deviating = [o for o in paper if o.verdict != REPRODUCED]
    assert deviating, "expected some rows that are not reproduced"
    for outcome in deviating:
        assert outcome.why, f"{outcome.id} ({outcome.verdict}) has no why"
        assert outcome.why == WHY[outcome.id]
        assert outcome.why.endswith("."), outcome.id
        assert "docs/" not in outcome.why and ".md" not in outcome.why, outcome.id
    assert all(not o.why for o in paper if o.verdict == REPRODUCED)
    # Table 1's μ_gvf row fitted k_p: calibrated, never "reproduced".
    gvf = next(o for o in real_outcomes if o.id == "table1.gvf")
    assert gvf.verdict == CALIBRATED
    assert "k_p fitted to this row" in gvf.detail
    result = write_report(tmp_path, real_tables)
    html = result["html"].read_text(encoding="utf-8")
    markdown = result["markdown"].read_text(encoding="utf-8")
    from html import escape
    for outcome in deviating:
        assert escape(outcome.why) in html, outcome.id
        assert outcome.why.replace("|", "\\|") in markdown, outcome.id


@pytest.mark.full_size
def test_every_info_shortfall_says_why_in_the_report(real_tables, real_outcomes, tmp_path):
    """Where info falls short of its bar, the row says by how much (its detail) and why (one
    sentence of INFO_WHY), and both are in report.html and report.md; the dominance table has a
    verdict for every scenario and sigma_hat."""
    from html import escape
    from standoff.checks import INFO_WHY, info_dominance_rows
    from standoff.report import write_report
    info = [o for o in real_outcomes if o.id.startswith("info.")]
    assert info and all(o.verdict in ("holds", FALLS_SHORT) for o in info)
    for outcome in info:
        assert bool(outcome.why) == (outcome.verdict == FALLS_SHORT), outcome.id
        if outcome.why:
            assert outcome.why == INFO_WHY[outcome.id]
    rows = info_dominance_rows(real_tables)
    assert len(rows) == 3 * 41 and all(r["verdict"] in ("holds", FALLS_SHORT) for r in rows)
    result = write_report(tmp_path, real_tables)
    html = result["html"].read_text(encoding="utf-8")
    markdown = result["markdown"].read_text(encoding="utf-8")
    for outcome in info:
        assert escape(outcome.detail) in html and escape(outcome.statement) in html, outcome.id
        if outcome.why:
            assert escape(outcome.why) in html, outcome.id
            assert outcome.why.replace("|", "\\|") in markdown, outcome.id
    assert html.count("<h3>Dominance, ") == 3
