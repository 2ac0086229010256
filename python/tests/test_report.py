"""The checklist verdicts and the report files."""
from __future__ import annotations

import csv
import math
import os
import re
from pathlib import Path

import numpy as np
import pytest

from standoff import checks, report
from standoff.checks import Check, MissingDataError, Result
from standoff.facts import PAPER_TABLE1, TABLE1_DECIMALS
from standoff.report import (APPROXIMATELY, CHECKS, NO_DATA, NOT_COMPUTED, NOT_REPRODUCED,
                             REPRODUCED, run_checks)
from standoff.tables import ARTIFACTS, Table

CALIBRATED = checks.CALIBRATED


def good_verdict(check_id: str) -> str:
    """What good data earns: "reproduced", except Table 1's μ_gvf row, which k_p was fitted to
    and which is therefore "calibrated" however well it agrees."""
    return CALIBRATED if check_id == "table1.gvf" else REPRODUCED

from conftest import write_all, write_artifact

CHECK_IDS = [c.id for c in CHECKS]


def verdicts(tables):
    return {o.id: o for o in run_checks(tables)}


def _set(columns, mask, column, value):
    columns[column] = np.where(mask, value, columns[column])


def _near(values, target):
    return np.isclose(values, target, rtol=1e-9, atol=1e-12)


# -- every check passes on good data and fails on data that breaks its statement -----------------
def test_good_data_reproduces_every_statement(data, tables_of):
    outcomes = verdicts(tables_of(data))
    assert set(outcomes) == set(CHECK_IDS)
    bad = {i: (o.verdict, o.standoff, o.detail) for i, o in outcomes.items()
           if o.verdict != good_verdict(i)}
    assert not bad
    assert "k_p fitted to this row (fit: reproduced)" in outcomes["table1.gvf"].detail


def _break_crossing(sigma):
    def mutate(d):
        s = d["sec4"]
        rows = (s["quantity"] == "crossing") & _near(s["sigma_hat"], sigma)
        s["value"] = np.where(rows, s["value"] + np.array([-0.6, 0.7] * 2 + [0])[: len(rows)],
                              s["value"])
    return mutate


def _fig10(d, sigma, policy, sep=None):
    t = d["fig10"]
    mask = _near(t["sigma_hat"], sigma) & (t["policy"] == policy)
    if sep is not None:
        mask &= _near(t["separation_deg"], sep)
    return t, mask


def _fig11(d, policy, sep, region=None):
    t = d["fig11"]
    mask = (t["policy"] == policy) & _near(t["separation_deg"], sep)
    if region == "below":
        mask &= t["sigma_hat"] < 10 * (1 - 1e-9)
    elif region == "above":
        mask &= t["sigma_hat"] > 10 * (1 + 1e-9)
    return t, mask


def _scale(t, mask, column, factor):
    t[column] = np.where(mask, t[column] * factor, t[column])


def _b_fig5(d):
    t = d["fig5"]
    rows = _near(t["sigma_hat"], 1.0)
    t["eta_hat"] = np.where(rows, t["eta_hat"] + 0.2 * np.sin(t["gamma_hat_rad"]), t["eta_hat"])


def _b_fig8_r0(d):
    t = d["fig8"]
    rows = _near(t["sigma_hat"], 0.01) & _near(t["r_hat"], 0) & \
        _near(t["gamma_hat_rad"], math.pi / 2)
    _scale(t, rows, "eta_hat", 0.8)


def _b_fig8_gamma0(d):
    t = d["fig8"]
    rows = _near(t["sigma_hat"], 0.01) & (t["sweep"] == "r_hat") & _near(t["r_hat"], 0.25)
    _set(t, rows, "eta_hat", 1.0)


def _sweep_row(d, sweep, index):
    """Row number of the ``index``-th row of a fig9_settling sweep."""
    return np.nonzero(d["fig9_settling"]["sweep"] == sweep)[0][index]


def _b_settling(d):
    d["fig9_settling"]["settling_time_s"][_sweep_row(d, "r_hat", -1)] = 40.0


def _b_fraction(d):
    t = d["fig9"]
    rows = (t["sweep"] == "r_hat") & _near(t["r_hat"], 2.0)
    _scale(t, rows, "rho_max_m", 4.0)


