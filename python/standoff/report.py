"""The reproduction report: a checklist of the paper's quantitative statements, each with
standoff's number and a verdict computed from the tables, plus every figure with its caption.

Outputs (beside the tables): ``report.html`` (self-contained: images as base64 data URIs, CSS
inline, no scripts, no network), ``report.md`` (references the PNGs beside it) and
``checklist.csv`` (statement, paper, standoff, verdict, tolerance, detail, id).

Verdicts: ``reproduced``, ``approximately``, ``not reproduced``; a check whose tables are absent
says ``not computed (artifact missing)``, one whose tables lack the rows it needs says ``not
computed (data missing)``.  Each check documents its tolerance (``Check.tolerance``); the
general rules are

* numbers the paper prints (Table 1, the Sec. IV crossings): reproduced within the paper's
  rounding (half a unit of its last digit), approximately within a stated looser bound;
* "≈ v" or "= v" on the unit η̂ axis, read off the paper's plots: reproduced if |η̂ − v| ≤ 0.05,
  approximately if ≤ 0.10 (:data:`ETA_TOL`, :data:`ETA_TOL_APPROX`);
* inequalities (η̂ > 0.99, 0.95 < η̂ < 1, "best"): reproduced if they hold at every point,
  approximately if they hold at ≥ 80 % of the points and are violated by ≤ 0.01 elsewhere
  (:data:`INEQ_FRACTION`, :data:`INEQ_MARGIN`); "best" allows ties within 1e-6;
* η̂ slightly above 1 in the closed-loop (moving-target) runs is physics, not a defect: the
  turn-limited loop dips inside r_min, and closer measurements carry more information than the
  ideal's at r_min.  The paper's "η̂ < 1" is the bound for r ≥ r_min, so an upper bound η̂ < 1
  is not counted as violated by an excess ≤ 0.005 (:data:`ETA_EXCESS_TOL`), and any excess up
  to 0.01 (:data:`ETA_EXCESS_NOTE`) is explained in the check's detail (see docs/tables.md).
"""
from __future__ import annotations

import base64
import csv
import html
import io
import json
import math
import os
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, Callable, Mapping, Sequence

import numpy as np

from .tables import (ARTIFACTS, Table, TableError, load_all, settling_parts,
                     standoff_versions)

__all__ = [
    "APPROXIMATELY", "CHECKS", "Check", "NOT_COMPUTED", "NO_DATA", "NOT_REPRODUCED", "Outcome",
    "REPRODUCED", "VERDICTS", "CAPTIONS", "run_checks", "summary", "table1_comparison",
    "write_checklist", "write_report",
]

REPRODUCED = "reproduced"
APPROXIMATELY = "approximately"
NOT_REPRODUCED = "not reproduced"
NOT_COMPUTED = "not computed (artifact missing)"
NO_DATA = "not computed (data missing)"
VERDICTS = (REPRODUCED, APPROXIMATELY, NOT_REPRODUCED, NO_DATA, NOT_COMPUTED)
_RANK = {REPRODUCED: 0, APPROXIMATELY: 1, NOT_REPRODUCED: 2}

# -- tolerances ---------------------------------------------------------------------------------
ETA_TOL = 0.05          # "≈ v" on the η̂ axis: reproduced
ETA_TOL_APPROX = 0.10   # ... approximately
INEQ_FRACTION = 0.8     # inequality: approximately if it holds at this fraction of points ...
INEQ_MARGIN = 0.01      # ... and is violated by at most this much elsewhere
TIE = 1e-6              # "best" allows ties this close
TABLE1_DEG = 0.05       # Table 1 printed to 0.1 deg / 0.1 m: half a unit of the last digit
TABLE1_M = 0.05
TABLE1_DEG_APPROX = 1.0
TABLE1_REL_APPROX = 0.01
CROSSING_TOL = 0.05     # "1.1", "1.8": half a unit of the last digit
CROSSING_REL_APPROX = 0.10
THRESHOLD_REL = 0.05    # "σ̂ ≤ 2" read off Fig. 7's log axis
THRESHOLD_FACTOR_APPROX = 1.25
SETTLING_WINDOW_S = (5.0, 25.0)
SETTLING_SLACK_S = 1.0  # one sample period (T_s = 1 s): settling is counted in whole epochs
SETTLING_WINDOW_APPROX_S = (4.0, 30.0)
ETA_EXCESS_TOL = 0.005  # "η̂ < 1" (closed loop): an excess this small does not count
ETA_EXCESS_NOTE = 0.01  # an excess up to this is explained (dip inside r_min) in the detail
FLAT_TOL = 0.01         # "no effect" on the η̂ axis
FLAT_TOL_APPROX = 0.05
CLOSED_FORM_TOL = 1e-6
CLOSED_FORM_TOL_APPROX = 1e-3
SIX_PI = 6 * math.pi

PAPER_TABLE1 = {  # policy -> (min γ deg, max γ deg, max r1 m, max r2 m)
    "gvf": (56.6, 147.1, 300.0, 300.0),
    "gvf_rad": (58.1, 100.5, 440.5, 556.8),
    "rad": (90.0, 90.0, 488.8, 634.8),
}
#: (column, mathtext label, unit, kind, plain-text label)
TABLE1_QUANTITIES = (
    ("min_gamma_deg", r"min $\gamma$", "deg", "deg", "min γ"),
    ("max_gamma_deg", r"max $\gamma$", "deg", "deg", "max γ"),
    ("max_r1_m", r"max $r_1$", "m", "m", "max r₁"),
    ("max_r2_m", r"max $r_2$", "m", "m", "max r₂"),
)
POLICY_TEXT = {"gvf": "μ_gvf", "gvf_rad": "μ_gvf_rad", "rad": "μ_rad"}


class NoData(Exception):
    """A present table lacks the rows a check needs."""


def worst(*verdicts: str) -> str:
    return max(verdicts, key=lambda v: _RANK.get(v, 3))


def grade(error: float, reproduced: float, approximately: float) -> str:
    """Verdict for a non-negative error against two bounds (inclusive, with float slack)."""
    if error is None or not np.isfinite(error):
        return NOT_REPRODUCED
    if error <= reproduced * (1 + 1e-9) + 1e-12:
        return REPRODUCED
    if error <= approximately * (1 + 1e-9) + 1e-12:
        return APPROXIMATELY
    return NOT_REPRODUCED


def grade_inequality(violations: np.ndarray) -> str:
    """``violations``: per point, by how much the inequality fails (≤ 0 where it holds)."""
    v = np.asarray(violations, dtype=float)
    if v.size == 0:
        raise NoData("no points to test")
    v = np.where(np.isnan(v), np.inf, v)
    holds = v <= 1e-12
    if holds.all():
        return REPRODUCED
    if holds.mean() >= INEQ_FRACTION and v.max() <= INEQ_MARGIN:
        return APPROXIMATELY
    return NOT_REPRODUCED


def _g(x: float) -> str:
    return "nan" if x is None or not np.isfinite(x) else f"{x:.4g}"


def _sigma_text(s: float) -> str:
    return f"σ̂={s:g}"


def _angle_text(value: float) -> str:
    """An angle in rad as plain text, as a multiple of π when it is one (π/8, 3π/8, π)."""
    if abs(value) < 1e-12:
        return "0"
    for d in (1, 2, 3, 4, 6, 8, 12, 16):
        n = value / math.pi * d
        if abs(n - round(n)) < 1e-6:
            n = int(round(n))
            top = ("-" if n < 0 else "") + ("π" if abs(n) == 1 else f"{abs(n)}π")
            return top if d == 1 else f"{top}/{d}"
    return f"{value:.3g} rad"


# -- data access --------------------------------------------------------------------------------
def _rows(table: Table, **conditions) -> Table:
    rows = table.where(**conditions)
    if rows.nrows == 0:
        shown = ", ".join(f"{k}={v}" for k, v in conditions.items())
        raise NoData(f"{table.name}.csv has no rows with {shown}")
    return rows


def _sigma(table: Table, target: float) -> float:
    """The σ̂ value of the table closest to ``target`` (within 1 % in log), else NoData."""
    values = table.unique("sigma_hat")
    values = values[values > 0]
    if values.size:
        best = values[np.argmin(np.abs(np.log10(values) - math.log10(target)))]
        if abs(math.log10(best) - math.log10(target)) < 0.005:
            return float(best)
    raise NoData(f"{table.name}.csv has no σ̂ = {target:g}")


def _final(rows: Table, value: str = "eta_hat", order: str = "k") -> float:
    return float(rows[value][np.nanargmax(rows[order])])


def _excess_note(values: Any) -> str:
    """For the closed-loop η̂ of fig10/fig11: a note when η̂ exceeds 1 (explained up to
    1 + ETA_EXCESS_NOTE by the aircraft's dip inside r_min), else ""."""
    v = np.asarray(values, dtype=float)
    v = v[np.isfinite(v)]
    if v.size == 0 or v.max() <= 1.0 + 1e-12:
        return ""
    peak = float(v.max())
    if peak <= 1.0 + ETA_EXCESS_NOTE + 1e-12:
        return f"η̂ up to {peak:.4f} > 1: the aircraft dip inside r_min; see docs/tables.md"
    return (f"η̂ up to {peak:.4f} > 1, more than the aircraft's dip inside r_min explains "
            f"(≤ {1 + ETA_EXCESS_NOTE:g}); see docs/tables.md")


def _with_note(detail: str, values: Any) -> str:
    note = _excess_note(values)
    return f"{detail}; {note}" if note and detail else note or detail


def _upper_violation(values: np.ndarray) -> np.ndarray:
    """By how much "η̂ < 1" fails per point: an excess ≤ ETA_EXCESS_TOL does not count (the
    closed loop dips inside r_min), a larger one counts in full."""
    excess = np.asarray(values, dtype=float) - 1.0
    return np.where(excess <= ETA_EXCESS_TOL + 1e-12, 0.0, excess)


# -- Table 1 ------------------------------------------------------------------------------------
def _table1_from_fig3(fig3: Table) -> dict[str, dict[str, float]]:
    out = {}
    for policy in fig3.unique("policy"):
        rows = fig3.where(policy=policy)
        gamma = np.degrees(np.unwrap(rows.sorted_by("k")["gamma_rad"]))
        out[str(policy)] = {"min_gamma_deg": float(np.nanmin(gamma)),
                            "max_gamma_deg": float(np.nanmax(gamma)),
                            "max_r1_m": float(np.nanmax(rows["r1_m"])),
                            "max_r2_m": float(np.nanmax(rows["r2_m"]))}
    return out


def table1_comparison(tables: Mapping[str, Table]) -> list[dict[str, Any]]:
    """One dict per policy: ``standoff``/``paper``/``grades`` keyed by Table-1 column, the row
    ``verdict``, the ``source`` of standoff's numbers and a ``detail`` text.  standoff's numbers
    come from table1.csv, else are computed from fig3.csv; the paper's are those printed in the
    paper (a mismatch with table1.csv's paper_* columns is reported in ``detail``)."""
    if "table1" in tables:
        table = tables["table1"]
        ours = {str(p): {q[0]: float(table.where(policy=p)[q[0]][0]) for q in TABLE1_QUANTITIES}
                for p in table.unique("policy")}
        source = "table1.csv"
    elif "fig3" in tables:
        ours, source = _table1_from_fig3(tables["fig3"]), "fig3.csv (computed)"
    else:
        return []
    rows = []
    for policy in list(PAPER_TABLE1) + [p for p in ours if p not in PAPER_TABLE1]:
        if policy not in ours:
            continue
        paper = dict(zip((q[0] for q in TABLE1_QUANTITIES), PAPER_TABLE1.get(policy, [np.nan] * 4)))
        grades, notes = {}, []
        for key, _math, unit, kind, label in TABLE1_QUANTITIES:
            value, reference = ours[policy][key], paper[key]
            if not np.isfinite(reference):
                grades[key] = NOT_REPRODUCED
                continue
            error = abs(value - reference)
            if kind == "deg":
                grades[key] = grade(error, TABLE1_DEG, TABLE1_DEG_APPROX)
            else:
                grades[key] = grade(error / abs(reference) if reference else error,
                                    TABLE1_M / abs(reference), TABLE1_REL_APPROX)
            if grades[key] != REPRODUCED:
                notes.append(f"{label}: {value:.2f} vs {reference:.1f} {unit} "
                             f"(Δ = {value - reference:+.2f})")
        if source == "table1.csv":
            printed = tables["table1"].where(policy=policy)
            for key, *_ in TABLE1_QUANTITIES:
                column = "paper_" + key
                if column in printed and np.isfinite(paper[key]) and \
                        abs(float(printed[column][0]) - paper[key]) > 1e-9:
                    notes.append(f"table1.csv says paper {key} = {printed[column][0]:g}, "
                                 f"the paper prints {paper[key]:g}")
            if "fig3" in tables and policy in tables["fig3"].unique("policy"):
                derived = _table1_from_fig3(tables["fig3"])[policy]
                gap = max(abs(derived[k] - ours[policy][k]) for k in derived)
                if gap > 0.01:
                    notes.append(f"fig3.csv gives values up to {gap:.3g} away from table1.csv")
        rows.append({"policy": policy, "standoff": ours[policy], "paper": paper,
                     "grades": grades, "verdict": worst(*grades.values()), "source": source,
                     "detail": "; ".join(notes)})
    return rows


# -- checks -------------------------------------------------------------------------------------
Result = tuple  # (standoff value text, verdict, detail)


@dataclass(frozen=True)
class Check:
    """One quantitative statement of the paper.

    ``needs`` lists alternatives: the check runs when every artifact of at least one
    alternative is present (e.g. ``(("table1",), ("fig3",))``)."""

    id: str
    statement: str
    paper: str
    tolerance: str
    needs: tuple[tuple[str, ...], ...]
    function: Callable[[Mapping[str, Table]], Result]


@dataclass
class Outcome:
    id: str
    statement: str
    paper: str
    standoff: str
    verdict: str
    detail: str
    tolerance: str
    artifacts: list[str] = field(default_factory=list)


def _crossings_check(sigma: float):
    def check(tables):
        sec4 = tables["sec4"]
        rows = _rows(sec4, quantity="crossing")
        s = _sigma(rows, sigma)
        values = np.sort(rows.where(sigma_hat=s)["value"])
        text = ", ".join(f"{v:.3f}" for v in values)
        paper = (1.1, 1.8)
        if len(values) != 2:
            return text or "none", NOT_REPRODUCED, f"{len(values)} crossing(s), the paper has 2"
        verdicts = []
        for v, p in zip(values, paper):
            if abs(v - p) <= CROSSING_TOL + 1e-12:
                verdicts.append(REPRODUCED)
            elif abs(v - p) <= CROSSING_REL_APPROX * p:
                verdicts.append(APPROXIMATELY)
            else:
                verdicts.append(NOT_REPRODUCED)
        detail = "; ".join(f"{v:.3f} vs {p} (Δ = {v - p:+.3f})" for v, p in zip(values, paper))
        return text, worst(*verdicts), detail
    return check


def _threshold_from_fig7(fig7: Table) -> float | None:
    from .figures import _log_crossing  # shared with the figure annotation
    t = fig7.sorted_by("sigma_hat")
    return _log_crossing(t["sigma_hat"], t["J_gamma_min"], t["J_r_min"])


def _check_threshold(tables):
    notes = []
    value = None
    if "sec4" in tables:
        rows = tables["sec4"].where(quantity="phase_range_threshold")
        if rows.nrows:
            value = float(rows["value"][0])
            notes.append("from sec4.csv")
    if "fig7" in tables:
        crossing = _threshold_from_fig7(tables["fig7"])
        if crossing is not None:
            notes.append(f"Fig. 7 curves cross at σ̂ = {crossing:.3f}")
            if value is None:
                value = crossing
    if value is None:
        raise NoData("no phase_range_threshold row in sec4.csv and no crossing in fig7.csv")
    error = abs(value - 2.0) / 2.0
    factor = max(value / 2.0, 2.0 / value) if value > 0 else math.inf
    if error <= THRESHOLD_REL:
        verdict = REPRODUCED
    elif factor <= THRESHOLD_FACTOR_APPROX:
        verdict = APPROXIMATELY
    else:
        verdict = NOT_REPRODUCED
    notes.append(f"{100 * (value - 2) / 2:+.1f} % from 2 (exact value √3 = 1.732 from "
                 "Eqs. 31, 32)")
    return f"{value:.4g}", verdict, "; ".join(notes)


def _check_fig5_flat(tables):
    fig5 = tables["fig5"]
    s1, s100 = _sigma(fig5, 1.0), _sigma(fig5, 100.0)
    rows = fig5.where(sigma_hat=s1)
    phase_effect = float(np.max([np.ptp(rows.where(r_hat=r)["eta_hat"])
                                 for r in rows.unique("r_hat")]))
    rows = fig5.where(sigma_hat=s100)
    range_effect = float(np.max([np.ptp(rows.where(gamma_hat_rad=g)["eta_hat"])
                                 for g in rows.unique("gamma_hat_rad")]))
    verdict = worst(grade(phase_effect, FLAT_TOL, FLAT_TOL_APPROX),
                    grade(range_effect, FLAT_TOL, FLAT_TOL_APPROX))
    return (f"phase effect {phase_effect:.2g} (σ̂=1), range effect {range_effect:.2g} (σ̂=100)",
            verdict, "largest change of η̂_D along γ̂ at fixed r̂ (σ̂ = 1) and along r̂ at "
                     "fixed γ̂ (σ̂ = 100)")