def _b_three_orbits(sigma):
    def mutate(d):
        t, rows = _fig10(d, sigma, "gvf", 30)
        _scale(t, rows, "eta_hat", 0.8)
    return mutate


def _b_circular_gvf(d):
    t, rows = _fig10(d, 1.0, "gvf", 60)
    _set(t, rows, "eta_hat", 0.7)


def _b_circular_rad(d):
    t, rows = _fig10(d, 1.0, "rad", 0)
    _set(t, rows, "eta_hat", 0.8)


def _b_small_separation(d):
    t, rows = _fig10(d, 0.01, "gvf_rad", 0)
    _set(t, rows, "eta_hat", 0.1)


def _b_range_only(d):
    t, rows = _fig10(d, 100.0, "rad", 0)
    _set(t, rows, "eta_hat", 0.6)


def _b_gvf90_best(d):
    t, rows = _fig11(d, "gvf", 90, "below")
    _set(t, rows, "eta_hat", 0.90)


def _b_gamma0(d):
    t, rows = _fig11(d, "rad", 0, "below")
    _set(t, rows, "eta_hat", 0.7)


def _b_rad90_poor(d):
    t, rows = _fig11(d, "rad", 90, "below")
    _set(t, rows, "eta_hat", 0.5)


def _b_rad_best(d):
    t, rows = _fig11(d, "gvf", 90, "above")
    _set(t, rows, "eta_hat", 1.0)


def _b_rad_improves(d):
    t = d["fig11"]
    rows = (t["policy"] == "rad") & _near(t["separation_deg"], 90) & (t["sigma_hat"] >= 10 - 1e-9)
    _set(t, rows, "eta_hat", 0.996)


def _b_gvf099(d):
    t = d["fig11"]
    rows = (t["policy"] == "gvf") & (t["sigma_hat"] > 10 * (1 + 1e-9))
    _set(t, rows, "eta_hat", 0.97)


def _b_table1(policy):
    def mutate(d):
        t = d["table1"]
        t["min_gamma_deg"] = np.where(t["policy"] == policy, 40.0, t["min_gamma_deg"])
    return mutate


def _b_min_range(d):
    t = d["fig3"]
    t["r1_m"] = np.where(t["policy"] == "gvf", t["r1_m"] - 10.0, t["r1_m"])


BREAKERS = {
    "sec4.crossings.0.01": _break_crossing(0.01),
    "sec4.crossings.0.1": _break_crossing(0.1),
    "sec4.threshold": lambda d: d["sec4"]["value"].__setitem__(4, 5.0),
    "fig5.flat": _b_fig5,
    "fig7.closed_form": lambda d: _scale(d["fig7"], np.ones(41, bool), "J_r_min", 1.1),
    "fig8.r0_limit": _b_fig8_r0,
    "fig8.gamma0_below": _b_fig8_gamma0,
    "fig9.settling": _b_settling,
    "fig9.fraction_metre": _b_fraction,
    "fig10.three_orbits.0.01": _b_three_orbits(0.01),
    "fig10.three_orbits.100": _b_three_orbits(100.0),
    "fig10.circular_gvf": _b_circular_gvf,
    "fig10.circular_rad": _b_circular_rad,
    "fig10.small_separation": _b_small_separation,
    "fig10.range_only": _b_range_only,
    "fig11.gvf90_best": _b_gvf90_best,
    "fig11.gamma0_095": _b_gamma0,
    "fig11.rad90_poor": _b_rad90_poor,
    "fig11.rad_best_large": _b_rad_best,
    "fig11.rad_improves": _b_rad_improves,
    "fig11.gvf_099": _b_gvf099,
    "table1.gvf": _b_table1("gvf"),
    "table1.gvf_rad": _b_table1("gvf_rad"),
    "table1.rad": _b_table1("rad"),
    "table1.min_range": _b_min_range,
}


def test_every_check_has_a_breaker():
    assert set(BREAKERS) == set(CHECK_IDS)