def _check_fig7_closed_form(tables):
    t = tables["fig7"]
    s = t["sigma_hat"]
    keep = np.isfinite(s)
    jr = s ** 2 / (s ** 2 + 1)
    jg = 4 * s ** 2 / (s ** 2 + 1) ** 2
    error_r = float(np.max(np.abs(t["J_r_min"] - jr)[keep]))
    error_g = float(np.max(np.abs(t["J_gamma_min"] - jg)[keep]))
    verdict = worst(grade(error_r, CLOSED_FORM_TOL, CLOSED_FORM_TOL_APPROX),
                    grade(error_g, CLOSED_FORM_TOL, CLOSED_FORM_TOL_APPROX))
    return (f"max |Δ| = {error_r:.2g} (Ĵ_r), {error_g:.2g} (Ĵ_γ)", verdict,
            f"over {int(keep.sum())} σ̂ values in [{np.nanmin(s):g}, {np.nanmax(s):g}]")


def _check_fig8_r0(tables):
    fig8 = tables["fig8"]
    rows = _rows(fig8, r_hat=0.0)
    finals, t_end = [], math.inf
    for s in rows.unique("sigma_hat"):
        for g in rows.where(sigma_hat=s).unique("gamma_hat_rad"):
            line = rows.where(sigma_hat=s, gamma_hat_rad=g)
            finals.append((_final(line), f"{_sigma_text(s)}, γ̂={_angle_text(g)}"))
            t_end = min(t_end, float(np.nanmax(line["t_hat"])))
    # the farthest from 1 (a nan counts as farthest)
    worst_value, where = max(finals, key=lambda f: abs(1 - f[0]) if np.isfinite(f[0]) else np.inf)
    error = abs(1.0 - worst_value) if np.isfinite(worst_value) else math.inf
    detail = f"lowest final η̂ at {where}; curves end at t̂ ≥ {t_end:.3g}"
    if t_end < SIX_PI - 1e-9:
        detail += " (shorter than three orbits)"
    return f"min final η̂ = {_g(worst_value)}", grade(error, ETA_TOL, ETA_TOL_APPROX), detail


def _check_fig8_gamma0(tables):
    fig8 = tables["fig8"]
    rows = _rows(fig8, sweep="r_hat")
    rows = rows.mask(rows["r_hat"] > 1e-12)
    if rows.nrows == 0:
        raise NoData("fig8.csv has no r̂ > 0 rows")
    verdicts, parts = [], []
    for s in rows.unique("sigma_hat"):
        group = rows.where(sigma_hat=s)
        if s <= 1.0 + 1e-9:
            peak = float(np.max(group["eta_hat"]))  # a nan fails the check
            if peak < 0.99:
                verdicts.append(REPRODUCED)
            elif peak < 1.0 - 1e-9:
                verdicts.append(APPROXIMATELY)
            else:
                verdicts.append(NOT_REPRODUCED)
            parts.append(f"{_sigma_text(s)}: max η̂ {peak:.4f}")
        elif s >= 10.0 - 1e-9:
            finals = [_final(group.where(r_hat=r)) for r in group.unique("r_hat")]
            low = float(np.min(finals))
            verdicts.append(grade(abs(1 - low), ETA_TOL, ETA_TOL_APPROX))
            parts.append(f"{_sigma_text(s)}: min final η̂ {low:.4f} (→ 1)")
    if not verdicts:
        raise NoData("fig8.csv has neither σ̂ ≤ 1 nor σ̂ ≥ 10")
    return "; ".join(parts), worst(*verdicts), ("σ̂ ≤ 1: η̂ must stay below 1 at every step "
                                                "(< 0.99 reproduced, < 1 approximately); "
                                                "σ̂ ≥ 10: final η̂ ≈ 1")


def _settling_times(tables) -> tuple[np.ndarray, np.ndarray, str, str]:
    """Settling times of the paper's two sweeps (r̂ at γ̂ = 0, γ̂ at r̂ = 0): (times, settled,
    source, a note on the r̂ × γ̂ grid beyond the paper or "")."""
    grid_note = ""
    if "fig9_settling" in tables:
        r_rows, g_rows, grid, derived = settling_parts(tables["fig9_settling"])
        if grid.nrows:
            ok = grid["settled"] > 0.5
            times = grid["settling_time_s"][ok & np.isfinite(grid["settling_time_s"])]
            span = f"{times.min():g}–{times.max():g} s" if times.size else "none settled"
            unsettled = int((~ok).sum())
            grid_note = (f"grid of {grid.nrows} configurations: {span}"
                         + (f", {unsettled} not settled" if unsettled and times.size else "")
                         + ", beyond the paper")
        if r_rows.nrows or g_rows.nrows:
            rows = [t for t in (r_rows, g_rows) if t.nrows]
            source = ("fig9_settling.csv, r_hat and gamma_hat sweeps" if not derived else
                      "fig9_settling.csv without a sweep column: the grid's γ̂ = 0 and r̂ = 0 "
                      "lines")
            return (np.concatenate([t["settling_time_s"] for t in rows]),
                    np.concatenate([t["settled"] > 0.5 for t in rows]), source, grid_note)
        if "fig9" not in tables:
            raise NoData("fig9_settling.csv has no r_hat / gamma_hat sweep rows"
                         + (f" ({grid_note})" if grid_note else ""))
    t = tables["fig9"]
    times, settled = [], []
    for sweep in t.unique("sweep"):
        rows = t.where(sweep=sweep)
        column = "r_hat" if sweep == "r_hat" else "gamma_hat_rad"
        for value in rows.unique(column):
            line = rows.where(**{column: value}).sorted_by("t_s")
            above = np.nonzero(~(line["rho_max_m"] <= 2.0))[0]
            first = 0 if above.size == 0 else above[-1] + 1
            settled.append(first < line.nrows)
            times.append(float(line["t_s"][first]) if first < line.nrows else math.nan)
    return (np.array(times), np.array(settled, dtype=bool), "fig9.csv (computed from ρ_max)",
            grid_note)


def _check_fig9_settling(tables):
    times, settled, source, grid_note = _settling_times(tables)
    if times.size == 0:
        raise NoData("no settling times")
    ok = times[settled & np.isfinite(times)]
    unsettled = int((~settled).sum())
    low = float(ok.min()) if ok.size else math.nan
    high = float(ok.max()) if ok.size else math.nan
    text = f"{low:g}–{high:g} s over {times.size} sweep configurations"
    if unsettled:
        text += f", {unsettled} not settled"
    lo, hi = SETTLING_WINDOW_S
    if unsettled or not ok.size:
        verdict = NOT_REPRODUCED
    elif low >= lo - SETTLING_SLACK_S and high <= hi + SETTLING_SLACK_S:
        verdict = REPRODUCED
    elif low >= SETTLING_WINDOW_APPROX_S[0] and high <= SETTLING_WINDOW_APPROX_S[1]:
        verdict = APPROXIMATELY
    else:
        verdict = NOT_REPRODUCED
    return text, verdict, f"from {source}" + (f"; {grid_note}" if grid_note else "")


def _check_fig9_fraction(tables):
    fig9 = tables["fig9"]
    rows = _rows(fig9, sweep="r_hat")
    radii = rows.unique("r_hat")
    if 0.0 not in radii or len(radii) < 2:
        raise NoData("fig9.csv needs r̂ = 0 and r̂ > 0 in the r_hat sweep")
    lines = {r: rows.where(r_hat=r).sorted_by("t_s") for r in radii}
    t_end = min(float(np.nanmax(line["t_s"])) for line in lines.values())
    final = {r: float(np.interp(t_end, line["t_s"], line["rho_max_m"]))
             for r, line in lines.items()}
    gap = max(final[r] - final[0.0] for r in radii if r > 0)
    verdict = REPRODUCED if gap < 1.0 else APPROXIMATELY if gap < 2.0 else NOT_REPRODUCED
    return (f"max Δρ_max = {gap:.3f} m at t = {t_end:g} s", verdict,
            f"ρ_max at the end: {final[0.0]:.3f} m (r̂ = 0) to {max(final.values()):.3f} m")


def _check_fig10_three_orbits(sigma: float):
    def check(tables):
        fig10 = tables["fig10"]
        s = _sigma(fig10, sigma)
        rows = _rows(fig10, sigma_hat=s, policy="gvf")
        late = rows.mask(rows["t_hat"] > SIX_PI)
        if late.nrows == 0:
            raise NoData("fig10.csv has no t̂ > 6π")
        lows = {sep: float(np.nanmin(late.where(separation_deg=sep)["eta_hat"]))
                for sep in late.unique("separation_deg")}
        sep, low = min(lows.items(), key=lambda kv: kv[1])
        error = float(np.max(np.abs(1 - late["eta_hat"])))
        detail = f"lowest at γ_des = {sep:g}°; γ_des present: " + \
                 ", ".join(f"{v:g}°" for v in lows)
        return (f"min η̂ for t̂ > 6π = {low:.4f}", grade(error, ETA_TOL, ETA_TOL_APPROX),
                _with_note(detail, late["eta_hat"]))
    return check


def _check_fig10_circular_gvf(tables):
    fig10 = tables["fig10"]
    rows = _rows(fig10, sigma_hat=_sigma(fig10, 1.0), policy="gvf")
    error = float(np.max(np.abs(rows["eta_hat"] - 1.0)))
    return (f"max |η̂ − 1| = {error:.3g}", grade(error, ETA_TOL, ETA_TOL_APPROX),
            _with_note(f"over all k and γ_des ({rows.nrows} points)", rows["eta_hat"]))


def _check_fig10_circular_rad(tables):
    fig10 = tables["fig10"]
    s = _sigma(fig10, 1.0)
    values = {p: _rows(fig10, sigma_hat=s, policy=p, separation_deg=0.0)["eta_hat"]
              for p in ("gvf_rad", "rad")}
    errors = {p: float(np.max(np.abs(v - 1.0))) for p, v in values.items()}
    error = max(errors.values())
    return (", ".join(f"{POLICY_TEXT[p]}: max |η̂ − 1| = {e:.3g}" for p, e in errors.items()),
            grade(error, ETA_TOL, ETA_TOL_APPROX),
            _with_note("σ̂ = 1, γ_des = 0, all k", np.concatenate(list(values.values()))))


def _finals_by_separation(rows: Table) -> tuple[np.ndarray, np.ndarray]:
    seps = rows.unique("separation_deg")
    return seps, np.array([_final(rows.where(separation_deg=sep)) for sep in seps])


def _check_fig10_small_separation(tables):
    fig10 = tables["fig10"]
    s = _sigma(fig10, 0.01)
    verdicts, parts, all_finals = [], [], []
    for policy in ("gvf_rad", "rad"):
        seps, finals = _finals_by_separation(_rows(fig10, sigma_hat=s, policy=policy))
        all_finals.append(finals)
        if len(seps) < 2:
            raise NoData(f"fig10.csv has fewer than two γ_des for {policy}")
        if np.all(np.diff(finals) < 0):
            verdicts.append(REPRODUCED)
        elif finals[0] > finals[-1]:
            verdicts.append(APPROXIMATELY)
        else:
            verdicts.append(NOT_REPRODUCED)
        parts.append(f"{POLICY_TEXT[policy]}: " + " > ".join(f"{v:.3f}" for v in finals))
    return "; ".join(parts), worst(*verdicts), _with_note(
        "final η̂ by increasing γ_des; reproduced if strictly decreasing, approximately if the "
        "smallest γ_des still beats the largest", np.concatenate(all_finals))


def _check_fig10_range_only(tables):
    fig10 = tables["fig10"]
    s = _sigma(fig10, 100.0)
    verdicts, parts, all_finals = [], [], []
    for policy in ("gvf_rad", "rad"):
        seps, finals = _finals_by_separation(_rows(fig10, sigma_hat=s, policy=policy))
        all_finals.append(finals)
        at90 = [f for sep, f in zip(seps, finals) if abs(sep - 90) < 1e-9]
        if not at90:
            raise NoData(f"fig10.csv has no γ_des = 90° for {policy}")
        verdicts.append(grade(1 - float(np.min(finals)), ETA_TOL, ETA_TOL_APPROX))
        gap = float(np.nanmax(finals)) - at90[0]
        verdicts.append(grade(gap, 1e-3, INEQ_MARGIN))
        parts.append(f"{POLICY_TEXT[policy]}: min final {np.nanmin(finals):.4f}, "
                     f"at 90° {at90[0]:.4f}")
    return "; ".join(parts), worst(*verdicts), _with_note(
        "all γ_des ≈ 1 at the end (tolerance 0.05/0.10), and γ_des = 90° the best (within "
        "1e-3 reproduced, 0.01 approximately)", np.concatenate(all_finals))


def _fig11_lines(fig11: Table) -> tuple[np.ndarray, dict[tuple[str, float], np.ndarray]]:
    sigmas = fig11.unique("sigma_hat")
    lines = {}
    for policy in fig11.unique("policy"):
        for sep in fig11.where(policy=policy).unique("separation_deg"):
            rows = fig11.where(policy=policy, separation_deg=sep)
            values = np.full(len(sigmas), np.nan)
            index = np.searchsorted(sigmas, rows["sigma_hat"])
            values[np.clip(index, 0, len(sigmas) - 1)] = rows["eta_hat"]
            lines[(str(policy), float(sep))] = values
    return sigmas, lines


def _line(lines, policy, sep) -> np.ndarray:
    for (p, s), values in lines.items():
        if p == policy and abs(s - sep) < 1e-9:
            return values
    raise NoData(f"fig11.csv has no {policy} at γ_des = {sep:g}°")


def _region(sigmas: np.ndarray, which: str) -> np.ndarray:
    if which == "below":
        keep = sigmas < 10 * (1 - 1e-9)
    elif which == "above":
        keep = sigmas > 10 * (1 + 1e-9)
    else:
        keep = sigmas >= 10 * (1 - 1e-9)
    if not keep.any():
        raise NoData(f"fig11.csv has no σ̂ {'< 10' if which == 'below' else '> 10'}")
    return keep


def _check_fig11_gvf90_best(tables):
    sigmas, lines = _fig11_lines(tables["fig11"])
    keep = _region(sigmas, "below")
    v = _line(lines, "gvf", 90.0)[keep]
    others = np.array([values[keep] for key, values in lines.items() if key != ("gvf", 90.0)])
    best_other = np.nanmax(others, axis=0) if others.size else np.full(v.shape, -np.inf)
    violation = np.maximum.reduce([best_other - v - TIE, 0.95 - v, _upper_violation(v),
                                   np.zeros_like(v)])
    share = float(np.mean(v >= best_other - TIE))
    return (f"η̂_450 in [{np.nanmin(v):.4f}, {np.nanmax(v):.4f}]; best at "
            f"{100 * share:.0f} % of {v.size} σ̂ < 10", grade_inequality(violation),
            _with_note("inequality rule: best (ties within 1e-6) and 0.95 < η̂ < 1 at every "
                       f"σ̂ < 10 (η̂ ≤ 1 + {ETA_EXCESS_TOL:g} counts as < 1)", v))


def _check_fig11_gamma0(tables):
    sigmas, lines = _fig11_lines(tables["fig11"])
    keep = _region(sigmas, "below")
    values = np.array([_line(lines, p, 0.0)[keep] for p in ("gvf", "gvf_rad", "rad")])
    error = float(np.max(np.abs(values - 0.95)))
    spread = float(np.max(np.max(values, axis=0) - np.min(values, axis=0)))
    verdict = worst(grade(error, ETA_TOL, ETA_TOL_APPROX), grade(spread, ETA_TOL, ETA_TOL_APPROX))
    return (f"η̂_450 in [{np.nanmin(values):.4f}, {np.nanmax(values):.4f}], spread "
            f"{spread:.3f}", verdict,
            _with_note("max |η̂ − 0.95| and the largest difference between the three "
                       "policies, σ̂ < 10", values))


def _check_fig11_rad90_poor(tables):
    sigmas, lines = _fig11_lines(tables["fig11"])
    shares, relaxed, parts = [], [], []
    for policy in ("gvf_rad", "rad"):
        v = _line(lines, policy, 90.0)
        finite = np.isfinite(v)
        shares.append(float(np.mean(v[finite] < 0.3)))
        relaxed.append(float(np.mean(v[finite] < 0.3 + ETA_TOL)))
        parts.append(f"{POLICY_TEXT[policy]}: < 0.3 at {100 * shares[-1]:.0f} %")
    if min(shares) > 0.5:
        verdict = REPRODUCED
    elif min(relaxed) > 0.5:
        verdict = APPROXIMATELY
    else:
        verdict = NOT_REPRODUCED
    values = np.concatenate([_line(lines, p, 90.0) for p in ("gvf_rad", "rad")])
    return "; ".join(parts) + f" of {len(sigmas)} σ̂", verdict, _with_note(
        "'most of the range' = more than half of the σ̂ points; approximately if so with the "
        "bound relaxed to 0.35", values)


def _check_fig11_rad_best(tables):
    sigmas, lines = _fig11_lines(tables["fig11"])
    keep = _region(sigmas, "above")
    radial = [v[keep] for (p, _s), v in lines.items() if p in ("rad", "gvf_rad")]
    gvf = [v[keep] for (p, _s), v in lines.items() if p == "gvf"]
    if not radial:
        raise NoData("fig11.csv has no rad / gvf_rad lines")
    best_radial = np.nanmax(np.array(radial), axis=0)
    best_gvf = np.nanmax(np.array(gvf), axis=0) if gvf else np.full(best_radial.shape, -np.inf)
    violation = np.maximum(best_gvf - best_radial - TIE, 0.0)
    verdict = worst(grade_inequality(violation),
                    grade(float(np.max(1 - best_radial)), ETA_TOL, ETA_TOL_APPROX))
    return (f"best of μ_rad/μ_gvf_rad: η̂_450 ≥ {np.nanmin(best_radial):.4f}; beats μ_gvf at "
            f"{100 * np.mean(violation <= 0):.0f} % of {keep.sum()} σ̂ > 10", verdict,
            _with_note("inequality rule for 'best', ≈ 1 rule (0.05/0.10) for the value",
                       np.concatenate(radial + gvf)))