@pytest.mark.parametrize("check_id", CHECK_IDS)
def test_breaking_the_data_flips_the_verdict(data, tables_of, check_id):
    assert verdicts(tables_of(data))[check_id].verdict == good_verdict(check_id)
    BREAKERS[check_id](data)
    outcome = verdicts(tables_of(data))[check_id]
    assert outcome.verdict == NOT_REPRODUCED, (outcome.standoff, outcome.detail)


# -- the "approximately" band ---------------------------------------------------------------------
def _real_crossings(d):
    d["sec4"]["value"][:4] = [1.0657, 1.9199, 1.1044, 1.8817]  # the exact roots of Eqs. 29 = 30


def _real_threshold(d):
    d["sec4"]["value"][4] = math.sqrt(3)


def _table1_half_degree(d):
    d["table1"]["min_gamma_deg"][0] = PAPER_TABLE1["gvf"][0] + 0.4


def _settling_28(d):
    d["fig9_settling"]["settling_time_s"][_sweep_row(d, "gamma_hat", -1)] = 28.0


def _gvf_092(d):
    t, rows = _fig10(d, 0.01, "gvf", 0)
    late = rows & (t["t_hat"] > 6 * math.pi)
    _set(t, late, "eta_hat", 0.92)


def _gvf099_one_point(d):
    t, rows = _fig11(d, "gvf", 90, "above")
    index = np.nonzero(rows)[0]
    t["eta_hat"][index[index.size // 2]] = 0.985  # one σ̂ of ten: 90 % hold, off by 0.005


APPROXIMATE = {
    "sec4.crossings.0.01": _real_crossings,
    "sec4.crossings.0.1": _real_crossings,
    "sec4.threshold": _real_threshold,
    "table1.gvf": _table1_half_degree,
    "fig9.settling": _settling_28,
    "fig10.three_orbits.0.01": _gvf_092,
    "fig11.gvf_099": _gvf099_one_point,
}


@pytest.mark.parametrize("check_id", list(APPROXIMATE))
def test_near_misses_are_approximately(data, tables_of, check_id):
    APPROXIMATE[check_id](data)
    outcome = verdicts(tables_of(data))[check_id]
    if check_id == "table1.gvf":  # a near miss of the fitted row stays "calibrated", says so
        assert outcome.verdict == CALIBRATED, (outcome.standoff, outcome.detail)
        assert "(fit: approximately)" in outcome.detail
        return
    assert outcome.verdict == APPROXIMATELY, (outcome.standoff, outcome.detail)


# -- Fig. 9b: the paper's sweeps are graded, the grid beyond the paper is only reported -------------
@pytest.mark.parametrize("sweep, time", [("r_hat", 3.0), ("gamma_hat", 35.0), ("r_hat", np.nan)])
def test_settling_outside_the_window_on_a_sweep_fails(data, tables_of, sweep, time):
    t = data["fig9_settling"]
    row = _sweep_row(data, sweep, 2)
    t["settling_time_s"][row] = time
    t["settled"][row] = 0.0 if np.isnan(time) else 1.0
    outcome = verdicts(tables_of(data))["fig9.settling"]
    assert outcome.verdict == NOT_REPRODUCED, (outcome.standoff, outcome.detail)


def test_grid_rows_do_not_affect_the_settling_verdict(data, tables_of):
    t = data["fig9_settling"]
    grid = t["sweep"] == "grid"
    before = verdicts(tables_of(data))["fig9.settling"]
    assert before.verdict == REPRODUCED
    assert "12 sweep configurations" in before.standoff
    # the synthetic grid already reaches 27 s, beyond the paper's 25 s (+1 sample)
    assert "grid of 36 configurations: 7–27 s, beyond the paper" in before.detail
    t["settling_time_s"] = np.where(grid, 60.0, t["settling_time_s"])
    t["settled"][np.nonzero(grid)[0][-3:]] = 0.0
    t["settling_time_s"][np.nonzero(grid)[0][-3:]] = np.nan
    after = verdicts(tables_of(data))["fig9.settling"]
    assert after.verdict == REPRODUCED and after.standoff == before.standoff
    assert "grid of 36 configurations: 60–60 s, 3 not settled, beyond the paper" in after.detail


def test_settling_without_the_sweep_column_uses_the_grid_axes(data, tables_of):
    t = data["fig9_settling"]
    grid = t["sweep"] == "grid"
    data["fig9_settling"] = {c: v[grid] for c, v in t.items() if c != "sweep"}
    outcome = verdicts(tables_of(data))["fig9.settling"]
    assert outcome.verdict == REPRODUCED
    assert "without a sweep column" in outcome.detail and "grid of 36" in outcome.detail
    assert outcome.standoff.startswith("7–24 s over 12")


def test_settling_falls_back_on_the_curves(data, tables_of):
    outcome = verdicts(tables_of(data, [n for n in data if n != "fig9_settling"]))
    assert outcome["fig9.settling"].verdict == REPRODUCED
    assert "fig9.csv (computed from ρ_max)" in outcome["fig9.settling"].detail


# -- η̂ slightly above 1 in the closed loop (the aircraft dip inside r_min) -------------------------
def _gvf90_point(d, value):
    t, rows = _fig11(d, "gvf", 90, "below")
    t["eta_hat"][np.nonzero(rows)[0][-1]] = value


def test_eta_slightly_above_one_passes_with_a_note(data, tables_of):
    _gvf90_point(data, 1.003)
    outcome = verdicts(tables_of(data))["fig11.gvf90_best"]
    assert outcome.verdict == REPRODUCED, (outcome.standoff, outcome.detail)
    assert "η̂ up to 1.0030 > 1: the aircraft dip inside r_min; see docs/tables.md" in \
        outcome.detail
    assert "0.005" in outcome.tolerance and "r_min" in outcome.tolerance


@pytest.mark.parametrize("value", [1.02, 1.008])
def test_eta_clearly_above_one_is_a_violation(data, tables_of, value):
    _gvf90_point(data, value)
    outcome = verdicts(tables_of(data))["fig11.gvf90_best"]
    assert outcome.verdict == (NOT_REPRODUCED if value > 1 + report.INEQ_MARGIN else
                               APPROXIMATELY), (outcome.standoff, outcome.detail)
    if value > 1.01:
        assert "more than the aircraft's dip inside r_min explains" in outcome.detail
    else:
        assert "the aircraft dip inside r_min" in outcome.detail


def test_fig10_notes_eta_above_one(data, tables_of):
    assert "r_min" not in verdicts(tables_of(data))["fig10.circular_gvf"].detail
    t, rows = _fig10(data, 1.0, "gvf", 90)
    t["eta_hat"][np.nonzero(rows)[0][100]] = 1.0023
    outcome = verdicts(tables_of(data))["fig10.circular_gvf"]
    assert outcome.verdict == REPRODUCED
    assert "η̂ up to 1.0023 > 1: the aircraft dip inside r_min" in outcome.detail


def test_design_numbers_for_gvf_rad_are_not_reproduced(data, tables_of):
    """The commanded-radius-in-both-places reading of μ_gvf_rad gives 60.2/98.0/439.9/550.2,
    too far from the paper's row."""
    t = data["table1"]
    i = list(t["policy"]).index("gvf_rad")
    for column, value in zip(("min_gamma_deg", "max_gamma_deg", "max_r1_m", "max_r2_m"),
                             (60.2, 98.0, 439.9, 550.2)):
        t[column][i] = value
    outcome = verdicts(tables_of(data))["table1.gvf_rad"]
    assert outcome.verdict == NOT_REPRODUCED
    assert f"min γ: 60.20 vs {PAPER_TABLE1['gvf_rad'][0]:.{TABLE1_DECIMALS}f}" in outcome.detail


def test_grading_rules():
    assert report.grade(0.05, 0.05, 0.1) == REPRODUCED
    assert report.grade(0.0500001, 0.05, 0.1) == APPROXIMATELY
    assert report.grade(0.2, 0.05, 0.1) == NOT_REPRODUCED
    assert report.grade(math.nan, 0.05, 0.1) == NOT_REPRODUCED
    assert report.grade_inequality(np.zeros(10)) == REPRODUCED
    assert report.grade_inequality(np.r_[np.zeros(8), 0.005, 0.005]) == APPROXIMATELY
    assert report.grade_inequality(np.r_[np.zeros(7), [0.005] * 3]) == NOT_REPRODUCED
    assert report.grade_inequality(np.r_[np.zeros(9), 0.02]) == NOT_REPRODUCED
    assert report.grade_inequality(np.r_[np.zeros(9), np.nan]) == NOT_REPRODUCED
    assert report.worst(REPRODUCED, APPROXIMATELY) == APPROXIMATELY


# -- missing tables and rows -----------------------------------------------------------------------
def test_missing_artifacts_are_not_computed(data, tables_of):
    present = tables_of(data, [n for n in data if n not in ("fig11", "fig10", "sec4")])
    outcomes = verdicts(present)
    for check_id, outcome in outcomes.items():
        if check_id.startswith(("fig11.", "fig10.", "sec4.crossings")):
            assert outcome.verdict == NOT_COMPUTED and "needs" in outcome.detail
    # the threshold falls back on Fig. 7's curves (√3 → approximately)
    assert outcomes["sec4.threshold"].verdict == APPROXIMATELY
    assert outcomes["sec4.threshold"].standoff.startswith("1.73")


def test_table1_falls_back_on_the_trajectories(data, tables_of):
    outcomes = verdicts(tables_of(data, [n for n in data if n != "table1"]))
    for policy in ("gvf", "gvf_rad", "rad"):
        assert outcomes[f"table1.{policy}"].verdict == good_verdict(f"table1.{policy}")
        assert "fig3.csv (computed)" in outcomes[f"table1.{policy}"].detail
    outcomes = verdicts(tables_of(data, ["fig5"]))
    assert outcomes["table1.gvf"].verdict == NOT_COMPUTED


def test_rows_missing_inside_a_table(data, tables_of):
    t = data["fig10"]
    keep = ~_near(t["sigma_hat"], 1.0)
    data["fig10"] = {c: v[keep] for c, v in t.items()}
    outcomes = verdicts(tables_of(data))
    assert outcomes["fig10.circular_gvf"].verdict == NO_DATA
    assert "σ̂ = 1" in outcomes["fig10.circular_gvf"].detail
    assert outcomes["fig10.three_orbits.0.01"].verdict == REPRODUCED


# -- only missing data is "not computed"; anything else inside a check propagates ---------------
def _nan_epochs(d):
    d["fig8"]["k"] = np.full_like(d["fig8"]["k"], np.nan)  # no final epoch can be found


def _text_eta(d):
    d["fig10"]["eta_hat"] = np.array(["n/a"] * len(d["fig10"]["eta_hat"]))


def _no_r2_column(d):
    del d["fig3"]["r2_m"]
    del d["table1"]  # Table 1 then comes from fig3 too


@pytest.mark.parametrize("malform, error, check_id", [
    (_nan_epochs, ValueError, "fig8.r0_limit"),        # All-NaN slice in np.nanargmax
    (_text_eta, TypeError, "fig10.three_orbits.0.01"),  # text where numbers belong
    (_no_r2_column, KeyError, "table1.gvf"),            # a column the check reads is absent
])
def test_malformed_data_raises_instead_of_not_computed(data, tables_of, malform, error,
                                                       check_id):
    malform(data)
    with pytest.raises(error) as raised:
        run_checks(tables_of(data))
    # the exception says which check met it (the first check reading the malformed table)
    assert any(f"while evaluating check '{check_id}'" in note
               for note in getattr(raised.value, "__notes__", [])), raised.value


def test_a_failing_check_propagates_and_missing_data_does_not(data, tables_of):
    tables = tables_of(data, ["fig7"])

    def broken(_tables):
        return 1 / 0

    def wants_rows(_tables):
        raise MissingDataError("fig7.csv has no rows with sigma_hat=1e9")

    needs = (("fig7",),)
    with pytest.raises(ZeroDivisionError) as raised:
        run_checks(tables, [Check("custom.broken", "s", "p", "t", needs, broken)])
    assert raised.value.__notes__ == ["while evaluating check 'custom.broken' on fig7.csv"]
    [outcome] = run_checks(tables, [Check("custom.rows", "s", "p", "t", needs, wants_rows)])
    assert (outcome.verdict, outcome.detail, outcome.standoff, outcome.headline) == \
        (NO_DATA, "fig7.csv has no rows with sigma_hat=1e9", "—", ())
    # the table being absent is the other "not computed"
    [outcome] = run_checks({}, [Check("custom.rows", "s", "p", "t", needs, wants_rows)])
    assert outcome.verdict == NOT_COMPUTED and outcome.detail == "needs fig7.csv"
    assert checks.NoData is MissingDataError  # the earlier name still works


def test_empty_tables_are_missing_data_not_errors(data, tables_of):
    """A table with the right columns and no rows lacks data; it is not malformed."""
    empty = {name: {c: v[:0] for c, v in columns.items()} for name, columns in data.items()}
    outcomes = verdicts(tables_of(empty))
    assert {o.verdict for o in outcomes.values()} == {NO_DATA}, \
        {i: o.detail for i, o in outcomes.items() if o.verdict != NO_DATA}


def test_every_check_reports_its_headline_numbers(data, tables_of):
    for check in CHECKS:
        assert check.headline, f"{check.id}: Check.headline does not say what the numbers are"
    for outcome in verdicts(tables_of(data)).values():
        assert outcome.headline and all(isinstance(v, float) for v in outcome.headline), \
            outcome.id
    result = checks._check_fig7_closed_form({"fig7": Table(data["fig7"], name="fig7")})
    assert isinstance(result, Result) and result.headline == (0.0, 0.0)


def test_summary_counts_every_verdict(data, tables_of):
    outcomes = run_checks(tables_of(data, ["fig5", "fig7"]))
    counts = report.summary(outcomes)
    assert sum(counts.values()) == len(CHECKS)
    # fig5.flat and fig7.closed_form reproduced; the threshold from Fig. 7 (√3) approximately
    assert counts[REPRODUCED] == 2 and counts[APPROXIMATELY] == 1
    assert counts[NOT_COMPUTED] == len(CHECKS) - 3


# -- the report files -------------------------------------------------------------------------------
def test_html_report_is_self_contained_and_complete(rendered_dir):
    text = (rendered_dir / "report.html").read_text()
    assert text.startswith("<!DOCTYPE html>")
    assert not re.search(r"""(src|href)\s*=\s*["']?(https?:|//|[\w./-]+\.(png|svg|css|js))""",
                         text)
    assert "<script" not in text and "<link" not in text
    assert text.count("data:image/png;base64,") == 10  # the paper's nine and info
    for name in ARTIFACTS:
        assert f"<code>{name}</code>" in text
    assert "0.0.0-synthetic" in text
    assert f"{len(CHECKS)} quantitative statements" in text
    for row in PAPER_TABLE1.values():  # Table 1, paper side, as printed
        for value in row:
            assert f"<td class='num'>{value:.{TABLE1_DECIMALS}f}</td>" in text


def test_markdown_report_references_the_pngs(rendered_dir):
    text = (rendered_dir / "report.md").read_text()
    for name in ("fig3", "table1", "fig5", "fig6", "fig7", "fig8", "fig9", "fig10", "fig11",
                 "info"):
        assert f"]({name}.png)" in text
    for name in ARTIFACTS:
        assert f"`{name}`" in text
    assert f"{len(CHECKS)} statements: {len(CHECKS) - 1} reproduced, 1 calibrated" in text
    assert "**Why:** The phase gain k_p = 0.01275 was fitted" in text


def test_checklist_csv(rendered_dir):
    with (rendered_dir / "checklist.csv").open(newline="") as stream:
        rows = list(csv.DictReader(stream))
    assert list(rows[0])[:4] == ["statement", "paper", "standoff", "verdict"]
    assert [r["id"] for r in rows] == CHECK_IDS
    assert {r["id"]: r["verdict"] for r in rows} == {i: good_verdict(i) for i in CHECK_IDS}
    assert all(r["tolerance"] for r in rows)
    # every row that is not "reproduced" says why, in the checklist itself
    assert all(r["why"] for r in rows if r["verdict"] != REPRODUCED)
    assert not any(r["why"] for r in rows if r["verdict"] == REPRODUCED)


def test_report_on_a_partial_folder(tmp_path, data):
    write_all(tmp_path, data, names=["fig6", "fig7"])
    result = report.write_report(tmp_path)
    assert result["missing"] == [n for n in ARTIFACTS if n not in ("fig6", "fig7")]
    html = result["html"].read_text()
    md = result["markdown"].read_text()
    for name in result["missing"]:
        assert f"<code>{name}.csv</code> missing" in html
        assert f"`{name}.csv` missing" in md
    assert "figure not rendered" in html and "artifact missing" in html
    assert NOT_COMPUTED in html
    with result["checklist"].open(newline="") as stream:
        rows = list(csv.DictReader(stream))
    assert sum(r["verdict"] == NOT_COMPUTED for r in rows) == len(CHECKS) - 2


def test_report_flags_mixed_versions_and_stale_images(tmp_path, data):
    write_artifact(tmp_path, "fig6", data["fig6"], version="1.0.0")
    write_artifact(tmp_path, "fig7", data["fig7"], version="1.1.0")
    from standoff import figures
    figures.save_figure(figures.fig7(tmp_path), tmp_path, "fig7")
    later = (tmp_path / "fig7.png").stat().st_mtime + 10
    os.utime(tmp_path / "fig7.csv", (later, later))
    html = report.write_report(tmp_path)["html"].read_text()
    assert "mixed: 1.0.0 (fig6); 1.1.0 (fig7)" in html
    assert "image older than its table" in html


def test_docs_list_every_column():
    docs = Path(__file__).resolve().parents[2] / "docs" / "tables.md"
    if not docs.is_file():
        pytest.skip("docs/tables.md is not beside this checkout")
    text = docs.read_text()
    for name, spec in ARTIFACTS.items():
        assert f"## {name} " in text, name
        section = text.split(f"## {name} ", 1)[1].split("\n## ", 1)[0]
        for column in spec.columns:
            assert f"`{column}`" in section, (name, column)
    for column in report.CHECKLIST_COLUMNS:
        assert f"`{column}`" in text


# -- one module per artifact ------------------------------------------------------------------------
def test_a_new_artifacts_checks_are_one_module_and_one_registration(data, tables_of):
    """A module with CHECKS and WHY, registered by listing it, is graded and explained like the
    paper's own (here: a made-up artifact "fig6" statement on the real synthetic table)."""
    import types

    def check_fig6_bounded(tables):
        top = float(np.max(tables["fig6"]["J_r"]))
        return Result(f"max Ĵ_r = {top:.3f}", NOT_REPRODUCED if top > 0.5 else REPRODUCED,
                      "largest Ĵ_r", (top,))

    module = types.ModuleType("fig6_checks")
    module.CHECKS = (Check("fig6.bounded", "Fig. 6: Ĵ_r ≤ 1/2", "≤ 0.5", "max ≤ 0.5",
                           (("fig6",),), check_fig6_bounded, "max Ĵ_r"),)
    module.WHY = {"fig6.bounded": "Ĵ_r reaches 1 as r̂ grows (Eq. 29)."}
    registered = checks.collect(checks.ARTIFACT_CHECKS + (module,))
    assert [c.id for c in registered] == CHECK_IDS + ["fig6.bounded"]
    outcome = run_checks(tables_of(data), registered)[-1]
    assert outcome.verdict == NOT_REPRODUCED and outcome.why == module.WHY["fig6.bounded"]
    assert run_checks({}, registered)[-1].verdict == NOT_COMPUTED
    with pytest.raises(ValueError, match="registered twice: fig6.bounded"):
        checks.collect((module, module))


def test_the_artifact_modules_register_the_checklist_in_report_order():
    assert checks.CHECKS == checks.collect(checks.ARTIFACT_CHECKS)
    for module in checks.ARTIFACT_CHECKS:
        artifact = module.__name__.rsplit(".", 1)[1]
        # every check of a module grades its artifact (table1's min_range reads fig3 too)
        assert all(c.id.split(".")[0] == artifact for c in module.CHECKS), artifact
        assert set(module.WHY) <= {c.id for c in module.CHECKS}, artifact
    assert checks.WHY == {c.id: c.why for c in checks.CHECKS if c.why}