def _check_fig11_rad_improves(tables):
    sigmas, lines = _fig11_lines(tables["fig11"])
    keep = _region(sigmas, "from")
    if keep.sum() < 2:
        raise NoData("fig11.csv needs two σ̂ ≥ 10")
    errors = {}
    for policy in ("gvf", "gvf_rad", "rad"):
        candidates = [np.maximum(1 - v[keep], 0.0) for (p, _s), v in lines.items() if p == policy]
        if not candidates:
            raise NoData(f"fig11.csv has no {policy}")
        errors[policy] = min(candidates, key=lambda e: (np.nan_to_num(e[-1], nan=np.inf)))
    e = errors["rad"]
    monotone = bool(np.all(np.diff(e) <= 1e-3 * e[:-1] + 1e-12))
    ratios = {p: (float(v[-1] / v[0]) if v[0] > 0 else (1.0 if p != "rad" else math.inf))
              for p, v in errors.items()}
    lowest = all(e[-1] <= v[-1] + 1e-15 for p, v in errors.items())
    others_flat = all(ratios[p] >= 0.5 for p in ("gvf", "gvf_rad"))
    improving = monotone and ratios["rad"] <= 0.5 and lowest
    verdict = (REPRODUCED if improving and others_flat else
               APPROXIMATELY if improving else NOT_REPRODUCED)
    text = ", ".join(f"{POLICY_TEXT[p]} ×{r:.2g}" for p, r in ratios.items())
    return (f"1 − η̂_450 from σ̂ = 10 to {sigmas[keep][-1]:g}: {text}", verdict,
            _with_note(f"μ_rad monotone: {monotone}, lowest at the largest σ̂: {lowest}; "
                       "'keeps improving' = monotone and at least halved, 'plateau' = less "
                       "than halved (best γ_des of each; 1 − η̂ < 0 counts as 0)",
                       np.concatenate([v[keep] for v in lines.values()])))


def _check_fig11_gvf099(tables):
    sigmas, lines = _fig11_lines(tables["fig11"])
    keep = _region(sigmas, "above")
    gvf = [v[keep] for (p, _s), v in lines.items() if p == "gvf"]
    if not gvf:
        raise NoData("fig11.csv has no gvf")
    best = np.nanmax(np.array(gvf), axis=0)
    return (f"μ_gvf η̂_450 ≥ {np.nanmin(best):.4f} for σ̂ > 10", grade_inequality(0.99 - best),
            _with_note("best γ_des of μ_gvf at each σ̂ > 10; inequality rule", best))


def _check_table1(policy: str):
    def check(tables):
        rows = {r["policy"]: r for r in table1_comparison(tables)}
        if policy not in rows:
            raise NoData(f"no {policy} row")
        row = rows[policy]
        text = " / ".join(f"{row['standoff'][q[0]]:.2f}" for q in TABLE1_QUANTITIES)
        detail = row["detail"] or "all four within the paper's rounding"
        return text, row["verdict"], f"{detail} [{row['source']}]"
    return check


def _check_min_range(tables):
    fig3 = tables["fig3"]
    lows = {str(p): float(np.nanmin(np.minimum(fig3.where(policy=p)["r1_m"],
                                               fig3.where(policy=p)["r2_m"])))
            for p in fig3.unique("policy")}
    error = max(abs(v - 300.0) for v in lows.values())
    return (", ".join(f"{POLICY_TEXT.get(p, p)} {v:.2f} m" for p, v in lows.items()),
            grade(error / 300.0, TABLE1_M / 300.0, TABLE1_REL_APPROX), "min over both aircraft")


_TABLE1_TOL = (f"each of the four numbers within the paper's rounding (±{TABLE1_DEG}° / "
               f"±{TABLE1_M} m) → reproduced; within ±{TABLE1_DEG_APPROX:g}° / "
               f"±{100 * TABLE1_REL_APPROX:g} % → approximately; else not reproduced")
_ETA_TOL_TEXT = (f"|η̂ − v| ≤ {ETA_TOL} → reproduced, ≤ {ETA_TOL_APPROX} → approximately")
_INEQ_TEXT = (f"holds at every point → reproduced; at ≥ {100 * INEQ_FRACTION:.0f} % of points "
              f"and violated by ≤ {INEQ_MARGIN} elsewhere → approximately")
_EXCESS_TEXT = (f"η̂ above 1 by ≤ {ETA_EXCESS_TOL:g} counts as < 1 (the paper's bound holds for "
                "r ≥ r_min; the closed loop dips slightly inside r_min, see docs/tables.md); a "
                "larger excess counts in full")

CHECKS: tuple[Check, ...] = (
    Check("sec4.crossings.0.01",
          "Sec. IV, σ̂ = 0.01: Ĵ_γ and Ĵ_r cross at x ≈ 1.1 and x ≈ 1.8 (between them a phase "
          "error costs more than a range error)", "≈ 1.1 and ≈ 1.8",
          f"each crossing within ±{CROSSING_TOL} (the paper's rounding) → reproduced, within "
          f"±{100 * CROSSING_REL_APPROX:g} % → approximately; not exactly two crossings → not "
          "reproduced", (("sec4",),), _crossings_check(0.01)),
    Check("sec4.crossings.0.1", "Sec. IV, σ̂ = 0.1: the same crossings ≈ 1.1 and ≈ 1.8",
          "≈ 1.1 and ≈ 1.8",
          f"as for σ̂ = 0.01 (±{CROSSING_TOL}, ±{100 * CROSSING_REL_APPROX:g} %)",
          (("sec4",),), _crossings_check(0.1)),
    Check("sec4.threshold",
          "Fig. 7: the cost is more robust to phase than to range error for σ̂ below a threshold",
          "σ̂ ≤ 2",
          f"within ±{100 * THRESHOLD_REL:g} % of 2 → reproduced; within a factor "
          f"{THRESHOLD_FACTOR_APPROX} (read off a log axis) → approximately",
          (("sec4",), ("fig7",)), _check_threshold),
    Check("fig5.flat",
          "Fig. 5: at σ̂ = 1 the phase has no effect on η̂_D; at σ̂ = 100 the range has none",
          "no effect",
          f"largest change ≤ {FLAT_TOL} → reproduced, ≤ {FLAT_TOL_APPROX} → approximately",
          (("fig5",),), _check_fig5_flat),
    Check("fig7.closed_form",
          "Eqs. 31, 32: min Ĵ_r = σ̂²/(σ̂²+1), min Ĵ_γ = 4σ̂²/(σ̂²+1)²", "closed forms",
          f"max |Δ| ≤ {CLOSED_FORM_TOL:g} → reproduced, ≤ {CLOSED_FORM_TOL_APPROX:g} → "
          "approximately", (("fig7",),), _check_fig7_closed_form),
    Check("fig8.r0_limit",
          "Fig. 8: with r̂ = 0, η̂_k → 1 for every γ̂ and σ̂ (phase does not matter in the long "
          "run)", "η̂_k → 1", f"lowest final η̂ ≈ 1: {_ETA_TOL_TEXT}", (("fig8",),),
          _check_fig8_r0),
    Check("fig8.gamma0_below",
          "Fig. 8: with γ̂ = 0 and r̂ > 0, η̂_k stays below 1, except for large σ̂ where the "
          "limit → 1", "η̂ → η₀(r̂, σ̂) ≤ 1; → 1 only for σ̂ → ∞",
          "σ̂ ≤ 1: max η̂ < 0.99 → reproduced, < 1 → approximately; σ̂ ≥ 10: final η̂ ≈ 1 "
          f"({ETA_TOL}/{ETA_TOL_APPROX})", (("fig8",),), _check_fig8_gamma0),
    Check("fig9.settling",
          "Fig. 9b: ρ_max falls below 2 m within 5–25 s for every offset of the r̂ sweep "
          "(γ̂ = 0) and the γ̂ sweep (r̂ = 0) (σ̂ = 0.1)",
          "5–25 s",
          "graded on the r_hat and gamma_hat sweep rows only (the r̂ × γ̂ grid goes beyond the "
          "paper; its range is in the detail): all settled within "
          f"[{SETTLING_WINDOW_S[0] - SETTLING_SLACK_S:g}, "
          f"{SETTLING_WINDOW_S[1] + SETTLING_SLACK_S:g}] s (±1 sample) → reproduced; within "
          f"[{SETTLING_WINDOW_APPROX_S[0]:g}, {SETTLING_WINDOW_APPROX_S[1]:g}] s → approximately; "
          "any sweep configuration unsettled → not reproduced",
          (("fig9_settling",), ("fig9",)), _check_fig9_settling),
    Check("fig9.fraction_metre",
          "Fig. 9a: the information lost to a range offset (γ̂ = 0, r̂ > 0) costs only fractions "
          "of a metre in ρ_max", "< 1 m",
          "largest final ρ_max gap to r̂ = 0 below 1 m → reproduced, below 2 m → approximately",
          (("fig9",),), _check_fig9_fraction),
    Check("fig10.three_orbits.0.01",
          "Fig. 10a (σ̂ = 0.01): μ_gvf captures most information after about three orbits, "
          "for every γ_des", "η̂^gvf ≈ 1 for t̂ > 6π",
          f"every point with t̂ > 6π ≈ 1: {_ETA_TOL_TEXT}", (("fig10",),),
          _check_fig10_three_orbits(0.01)),
    Check("fig10.three_orbits.100",
          "Fig. 10c (σ̂ = 100): μ_gvf again ≈ 1 after several orbits", "η̂^gvf ≈ 1 for t̂ > 6π",
          f"every point with t̂ > 6π ≈ 1: {_ETA_TOL_TEXT}", (("fig10",),),
          _check_fig10_three_orbits(100.0)),
    Check("fig10.circular_gvf",
          "Fig. 10b (σ̂ = 1): μ_gvf is ideal at every step", "η̂^gvf = 1.0 ∀k",
          f"max |η̂ − 1| over all k and γ_des: {_ETA_TOL_TEXT}", (("fig10",),),
          _check_fig10_circular_gvf),
    Check("fig10.circular_rad",
          "Fig. 10b (σ̂ = 1, γ_des = 0): μ_gvf_rad and μ_rad are ideal at every step",
          "η̂^gvf_rad = η̂^rad = 1.0 ∀k", f"max |η̂ − 1| over all k: {_ETA_TOL_TEXT}",
          (("fig10",),), _check_fig10_circular_rad),
    Check("fig10.small_separation",
          "Fig. 10a (σ̂ = 0.01): μ_gvf_rad and μ_rad gain more information the smaller γ_des",
          "better for smaller γ_des",
          "final η̂ strictly decreasing in γ_des for both → reproduced; smallest γ_des better "
          "than the largest → approximately", (("fig10",),), _check_fig10_small_separation),
    Check("fig10.range_only",
          "Fig. 10c (σ̂ = 100): μ_gvf_rad and μ_rad capture most information for every γ_des, "
          "best at γ_des = 90°", "η̂ ≈ 1, best at 90°",
          f"final η̂ ≈ 1 ({ETA_TOL}/{ETA_TOL_APPROX}) and 90° best within 1e-3 (0.01 "
          "approximately)", (("fig10",),), _check_fig10_range_only),
    Check("fig11.gvf90_best",
          "Fig. 11a: for σ̂ < 10 the best policy is μ_gvf with γ_des = 90°, with "
          "0.95 < η̂_450 < 1", "best; 0.95 < η̂_450^gvf < 1", f"{_INEQ_TEXT}; {_EXCESS_TEXT}",
          (("fig11",),),
          _check_fig11_gvf90_best),
    Check("fig11.gamma0_095",
          "Fig. 11a: with γ_des = 0 all three policies reach the same η̂_450 ≈ 0.95 (σ̂ < 10)",
          "η̂_450 ≈ 0.95, all three alike",
          f"|η̂ − 0.95| and the spread between policies: {_ETA_TOL_TEXT}", (("fig11",),),
          _check_fig11_gamma0),
    Check("fig11.rad90_poor",
          "Fig. 11a: with γ_des = 90° μ_gvf_rad and μ_rad stay below 0.3 over most of the σ̂ "
          "range", "η̂_450 < 0.3 over most of the range",
          "below 0.3 at more than half of the σ̂ points (both) → reproduced; below 0.35 → "
          "approximately", (("fig11",),), _check_fig11_rad90_poor),
    Check("fig11.rad_best_large",
          "Fig. 11a: for σ̂ > 10 μ_gvf_rad and μ_rad perform best and capture most information",
          "best; η̂_450 ≈ 1.0", f"'best': {_INEQ_TEXT}; value: {_ETA_TOL_TEXT}",
          (("fig11",),), _check_fig11_rad_best),
    Check("fig11.rad_improves",
          "Fig. 11b: for σ̂ > 10 μ_rad keeps improving with σ̂ while the others plateau",
          "1 − η̂^rad decreasing; others flat",
          "μ_rad's 1 − η̂ monotone, at least halved from σ̂ = 10 to the largest σ̂ and the "
          "lowest there, others less than halved → reproduced; μ_rad so but another policy also "
          "halved → approximately", (("fig11",),), _check_fig11_rad_improves),
    Check("fig11.gvf_099",
          "Fig. 11a: even where the others are better (σ̂ > 10), μ_gvf keeps η̂_450 > 0.99",
          "η̂_450^gvf > 0.99", _INEQ_TEXT, (("fig11",),), _check_fig11_gvf099),
    Check("table1.gvf", "Table 1, μ_gvf: min γ / max γ [deg] / max r₁ / max r₂ [m]",
          "56.6 / 147.1 / 300.0 / 300.0", _TABLE1_TOL, (("table1",), ("fig3",)),
          _check_table1("gvf")),
    Check("table1.gvf_rad", "Table 1, μ_gvf_rad: min γ / max γ [deg] / max r₁ / max r₂ [m]",
          "58.1 / 100.5 / 440.5 / 556.8", _TABLE1_TOL, (("table1",), ("fig3",)),
          _check_table1("gvf_rad")),
    Check("table1.rad", "Table 1, μ_rad: min γ / max γ [deg] / max r₁ / max r₂ [m]",
          "90.0 / 90.0 / 488.8 / 634.8", _TABLE1_TOL, (("table1",), ("fig3",)),
          _check_table1("rad")),
    Check("table1.min_range", "Sec. II: in all cases the minimum range is the desired 300 m",
          "min r = 300 m",
          f"within ±{TABLE1_M} m → reproduced, ±{100 * TABLE1_REL_APPROX:g} % → approximately",
          (("fig3",),), _check_min_range),
)


def run_checks(tables: Mapping[str, Table], checks: Sequence[Check] = CHECKS) -> list[Outcome]:
    """Evaluate every check on the loaded tables (name -> Table)."""
    outcomes = []
    for check in checks:
        available = [alt for alt in check.needs if all(name in tables for name in alt)]
        base = dict(id=check.id, statement=check.statement, paper=check.paper,
                    tolerance=check.tolerance)
        if not available:
            wanted = " or ".join("+".join(f"{n}.csv" for n in alt) for alt in check.needs)
            outcomes.append(Outcome(**base, standoff="—", verdict=NOT_COMPUTED,
                                    detail=f"needs {wanted}"))
            continue
        used = sorted({n for alt in available for n in alt})
        try:
            value, verdict, detail = check.function(tables)
        except NoData as missing:
            value, verdict, detail = "—", NO_DATA, str(missing)
        except (TableError, KeyError, ValueError, IndexError) as error:
            value, verdict, detail = "—", NO_DATA, f"{type(error).__name__}: {error}"
        outcomes.append(Outcome(**base, standoff=value, verdict=verdict, detail=detail,
                                artifacts=used))
    return outcomes


def summary(outcomes: Sequence[Outcome]) -> dict[str, int]:
    """verdict -> count, every verdict present (zeros included)."""
    counts = {v: 0 for v in VERDICTS}
    for o in outcomes:
        counts[o.verdict] = counts.get(o.verdict, 0) + 1
    return counts


def summary_text(counts: Mapping[str, int]) -> str:
    total = sum(counts.values())
    return f"{total} statements: " + ", ".join(f"{n} {v}" for v, n in counts.items() if n)


CHECKLIST_COLUMNS = ("statement", "paper", "standoff", "verdict", "tolerance", "detail", "id")


def write_checklist(path: str | os.PathLike, outcomes: Sequence[Outcome]) -> Path:
    path = Path(path)
    buffer = io.StringIO()
    writer = csv.writer(buffer, lineterminator="\n")
    writer.writerow(CHECKLIST_COLUMNS)
    for o in outcomes:
        writer.writerow([getattr(o, c) for c in CHECKLIST_COLUMNS])
    _write_atomically(path, buffer.getvalue())
    return path


def _write_atomically(path: Path, text: str) -> None:
    temporary = path.with_name(f".{path.name}.tmp-{os.getpid()}")
    temporary.write_text(text, encoding="utf-8")
    os.replace(temporary, path)


# -- captions -----------------------------------------------------------------------------------
#: figure -> (title, the paper's caption, what to look for)
CAPTIONS: dict[str, tuple[str, str, str]] = {
    "fig3": ("Fig. 3",
             "Tracking a target starting at the origin, moving with velocity [10, 0] m/s using "
             "control policy a) μ_gvf, b) μ_gvf_rad, and c) μ_rad. Markers denote snapshots of "
             "position of UA at points of maximum deviation.",
             "μ_gvf keeps both aircraft on the 300 m circle while the phase swings; μ_rad keeps "
             "γ = 90° by pushing one aircraft out; μ_gvf_rad sits in between."),
    "table1": ("Table 1", "Deviations from optimal configuration.",
               "Cells tinted by their own verdict; the μ_gvf row calibrates the gain k_p, the "
               "other two rows are predictions."),
    "fig5": ("Fig. 5",
             "Nondimensional cost η̂_D vs nondimensional radius and phase separation for "
             "different values of nondimensional sensor standard deviation: a) σ̂ = 0.01, "
             "b) σ̂ = 1, c) σ̂ = 100.",
             "At σ̂ = 1 the surface is flat along γ̂; at σ̂ = 100 it is flat along r̂; at "
             "σ̂ = 0.01 both matter and the cost dips to zero at γ̂ = π/2."),
    "fig6": ("Fig. 6",
             "Projections of (nondimensional) cost vs radius (solid, Ĵ_r) and phase separation "
             "(dashed, Ĵ_γ) for different values of σ̂.",
             "For σ̂ ≪ 1 the dashed curve starts flat and crosses the solid one near 1.1 and "
             "1.8 (marked); at σ̂ = 1 it is constant; at σ̂ = 100 the solid one is."),
    "fig7": ("Fig. 7", "Minimum values of Ĵ_γ and Ĵ_r vs the nondimensional standard deviation.",
             "The curves cross at σ̂ = √3 ≈ 1.73 (dotted); the paper reads this as σ̂ ≤ 2 "
             "(dash-dotted)."),
    "fig8": ("Fig. 8",
             "Nondimensional cost η̂_k (Eq. 33) vs time t̂ for different values of σ̂ for "
             "different values of a) r̂ (γ̂ = 0) and b) γ̂ (r̂ = 0). (The paper's caption swaps a) "
             "and b) relative to its text; we follow the text.)",
             "Row b climbs to 1 for every γ̂; row a levels off below 1 except at σ̂ = 100."),
    "fig9": ("Fig. 9",
             "Absolute magnitude of estimate uncertainty: a) maximum singular value ρ_max, and "
             "b) settling time for σ_R = 52.35 m and σ_θ = 1 deg (σ̂ = 0.1). (Panel b shows the "
             "paper's two sweeps, settling time vs r̂ at γ̂ = 0 and vs γ̂ at r̂ = 0; panel c, the "
             "combined r̂ × γ̂ grid, goes beyond the paper.)",
             "All curves of a) fall below the 2 m line, and both sweeps of b) settle inside the "
             "paper's 5–25 s band (shaded); the range offsets end only fractions of a metre "
             "above the optimum. Panel c shows how offsets in r̂ and γ̂ combine; the paper's "
             "5–25 s is not claimed for it."),
    "fig10": ("Fig. 10",
              "Information cost vs time for different control policies: a) σ̂ = 10⁻², "
              "b) σ̂ = 10⁰, and c) σ̂ = 10², one line per desired separation γ_des.",
              "μ_gvf reaches ≈ 1 after three orbits (dotted line, t̂ = 6π) for every γ_des; "
              "μ_gvf_rad and μ_rad do better with small γ_des except at σ̂ = 100."),
    "fig11": ("Fig. 11",
              "Final information cost (at time 450 s) vs σ̂: a) semilog plot of information "
              "cost, b) log plot of information error (1 − η̂_450).",
              "Below σ̂ = 10 (dotted) μ_gvf at 90° is best; above it μ_rad and μ_gvf_rad win and "
              "μ_rad's error keeps falling while the others level off."),
}


# -- report -------------------------------------------------------------------------------------
_CSS = """
body{font-family:system-ui,-apple-system,"Segoe UI",Roboto,"DejaVu Sans",sans-serif;
 max-width:1100px;margin:2em auto;padding:0 1em;color:#222;line-height:1.45}
h1{font-size:1.6em;margin-bottom:.2em}h2{margin-top:1.8em;border-bottom:1px solid #ddd}
table{border-collapse:collapse;margin:.6em 0;font-size:.9em}
th,td{border:1px solid #ccc;padding:.25em .5em;vertical-align:top}
th{background:#f0f0f0;text-align:left}td.num{text-align:right;font-variant-numeric:tabular-nums}
.v{font-weight:600;white-space:nowrap;padding:.05em .4em;border-radius:3px}
.v-reproduced{background:#cde8d6}.v-approximately{background:#f7e5b0}
.v-not-reproduced{background:#f3c6b5}.v-not-computed{background:#e4e4e4}
figure{margin:1.5em 0}figure img{max-width:100%;border:1px solid #eee}
figcaption{font-size:.92em;color:#333}.muted{color:#666;font-size:.9em}
details{font-size:.85em;color:#444}code{font-size:.9em}
"""


def _verdict_class(verdict: str) -> str:
    if verdict.startswith("not computed"):
        return "v-not-computed"
    return "v-" + verdict.replace(" ", "-")


def _e(text: Any) -> str:
    return html.escape(str(text), quote=True)


def _md(text: Any) -> str:
    return str(text).replace("|", "\\|").replace("\n", " ")


def _figure_status(directory: Path, name: str, tables: Mapping[str, Table]) -> tuple[str, Path]:
    from .figures import FIGURES
    png = directory / f"{name}.png"
    sources = [a for a in FIGURES[name][1] if a in tables]
    if png.is_file():
        newest = max(((directory / f"{a}.csv").stat().st_mtime for a in sources), default=0)
        if newest > png.stat().st_mtime + 1e-6:
            return "stale", png
        return "ok", png
    return ("not rendered" if sources else "missing"), png


def _version_text(tables: Mapping[str, Table]) -> str:
    versions = standoff_versions(tables)
    if not versions:
        return "unknown (no tables)"
    if len(versions) == 1:
        return next(iter(versions))
    return "mixed: " + "; ".join(f"{v} ({', '.join(names)})" for v, names in versions.items())


def _parameters_text(table: Table) -> str:
    params = table.parameters
    return json.dumps(params, sort_keys=True, ensure_ascii=False, default=str) if params else ""


def write_report(directory: str | os.PathLike, tables: Mapping[str, Table] | None = None,
                 errors: Mapping[str, str] | None = None) -> dict[str, Any]:
    """Write ``report.html``, ``report.md`` and ``checklist.csv`` into ``directory``.

    ``tables`` defaults to every artifact present there; ``errors`` (artifact -> message) lists
    tables that could not be read. Returns the paths, the outcomes and the summary counts."""
    directory = Path(directory)
    errors = dict(errors or {})
    if tables is None:
        tables = load_all(directory, errors=errors)
    outcomes = run_checks(tables)
    counts = summary(outcomes)
    version = _version_text(tables)
    missing = [n for n in ARTIFACTS if n not in tables and n not in errors]
    checklist = write_checklist(directory / "checklist.csv", outcomes)
    html_path = directory / "report.html"
    md_path = directory / "report.md"
    _write_atomically(html_path, _html(directory, tables, errors, outcomes, counts, version,
                                       missing))
    _write_atomically(md_path, _markdown(directory, tables, errors, outcomes, counts, version,
                                         missing))
    return {"html": html_path, "markdown": md_path, "checklist": checklist,
            "outcomes": outcomes, "summary": counts, "missing": missing, "errors": errors}


_TITLE = "standoff — reproduction of “Sensitivity of Cooperative Target Geolocalization to " \
         "Orbit Coordination”"


_FIGURE_OF = {"table1": "table1", "sec4": "(report only)", "fig9_settling": "fig9"}


def _artifact_rows(directory, tables, errors):
    for name, spec in ARTIFACTS.items():
        if name in errors:
            status = f"unreadable: {errors[name]}"
        elif name in tables:
            status = f"present ({tables[name].nrows} rows)"
        else:
            status = "missing"
        figure = _FIGURE_OF.get(name, name) + (", table1" if name == "fig3" else "")
        yield name, spec.title, status, figure


def _table1_html(tables) -> str:
    rows = table1_comparison(tables)
    if not rows:
        return "<p class='muted'>Table 1: not computed (table1.csv and fig3.csv missing).</p>"
    head = "".join(f"<th>{_e(q[4])} [{q[2]}] standoff</th><th>paper</th>"
                   for q in TABLE1_QUANTITIES)
    out = [f"<table><tr><th>policy</th>{head}<th>verdict</th></tr>"]
    for row in rows:
        cells = "".join(
            f"<td class='num {_verdict_class(row['grades'][q[0]])}'>"
            f"{row['standoff'][q[0]]:.2f}</td><td class='num'>{row['paper'][q[0]]:.1f}</td>"
            for q in TABLE1_QUANTITIES)
        out.append(f"<tr><td>{_e(POLICY_TEXT.get(row['policy'], row['policy']))}</td>{cells}"
                   f"<td><span class='v {_verdict_class(row['verdict'])}'>{_e(row['verdict'])}"
                   f"</span></td></tr>")
    out.append("</table>")
    out.append(f"<p class='muted'>standoff's numbers from {_e(rows[0]['source'])}. "
               f"Tolerance: {_e(_TABLE1_TOL)}.</p>")
    notes = [f"{POLICY_TEXT.get(r['policy'], r['policy'])}: {r['detail']}" for r in rows
             if r["detail"]]
    if notes:
        out.append("<ul class='muted'>" + "".join(f"<li>{_e(n)}</li>" for n in notes) + "</ul>")
    return "\n".join(out)


def _sec4_rows(tables):
    if "sec4" not in tables:
        return []
    t = tables["sec4"]
    return [(str(t["quantity"][i]), t["sigma_hat"][i], t["value"][i], t["paper_value"][i])
            for i in range(t.nrows)]


def _html(directory, tables, errors, outcomes, counts, version, missing) -> str:
    from .figures import FIGURES
    parts = ["<!DOCTYPE html>", "<html lang='en'><head><meta charset='utf-8'>",
             "<meta name='viewport' content='width=device-width, initial-scale=1'>",
             f"<title>{_e(_TITLE)}</title><style>{_CSS}</style></head><body>",
             f"<h1>{_e(_TITLE)}</h1>",
             f"<p class='muted'>standoff version: <b>{_e(version)}</b> · tables: "
             f"<code>{_e(directory.resolve().name or str(directory))}</code> · {len(tables)} of "
             f"{len(ARTIFACTS)} artifacts present</p>"]
    badges = " ".join(f"<span class='v {_verdict_class(v)}'>{n} {_e(v)}</span>"
                      for v, n in counts.items() if n)
    parts.append(f"<h2>Summary</h2><p>{sum(counts.values())} quantitative statements of the "
                 f"paper checked against the tables: {badges}</p>")
    if missing or errors:
        items = [f"<li><code>{_e(n)}.csv</code> missing — {_e(ARTIFACTS[n].title)}</li>"
                 for n in missing]
        items += [f"<li><code>{_e(n)}.csv</code> unreadable — {_e(m)}</li>"
                  for n, m in errors.items()]
        parts.append("<p><b>Missing artifacts</b> (their checks say “not computed”):</p><ul>"
                     + "".join(items) + "</ul>")
    # checklist
    parts.append("<h2>Checklist</h2><p class='muted'>Verdicts are computed from the tables by "
                 "<code>standoff.report</code>; each row's tolerance is listed below the "
                 "table.</p>")
    parts.append("<table><tr><th>#</th><th>statement</th><th>paper</th><th>standoff</th>"
                 "<th>verdict</th><th>detail</th></tr>")
    for i, o in enumerate(outcomes, start=1):
        parts.append(f"<tr><td>{i}</td><td>{_e(o.statement)}</td><td>{_e(o.paper)}</td>"
                     f"<td>{_e(o.standoff)}</td><td><span class='v {_verdict_class(o.verdict)}'>"
                     f"{_e(o.verdict)}</span></td><td class='muted'>{_e(o.detail)}</td></tr>")
    parts.append("</table>")
    # table 1 and sec 4
    parts.append("<h2>Table 1 — deviations from the optimal configuration</h2>")
    parts.append(_table1_html(tables))
    sec4 = _sec4_rows(tables)
    parts.append("<h2>Sec. IV numbers</h2>")
    if sec4:
        parts.append("<table><tr><th>quantity</th><th>σ̂</th><th>standoff</th><th>paper</th></tr>"
                     + "".join(f"<tr><td>{_e(q)}</td><td class='num'>{_e(_g(s))}</td>"
                               f"<td class='num'>{v:.4f}</td><td class='num'>{_e(_g(p))}</td></tr>"
                               for q, s, v, p in sec4) + "</table>")
    else:
        parts.append("<p class='muted'>sec4.csv missing.</p>")
    # figures
    parts.append("<h2>Figures</h2>")
    for name in FIGURES:
        title, caption, look = CAPTIONS[name]
        status, png = _figure_status(directory, name, tables)
        parts.append("<figure>")
        if status in ("ok", "stale"):
            data = base64.b64encode(png.read_bytes()).decode("ascii")
            parts.append(f"<img alt='{_e(title)}' src='data:image/png;base64,{data}'>")
        else:
            reason = ("artifact missing" if status == "missing" else
                      "figure not rendered — run python3 -m standoff.render on this folder")
            parts.append(f"<p class='muted'>[{_e(title)}: {_e(reason)}]</p>")
        note = " <i>(image older than its table — re-render)</i>" if status == "stale" else ""
        parts.append(f"<figcaption><b>{_e(title)}.</b> {_e(caption)} <i>What to look for:</i> "
                     f"{_e(look)}{note}</figcaption>")
        params = [(a, _parameters_text(tables[a])) for a in FIGURES[name][1] if a in tables]
        params = [(a, p) for a, p in params if p]
        if params:
            parts.append("<details><summary>parameters</summary>" + "".join(
                f"<p><code>{_e(a)}.json</code>: <code>{_e(p)}</code></p>" for a, p in params)
                + "</details>")
        parts.append("</figure>")
    # artifacts and tolerances
    parts.append("<h2>Artifacts</h2><table><tr><th>artifact</th><th>content</th><th>status</th>"
                 "<th>figure</th></tr>")
    for name, title, status, figure in _artifact_rows(directory, tables, errors):
        parts.append(f"<tr><td><code>{_e(name)}</code></td><td>{_e(title)}</td>"
                     f"<td>{_e(status)}</td><td>{_e(figure)}</td></tr>")
    parts.append("</table>")
    parts.append("<h2>Tolerances</h2><table><tr><th>check</th><th>rule</th></tr>")
    for o in outcomes:
        parts.append(f"<tr><td><code>{_e(o.id)}</code></td><td>{_e(o.tolerance)}</td></tr>")
    parts.append("</table></body></html>")
    return "\n".join(parts) + "\n"


def _markdown(directory, tables, errors, outcomes, counts, version, missing) -> str:
    from .figures import FIGURES
    lines = [f"# {_TITLE}", "",
             f"standoff version: **{version}** · {len(tables)} of {len(ARTIFACTS)} artifacts "
             "present", "", "## Summary", "", summary_text(counts) + ".", ""]
    if missing or errors:
        lines += ["Missing artifacts (their checks say “not computed”):", ""]
        lines += [f"- `{n}.csv` missing — {ARTIFACTS[n].title}" for n in missing]
        lines += [f"- `{n}.csv` unreadable — {m}" for n, m in errors.items()]
        lines.append("")
    lines += ["## Checklist", "", "| # | statement | paper | standoff | verdict | detail |",
              "|---|---|---|---|---|---|"]
    for i, o in enumerate(outcomes, start=1):
        lines.append(f"| {i} | {_md(o.statement)} | {_md(o.paper)} | {_md(o.standoff)} | "
                     f"**{_md(o.verdict)}** | {_md(o.detail)} |")
    lines += ["", "## Table 1 — deviations from the optimal configuration", ""]
    rows = table1_comparison(tables)
    if rows:
        head = " | ".join(f"{q[4]} [{q[2]}] standoff | paper" for q in TABLE1_QUANTITIES)
        lines += [f"| policy | {head} | verdict |", "|---" * (2 + 2 * len(TABLE1_QUANTITIES))
                  + "|"]
        for row in rows:
            cells = " | ".join(f"{row['standoff'][q[0]]:.2f} | {row['paper'][q[0]]:.1f}"
                               for q in TABLE1_QUANTITIES)
            lines.append(f"| {POLICY_TEXT.get(row['policy'], row['policy'])} | {cells} | "
                         f"{row['verdict']} |")
        lines += ["", f"standoff's numbers from {rows[0]['source']}. Tolerance: {_TABLE1_TOL}."]
    else:
        lines.append("Not computed (table1.csv and fig3.csv missing).")
    lines += ["", "## Sec. IV numbers", ""]
    sec4 = _sec4_rows(tables)
    if sec4:
        lines += ["| quantity | σ̂ | standoff | paper |", "|---|---|---|---|"]
        lines += [f"| {q} | {_g(s)} | {v:.4f} | {_g(p)} |" for q, s, v, p in sec4]
    else:
        lines.append("sec4.csv missing.")
    lines += ["", "## Figures", ""]
    for name in FIGURES:
        title, caption, look = CAPTIONS[name]
        status, png = _figure_status(directory, name, tables)
        if status in ("ok", "stale"):
            lines.append(f"![{title}]({png.name})")
        else:
            lines.append(f"*[{title}: {'artifact missing' if status == 'missing' else 'not rendered'}]*")
        stale = " *(image older than its table — re-render)*" if status == "stale" else ""
        lines += ["", f"**{title}.** {caption} *What to look for:* {look}{stale}", ""]
    lines += ["## Artifacts", "", "| artifact | content | status | figure |", "|---|---|---|---|"]
    for name, title, status, figure in _artifact_rows(directory, tables, errors):
        lines.append(f"| `{name}` | {_md(title)} | {_md(status)} | {figure} |")
    lines += ["", "## Tolerances", "", "| check | rule |", "|---|---|"]
    lines += [f"| `{o.id}` | {_md(o.tolerance)} |" for o in outcomes]
    return "\n".join(lines) + "\n"
