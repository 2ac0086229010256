"""The checklist of the paper's quantitative statements: for each, standoff's number and a
verdict computed from the tables.  NumPy only (no matplotlib): :mod:`standoff.report` writes
the results into files, :mod:`standoff.figures` tints Table 1 with them.

Verdicts: ``reproduced``, ``calibrated`` (a row a parameter was fitted to: Table 1's μ_gvf row
fixed k_p), ``approximately``, ``not reproduced``; every row that is not ``reproduced`` carries
a one-sentence ``why`` (:data:`WHY`), shown in the report.  A check whose tables are absent
says ``not computed (artifact missing)``, one whose tables lack the rows it needs (it raises
:class:`MissingDataError`) says ``not computed (data missing)``.  Any other exception inside a
check is a defect -- of the tables or of the check -- and propagates out of :func:`run_checks`
(with a note naming the check).

The paper's numbers come from :mod:`standoff.facts`; the tolerances below are standoff's.  Each
check documents its tolerance (``Check.tolerance``); the general rules are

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

Every outcome also carries ``headline``: the unrounded numbers its verdict was computed from
(named by ``Check.headline``), which ``python/tests/test_verdicts.py`` pins on the real tables.
"""
from __future__ import annotations

import math
from dataclasses import dataclass, field
from typing import Any, Callable, Mapping, NamedTuple, Sequence

import numpy as np

from .facts import (DESIRED_RANGE_M, FIG5_PHASE_FLAT_SIGMA, FIG5_RANGE_FLAT_SIGMA, FIG10_ORBITS,
                    FIG10_RANGE_ONLY_BEST_SEPARATION_DEG, FIG10_SIGMA_HAT,
                    FIG10_THREE_ORBITS_T_HAT, FIG11_BEST_SEPARATION_DEG, FIG11_GAMMA0_VALUE,
                    FIG11_GVF90_LOWER, FIG11_GVF_FLOOR, FIG11_RAD90_CEILING, FIG11_SIGMA_SPLIT,
                    FIG9_RANGE_OFFSET_COST_M, FIG9_RHO_THRESHOLD_M, FIG9_SETTLING_WINDOW_S,
                    FIG9_SIGMA_HAT, PAPER_TABLE1, PHASE_RANGE_THRESHOLD, POLICY_TEXT,
                    SEC4_CROSSINGS, SEC4_CROSSINGS_SIGMA_HAT, TABLE1_DECIMALS, TABLE1_QUANTITIES,
                    paper_text)
from .tables import Table, settling_parts

__all__ = [
    "APPROXIMATELY", "CHECKS", "Check", "MissingDataError", "NOT_COMPUTED", "NO_DATA",
    "CALIBRATED", "NOT_REPRODUCED", "NoData", "Outcome", "REPRODUCED", "Result", "VERDICTS",
    "WHY", "grade",
    "grade_inequality", "log_crossing", "run_checks", "summary", "summary_text",
    "table1_comparison", "worst",
]

REPRODUCED = "reproduced"
APPROXIMATELY = "approximately"
NOT_REPRODUCED = "not reproduced"
NOT_COMPUTED = "not computed (artifact missing)"
NO_DATA = "not computed (data missing)"
#: A row whose numbers were used to fit a parameter (Table 1's μ_gvf row fixed k_p): agreement
#: there is by construction, not a reproduction.
CALIBRATED = "calibrated"
VERDICTS = (REPRODUCED, CALIBRATED, APPROXIMATELY, NOT_REPRODUCED, NO_DATA, NOT_COMPUTED)
_RANK = {REPRODUCED: 0, CALIBRATED: 0, APPROXIMATELY: 1, NOT_REPRODUCED: 2}
#: Table 1 rows used for a calibration: the phase gain k_p was fitted to μ_gvf's min/max γ.
CALIBRATED_TABLE1_ROWS = ("gvf",)

#: Why a row is not "reproduced": one sentence each, shown in the report itself (a reader should
#: not need the repository to understand a deviation).  Numbers that move with the tables stay
#: in the row's detail; these sentences state the cause.
WHY: dict[str, str] = {
    "sec4.crossings.0.01": (
        "Our crossings are the exact roots of Eqs. 31–32, while the paper reads one decimal off "
        "Fig. 6: the lower one rounds to its 1.1, the upper one (1.92) to 1.9, not the printed "
        "1.8."),
    "sec4.crossings.0.1": (
        "Our crossings are the exact roots of Eqs. 31–32, while the paper reads one decimal off "
        "Fig. 6: the lower one (1.104) matches its 1.1, the upper one (1.882) rounds to 1.9, "
        "not the printed 1.8."),
    "sec4.threshold": (
        "Setting min Ĵ_γ = 4s/(1+s)² equal to min Ĵ_r = s/(1+s) (s = σ̂², Eqs. 31–32) gives "
        "exactly σ̂ = √3 ≈ 1.73, so the paper's \"σ̂ ≤ 2\" is a rounded reading of Fig. 7: at "
        "σ̂ = 2 the phase minimum (0.64) is already below the range minimum (0.8)."),
    "fig10.three_orbits.0.01": (
        "μ_gvf holds the range but lets the phase swing (56°–147° in Table 1), so after three "
        "orbits η̂ still oscillates with the phase error and its low points sit just beyond the "
        "0.05 we allow for \"≈ 1\"."),
    "fig10.three_orbits.100": (
        "μ_gvf holds the range but lets the phase swing (56°–147° in Table 1), so after three "
        "orbits η̂ still oscillates with the phase error and its low points sit just beyond the "
        "0.05 we allow for \"≈ 1\"."),
    "fig11.gamma0_095": (
        "The three policies do coincide at γ_des = 0, but at a level of 0.97–1.00 rather than "
        "the ≈ 0.95 read off the paper's plot; a likely cause is the normalisation, since we "
        "divide by an ideal team run through the same recursion where the paper's Eq. 37 "
        "divides a 4×4 determinant by k²η_D*, which is dimensionally inconsistent."),
    "fig11.rad90_poor": (
        "With γ_des = 90° the radial policies hold the phase by pushing one aircraft out to the "
        "Eq. 11 radius (about twice r_des), where it keeps its range information but collects "
        "roughly a quarter of the bearing information (∝ 1/r²); so η̂_450 stays below 0.3 only "
        "where bearings dominate (small σ̂, about a third of the log-spaced axis) and climbs "
        "towards 1 as range takes over, which contradicts \"most of the range\"."),
    "fig11.rad_best_large": (
        "Our curves cross slightly above σ̂ = 10, so at the first σ̂ points past the split μ_gvf "
        "is still marginally ahead of the radial policies."),
    "fig11.rad_improves": (
        "μ_gvf_rad also holds its phase near γ_des (57°–99° in Table 1), so as range "
        "information takes over its error falls too, by more than the half we count as "
        "\"plateau\", though much less than μ_rad's."),
    "table1.gvf": (
        "The phase gain k_p = 0.01275 was fitted so that min/max γ match this row (the paper "
        "gives no gain), so only its ranges test anything; max r = 300.44 m against the printed "
        "300.0 m is the sub-metre ripple of the sampled, turn-limited loop (0.2 rad/s at a 1 s "
        "step) around r_des."),
    "table1.gvf_rad": (
        "No reading of Eq. 9 we tried for μ_gvf_rad (commanded radius in both places, r_des in "
        "both, the two swapped, no phase keeping, the Eq. 11 radius a step late) reproduces the "
        "printed row; ours, the literal reading of the subscripts, is 0.5°/1.0° and 0.4 %/0.8 % "
        "off and an independent re-implementation agrees with it to 0.001."),
    "table1.rad": (
        "μ_rad places the faster aircraft on the Eq. 11 radius from the field's v_θ at the "
        "actual positions; the printed maxima are 0.2–0.4 % larger, and every other ranking of "
        "Eqs. 10–11 we tried was further off."),
    "table1.min_range": (
        "The sampled, turn-limited μ_gvf loop dips just inside r_des (by under a metre), "
        "whereas the paper says the minimum range is exactly the desired standoff."),
}

# -- tolerances (standoff's; the paper's numbers are in standoff.facts) ------------------------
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
SETTLING_WINDOW_S = FIG9_SETTLING_WINDOW_S  # the paper's (standoff.facts), named here as before
SETTLING_SLACK_S = 1.0  # one sample period (T_s = 1 s): settling is counted in whole epochs
SETTLING_WINDOW_APPROX_S = (4.0, 30.0)
FRACTION_APPROX_M = 2.0  # Fig. 9a "fractions of a metre": approximately below this
ETA_EXCESS_TOL = 0.005  # "η̂ < 1" (closed loop): an excess this small does not count
ETA_EXCESS_NOTE = 0.01  # an excess up to this is explained (dip inside r_min) in the detail
FLAT_TOL = 0.01         # "no effect" on the η̂ axis
FLAT_TOL_APPROX = 0.05
CLOSED_FORM_TOL = 1e-6
CLOSED_FORM_TOL_APPROX = 1e-3
FIG8_BELOW_ONE_UP_TO = 1.0   # Fig. 8 "stays below 1" read for σ̂ ≤ this ...
FIG8_BELOW_ONE_CLEAR = 0.99  # ... reproduced if the peak is below this, approximately below 1
FIG8_LARGE_SIGMA = 10.0      # "except for large σ̂": σ̂ ≥ this
RAD90_CEILING_APPROX = FIG11_RAD90_CEILING + ETA_TOL
SIX_PI = FIG10_THREE_ORBITS_T_HAT  # t̂ of three orbits (standoff.facts)

_SIX_PI_TEXT = f"{2 * FIG10_ORBITS}π"
_ORBITS_TEXT = {1: "one", 2: "two", 3: "three", 4: "four", 5: "five"}.get(FIG10_ORBITS,
                                                                         str(FIG10_ORBITS))
_SPLIT = FIG11_SIGMA_SPLIT


class MissingDataError(LookupError):
    """A present table lacks the rows a check needs: the check's verdict is "not computed (data
    missing)".  Raise it only for absent rows or values; anything malformed must raise something
    else (and then propagates out of :func:`run_checks`)."""


#: The earlier name of :class:`MissingDataError`.
NoData = MissingDataError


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
        raise MissingDataError("no points to test")
    v = np.where(np.isnan(v), np.inf, v)
    holds = v <= 1e-12
    if holds.all():
        return REPRODUCED
    if holds.mean() >= INEQ_FRACTION and v.max() <= INEQ_MARGIN:
        return APPROXIMATELY
    return NOT_REPRODUCED


def log_crossing(s: np.ndarray, f: np.ndarray, g: np.ndarray) -> float | None:
    """First σ̂ where f - g changes sign, interpolated in log σ̂ (``None`` if it never does)."""
    s, f, g = (np.asarray(a, dtype=float) for a in (s, f, g))
    keep = np.isfinite(s) & np.isfinite(f) & np.isfinite(g) & (s > 0)
    s, d = s[keep], (f - g)[keep]
    for i in range(len(d) - 1):
        if d[i] == 0:
            return float(s[i])
        if (d[i] < 0) != (d[i + 1] < 0) and d[i + 1] != 0:
            ls = np.log10(s[i]) - d[i] * (np.log10(s[i + 1]) - np.log10(s[i])) / (d[i + 1] - d[i])
            return float(10 ** ls)
    return None


def _g(x: float) -> str:
    return "nan" if x is None or not np.isfinite(x) else f"{x:.4g}"


def _p(x: float) -> str:
    """A paper value in prose (``2``, ``0.95``, ``100``)."""
    return f"{x:g}"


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
        raise MissingDataError(f"{table.name}.csv has no rows with {shown}")
    return rows


def _sigma(table: Table, target: float) -> float:
    """The σ̂ value of the table closest to ``target`` (within 1 % in log), else
    MissingDataError."""
    values = table.unique("sigma_hat")
    values = values[values > 0]
    if values.size:
        best = values[np.argmin(np.abs(np.log10(values) - math.log10(target)))]
        if abs(math.log10(best) - math.log10(target)) < 0.005:
            return float(best)
    raise MissingDataError(f"{table.name}.csv has no σ̂ = {target:g}")


def _nonempty(table: Table) -> Table:
    if table.nrows == 0:
        raise MissingDataError(f"{table.name}.csv has no rows")
    return table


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
    paper (:data:`standoff.facts.PAPER_TABLE1`; a mismatch with table1.csv's paper_* columns is
    reported in ``detail``)."""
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
                notes.append(f"{label}: {value:.2f} vs {reference:.{TABLE1_DECIMALS}f} {unit} "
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
        verdict = worst(*grades.values())
        if policy in CALIBRATED_TABLE1_ROWS and verdict in (REPRODUCED, APPROXIMATELY):
            notes.insert(0, f"k_p fitted to this row (fit: {verdict})")
            verdict = CALIBRATED
        rows.append({"policy": policy, "standoff": ours[policy], "paper": paper,
                     "grades": grades, "verdict": verdict, "source": source,
                     "detail": "; ".join(notes)})
    return rows


# -- checks -------------------------------------------------------------------------------------
class Result(NamedTuple):
    """What a check function returns."""

    standoff: str                  # standoff's number(s), as text for the checklist
    verdict: str
    detail: str
    headline: tuple[float, ...]    # the unrounded numbers behind the verdict (Check.headline)


@dataclass(frozen=True)
class Check:
    """One quantitative statement of the paper.

    ``needs`` lists alternatives: the check runs when every artifact of at least one
    alternative is present (e.g. ``(("table1",), ("fig3",))``).  ``headline`` names the numbers
    of ``Result.headline``."""

    id: str
    statement: str
    paper: str
    tolerance: str
    needs: tuple[tuple[str, ...], ...]
    function: Callable[[Mapping[str, Table]], Result]
    headline: str = ""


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
    #: the unrounded numbers behind the verdict (empty when not computed)
    headline: tuple[float, ...] = ()
    #: one sentence: why the row is not "reproduced" (WHY; "" when it is, or not computed)
    why: str = ""


def _numbers(*values: Any) -> tuple[float, ...]:
    out: list[float] = []
    for value in values:
        if np.ndim(value):
            out += [float(v) for v in np.asarray(value, dtype=float).ravel()]
        else:
            out.append(float(value))
    return tuple(out)


def _crossings_check(sigma: float):
    def check(tables):
        sec4 = tables["sec4"]
        rows = _rows(sec4, quantity="crossing")
        s = _sigma(rows, sigma)
        values = np.sort(rows.where(sigma_hat=s)["value"])
        text = ", ".join(f"{v:.3f}" for v in values)
        paper = SEC4_CROSSINGS
        if len(values) != len(paper):
            return Result(text or "none", NOT_REPRODUCED,
                          f"{len(values)} crossing(s), the paper has {len(paper)}",
                          _numbers(values))
        verdicts = []
        for v, p in zip(values, paper):
            if abs(v - p) <= CROSSING_TOL + 1e-12:
                verdicts.append(REPRODUCED)
            elif abs(v - p) <= CROSSING_REL_APPROX * p:
                verdicts.append(APPROXIMATELY)
            else:
                verdicts.append(NOT_REPRODUCED)
        detail = "; ".join(f"{v:.3f} vs {p} (Δ = {v - p:+.3f})" for v, p in zip(values, paper))
        return Result(text, worst(*verdicts), detail, _numbers(values))
    return check


def _threshold_from_fig7(fig7: Table) -> float | None:
    t = fig7.sorted_by("sigma_hat")
    return log_crossing(t["sigma_hat"], t["J_gamma_min"], t["J_r_min"])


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
        raise MissingDataError("no phase_range_threshold row in sec4.csv and no crossing in "
                               "fig7.csv")
    paper = PHASE_RANGE_THRESHOLD
    error = abs(value - paper) / paper
    factor = max(value / paper, paper / value) if value > 0 else math.inf
    if error <= THRESHOLD_REL:
        verdict = REPRODUCED
    elif factor <= THRESHOLD_FACTOR_APPROX:
        verdict = APPROXIMATELY
    else:
        verdict = NOT_REPRODUCED
    notes.append(f"{100 * (value - paper) / paper:+.1f} % from {_p(paper)} (exact value "
                 "√3 = 1.732 from Eqs. 31, 32)")
    return Result(f"{value:.4g}", verdict, "; ".join(notes), (value,))


def _check_fig5_flat(tables):
    fig5 = tables["fig5"]
    s1, s100 = _sigma(fig5, FIG5_PHASE_FLAT_SIGMA), _sigma(fig5, FIG5_RANGE_FLAT_SIGMA)
    rows = fig5.where(sigma_hat=s1)
    phase_effect = float(np.max([np.ptp(rows.where(r_hat=r)["eta_hat"])
                                 for r in rows.unique("r_hat")]))
    rows = fig5.where(sigma_hat=s100)
    range_effect = float(np.max([np.ptp(rows.where(gamma_hat_rad=g)["eta_hat"])
                                 for g in rows.unique("gamma_hat_rad")]))
    verdict = worst(grade(phase_effect, FLAT_TOL, FLAT_TOL_APPROX),
                    grade(range_effect, FLAT_TOL, FLAT_TOL_APPROX))
    low, high = _p(FIG5_PHASE_FLAT_SIGMA), _p(FIG5_RANGE_FLAT_SIGMA)
    return Result(f"phase effect {phase_effect:.2g} (σ̂={low}), range effect "
                  f"{range_effect:.2g} (σ̂={high})", verdict,
                  f"largest change of η̂_D along γ̂ at fixed r̂ (σ̂ = {low}) and along r̂ at "
                  f"fixed γ̂ (σ̂ = {high})", (phase_effect, range_effect))


def _check_fig7_closed_form(tables):
    t = _nonempty(tables["fig7"])
    s = t["sigma_hat"]
    keep = np.isfinite(s)
    if not keep.any():
        raise MissingDataError("fig7.csv has no finite σ̂")
    jr = s ** 2 / (s ** 2 + 1)
    jg = 4 * s ** 2 / (s ** 2 + 1) ** 2
    error_r = float(np.max(np.abs(t["J_r_min"] - jr)[keep]))
    error_g = float(np.max(np.abs(t["J_gamma_min"] - jg)[keep]))
    verdict = worst(grade(error_r, CLOSED_FORM_TOL, CLOSED_FORM_TOL_APPROX),
                    grade(error_g, CLOSED_FORM_TOL, CLOSED_FORM_TOL_APPROX))
    return Result(f"max |Δ| = {error_r:.2g} (Ĵ_r), {error_g:.2g} (Ĵ_γ)", verdict,
                  f"over {int(keep.sum())} σ̂ values in [{np.nanmin(s):g}, {np.nanmax(s):g}]",
                  (error_r, error_g))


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
        detail += f" (shorter than {_ORBITS_TEXT} orbits)"
    return Result(f"min final η̂ = {_g(worst_value)}", grade(error, ETA_TOL, ETA_TOL_APPROX),
                  detail, (worst_value,))


def _check_fig8_gamma0(tables):
    fig8 = tables["fig8"]
    rows = _rows(fig8, sweep="r_hat")
    rows = rows.mask(rows["r_hat"] > 1e-12)
    if rows.nrows == 0:
        raise MissingDataError("fig8.csv has no r̂ > 0 rows")
    verdicts, parts, numbers = [], [], []
    for s in rows.unique("sigma_hat"):
        group = rows.where(sigma_hat=s)
        if s <= FIG8_BELOW_ONE_UP_TO + 1e-9:
            peak = float(np.max(group["eta_hat"]))  # a nan fails the check
            if peak < FIG8_BELOW_ONE_CLEAR:
                verdicts.append(REPRODUCED)
            elif peak < 1.0 - 1e-9:
                verdicts.append(APPROXIMATELY)
            else:
                verdicts.append(NOT_REPRODUCED)
            parts.append(f"{_sigma_text(s)}: max η̂ {peak:.4f}")
            numbers.append(peak)
        elif s >= FIG8_LARGE_SIGMA - 1e-9:
            finals = [_final(group.where(r_hat=r)) for r in group.unique("r_hat")]
            low = float(np.min(finals))
            verdicts.append(grade(abs(1 - low), ETA_TOL, ETA_TOL_APPROX))
            parts.append(f"{_sigma_text(s)}: min final η̂ {low:.4f} (→ 1)")
            numbers.append(low)
    if not verdicts:
        raise MissingDataError(f"fig8.csv has neither σ̂ ≤ {_p(FIG8_BELOW_ONE_UP_TO)} nor "
                               f"σ̂ ≥ {_p(FIG8_LARGE_SIGMA)}")
    return Result("; ".join(parts), worst(*verdicts),
                  f"σ̂ ≤ {_p(FIG8_BELOW_ONE_UP_TO)}: η̂ must stay below 1 at every step "
                  f"(< {_p(FIG8_BELOW_ONE_CLEAR)} reproduced, < 1 approximately); "
                  f"σ̂ ≥ {_p(FIG8_LARGE_SIGMA)}: final η̂ ≈ 1", tuple(numbers))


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
            raise MissingDataError("fig9_settling.csv has no r_hat / gamma_hat sweep rows"
                                   + (f" ({grid_note})" if grid_note else ""))
    t = tables["fig9"]
    times, settled = [], []
    for sweep in t.unique("sweep"):
        rows = t.where(sweep=sweep)
        column = "r_hat" if sweep == "r_hat" else "gamma_hat_rad"
        for value in rows.unique(column):
            line = rows.where(**{column: value}).sorted_by("t_s")
            above = np.nonzero(~(line["rho_max_m"] <= FIG9_RHO_THRESHOLD_M))[0]
            first = 0 if above.size == 0 else above[-1] + 1
            settled.append(first < line.nrows)
            times.append(float(line["t_s"][first]) if first < line.nrows else math.nan)
    return (np.array(times), np.array(settled, dtype=bool), "fig9.csv (computed from ρ_max)",
            grid_note)


def _check_fig9_settling(tables):
    times, settled, source, grid_note = _settling_times(tables)
    if times.size == 0:
        raise MissingDataError("no settling times")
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
    return Result(text, verdict, f"from {source}" + (f"; {grid_note}" if grid_note else ""),
                  (low, high, float(times.size), float(unsettled)))


def _check_fig9_fraction(tables):
    fig9 = tables["fig9"]
    rows = _rows(fig9, sweep="r_hat")
    radii = rows.unique("r_hat")
    if 0.0 not in radii or len(radii) < 2:
        raise MissingDataError("fig9.csv needs r̂ = 0 and r̂ > 0 in the r_hat sweep")
    lines = {r: rows.where(r_hat=r).sorted_by("t_s") for r in radii}
    t_end = min(float(np.nanmax(line["t_s"])) for line in lines.values())
    final = {r: float(np.interp(t_end, line["t_s"], line["rho_max_m"]))
             for r, line in lines.items()}
    gap = max(final[r] - final[0.0] for r in radii if r > 0)
    verdict = (REPRODUCED if gap < FIG9_RANGE_OFFSET_COST_M else
               APPROXIMATELY if gap < FRACTION_APPROX_M else NOT_REPRODUCED)
    return Result(f"max Δρ_max = {gap:.3f} m at t = {t_end:g} s", verdict,
                  f"ρ_max at the end: {final[0.0]:.3f} m (r̂ = 0) to "
                  f"{max(final.values()):.3f} m", (gap, t_end))


def _check_fig10_three_orbits(sigma: float):
    def check(tables):
        fig10 = tables["fig10"]
        s = _sigma(fig10, sigma)
        rows = _rows(fig10, sigma_hat=s, policy="gvf")
        late = rows.mask(rows["t_hat"] > SIX_PI)
        if late.nrows == 0:
            raise MissingDataError(f"fig10.csv has no t̂ > {_SIX_PI_TEXT}")
        lows = {sep: float(np.nanmin(late.where(separation_deg=sep)["eta_hat"]))
                for sep in late.unique("separation_deg")}
        sep, low = min(lows.items(), key=lambda kv: kv[1])
        error = float(np.max(np.abs(1 - late["eta_hat"])))
        detail = f"lowest at γ_des = {sep:g}°; γ_des present: " + \
                 ", ".join(f"{v:g}°" for v in lows)
        return Result(f"min η̂ for t̂ > {_SIX_PI_TEXT} = {low:.4f}",
                      grade(error, ETA_TOL, ETA_TOL_APPROX),
                      _with_note(detail, late["eta_hat"]), (low, error))
    return check


def _check_fig10_circular_gvf(tables):
    fig10 = tables["fig10"]
    rows = _rows(fig10, sigma_hat=_sigma(fig10, FIG10_SIGMA_HAT[1]), policy="gvf")
    error = float(np.max(np.abs(rows["eta_hat"] - 1.0)))
    return Result(f"max |η̂ − 1| = {error:.3g}", grade(error, ETA_TOL, ETA_TOL_APPROX),
                  _with_note(f"over all k and γ_des ({rows.nrows} points)", rows["eta_hat"]),
                  (error,))


def _check_fig10_circular_rad(tables):
    fig10 = tables["fig10"]
    s = _sigma(fig10, FIG10_SIGMA_HAT[1])
    values = {p: _rows(fig10, sigma_hat=s, policy=p, separation_deg=0.0)["eta_hat"]
              for p in ("gvf_rad", "rad")}
    errors = {p: float(np.max(np.abs(v - 1.0))) for p, v in values.items()}
    error = max(errors.values())
    return Result(", ".join(f"{POLICY_TEXT[p]}: max |η̂ − 1| = {e:.3g}"
                            for p, e in errors.items()),
                  grade(error, ETA_TOL, ETA_TOL_APPROX),
                  _with_note(f"σ̂ = {_p(FIG10_SIGMA_HAT[1])}, γ_des = 0, all k",
                             np.concatenate(list(values.values()))),
                  tuple(errors.values()))


def _finals_by_separation(rows: Table) -> tuple[np.ndarray, np.ndarray]:
    seps = rows.unique("separation_deg")
    return seps, np.array([_final(rows.where(separation_deg=sep)) for sep in seps])


def _check_fig10_small_separation(tables):
    fig10 = tables["fig10"]
    s = _sigma(fig10, FIG10_SIGMA_HAT[0])
    verdicts, parts, all_finals = [], [], []
    for policy in ("gvf_rad", "rad"):
        seps, finals = _finals_by_separation(_rows(fig10, sigma_hat=s, policy=policy))
        all_finals.append(finals)
        if len(seps) < 2:
            raise MissingDataError(f"fig10.csv has fewer than two γ_des for {policy}")
        if np.all(np.diff(finals) < 0):
            verdicts.append(REPRODUCED)
        elif finals[0] > finals[-1]:
            verdicts.append(APPROXIMATELY)
        else:
            verdicts.append(NOT_REPRODUCED)
        parts.append(f"{POLICY_TEXT[policy]}: " + " > ".join(f"{v:.3f}" for v in finals))
    return Result("; ".join(parts), worst(*verdicts), _with_note(
        "final η̂ by increasing γ_des; reproduced if strictly decreasing, approximately if the "
        "smallest γ_des still beats the largest", np.concatenate(all_finals)),
        _numbers(*all_finals))


def _check_fig10_range_only(tables):
    fig10 = tables["fig10"]
    s = _sigma(fig10, FIG10_SIGMA_HAT[2])
    best = FIG10_RANGE_ONLY_BEST_SEPARATION_DEG
    verdicts, parts, all_finals, numbers = [], [], [], []
    for policy in ("gvf_rad", "rad"):
        seps, finals = _finals_by_separation(_rows(fig10, sigma_hat=s, policy=policy))
        all_finals.append(finals)
        at_best = [f for sep, f in zip(seps, finals) if abs(sep - best) < 1e-9]
        if not at_best:
            raise MissingDataError(f"fig10.csv has no γ_des = {best:g}° for {policy}")
        verdicts.append(grade(1 - float(np.min(finals)), ETA_TOL, ETA_TOL_APPROX))
        gap = float(np.nanmax(finals)) - at_best[0]
        verdicts.append(grade(gap, 1e-3, INEQ_MARGIN))
        parts.append(f"{POLICY_TEXT[policy]}: min final {np.nanmin(finals):.4f}, "
                     f"at {best:g}° {at_best[0]:.4f}")
        numbers += [float(np.nanmin(finals)), at_best[0]]
    return Result("; ".join(parts), worst(*verdicts), _with_note(
        f"all γ_des ≈ 1 at the end (tolerance {ETA_TOL}/{ETA_TOL_APPROX:.2f}), and "
        f"γ_des = {best:g}° the best (within 1e-3 reproduced, {INEQ_MARGIN} approximately)",
        np.concatenate(all_finals)), tuple(numbers))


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
    raise MissingDataError(f"fig11.csv has no {policy} at γ_des = {sep:g}°")


def _region(sigmas: np.ndarray, which: str) -> np.ndarray:
    if which == "below":
        keep = sigmas < _SPLIT * (1 - 1e-9)
    elif which == "above":
        keep = sigmas > _SPLIT * (1 + 1e-9)
    else:
        keep = sigmas >= _SPLIT * (1 - 1e-9)
    if not keep.any():
        raise MissingDataError(f"fig11.csv has no σ̂ {'<' if which == 'below' else '>'} "
                               f"{_p(_SPLIT)}")
    return keep


def _check_fig11_gvf90_best(tables):
    sigmas, lines = _fig11_lines(tables["fig11"])
    keep = _region(sigmas, "below")
    best = ("gvf", FIG11_BEST_SEPARATION_DEG)
    v = _line(lines, *best)[keep]
    others = np.array([values[keep] for key, values in lines.items() if key != best])
    best_other = np.nanmax(others, axis=0) if others.size else np.full(v.shape, -np.inf)
    violation = np.maximum.reduce([best_other - v - TIE, FIG11_GVF90_LOWER - v,
                                   _upper_violation(v), np.zeros_like(v)])
    share = float(np.mean(v >= best_other - TIE))
    return Result(f"η̂_450 in [{np.nanmin(v):.4f}, {np.nanmax(v):.4f}]; best at "
                  f"{100 * share:.0f} % of {v.size} σ̂ < {_p(_SPLIT)}",
                  grade_inequality(violation),
                  _with_note("inequality rule: best (ties within 1e-6) and "
                             f"{_p(FIG11_GVF90_LOWER)} < η̂ < 1 at every σ̂ < {_p(_SPLIT)} "
                             f"(η̂ ≤ 1 + {ETA_EXCESS_TOL:g} counts as < 1)", v),
                  (float(np.nanmin(v)), float(np.nanmax(v)), share))


def _check_fig11_gamma0(tables):
    sigmas, lines = _fig11_lines(tables["fig11"])
    keep = _region(sigmas, "below")
    values = np.array([_line(lines, p, 0.0)[keep] for p in ("gvf", "gvf_rad", "rad")])
    error = float(np.max(np.abs(values - FIG11_GAMMA0_VALUE)))
    spread = float(np.max(np.max(values, axis=0) - np.min(values, axis=0)))
    verdict = worst(grade(error, ETA_TOL, ETA_TOL_APPROX), grade(spread, ETA_TOL, ETA_TOL_APPROX))
    return Result(f"η̂_450 in [{np.nanmin(values):.4f}, {np.nanmax(values):.4f}], spread "
                  f"{spread:.3f}", verdict,
                  _with_note(f"max |η̂ − {_p(FIG11_GAMMA0_VALUE)}| and the largest difference "
                             f"between the three policies, σ̂ < {_p(_SPLIT)}", values),
                  (float(np.nanmin(values)), float(np.nanmax(values)), spread))


def _check_fig11_rad90_poor(tables):
    sigmas, lines = _fig11_lines(tables["fig11"])
    sep = FIG11_BEST_SEPARATION_DEG
    shares, relaxed, parts = [], [], []
    for policy in ("gvf_rad", "rad"):
        v = _line(lines, policy, sep)
        finite = np.isfinite(v)
        shares.append(float(np.mean(v[finite] < FIG11_RAD90_CEILING)))
        relaxed.append(float(np.mean(v[finite] < RAD90_CEILING_APPROX)))
        parts.append(f"{POLICY_TEXT[policy]}: < {_p(FIG11_RAD90_CEILING)} at "
                     f"{100 * shares[-1]:.0f} %")
    if min(shares) > 0.5:
        verdict = REPRODUCED
    elif min(relaxed) > 0.5:
        verdict = APPROXIMATELY
    else:
        verdict = NOT_REPRODUCED
    values = np.concatenate([_line(lines, p, sep) for p in ("gvf_rad", "rad")])
    return Result("; ".join(parts) + f" of {len(sigmas)} σ̂", verdict, _with_note(
        "'most of the range' = more than half of the σ̂ points; approximately if so with the "
        f"bound relaxed to {RAD90_CEILING_APPROX:.2f}", values), tuple(shares + relaxed))


def _check_fig11_rad_best(tables):
    sigmas, lines = _fig11_lines(tables["fig11"])
    keep = _region(sigmas, "above")
    radial = [v[keep] for (p, _s), v in lines.items() if p in ("rad", "gvf_rad")]
    gvf = [v[keep] for (p, _s), v in lines.items() if p == "gvf"]
    if not radial:
        raise MissingDataError("fig11.csv has no rad / gvf_rad lines")
    best_radial = np.nanmax(np.array(radial), axis=0)
    best_gvf = np.nanmax(np.array(gvf), axis=0) if gvf else np.full(best_radial.shape, -np.inf)
    violation = np.maximum(best_gvf - best_radial - TIE, 0.0)
    verdict = worst(grade_inequality(violation),
                    grade(float(np.max(1 - best_radial)), ETA_TOL, ETA_TOL_APPROX))
    share = float(np.mean(violation <= 0))
    return Result(f"best of μ_rad/μ_gvf_rad: η̂_450 ≥ {np.nanmin(best_radial):.4f}; beats μ_gvf "
                  f"at {100 * share:.0f} % of {keep.sum()} σ̂ > {_p(_SPLIT)}", verdict,
                  _with_note(f"inequality rule for 'best', ≈ 1 rule ({ETA_TOL}/"
                             f"{ETA_TOL_APPROX:.2f}) for the value", np.concatenate(radial + gvf)),
                  (float(np.nanmin(best_radial)), share))


def _check_fig11_rad_improves(tables):
    sigmas, lines = _fig11_lines(tables["fig11"])
    keep = _region(sigmas, "from")
    if keep.sum() < 2:
        raise MissingDataError(f"fig11.csv needs two σ̂ ≥ {_p(_SPLIT)}")
    errors = {}
    for policy in ("gvf", "gvf_rad", "rad"):
        candidates = [np.maximum(1 - v[keep], 0.0) for (p, _s), v in lines.items() if p == policy]
        if not candidates:
            raise MissingDataError(f"fig11.csv has no {policy}")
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
    return Result(f"1 − η̂_450 from σ̂ = {_p(_SPLIT)} to {sigmas[keep][-1]:g}: {text}", verdict,
                  _with_note(f"μ_rad monotone: {monotone}, lowest at the largest σ̂: {lowest}; "
                             "'keeps improving' = monotone and at least halved, 'plateau' = "
                             "less than halved (best γ_des of each; 1 − η̂ < 0 counts as 0)",
                             np.concatenate([v[keep] for v in lines.values()])),
                  tuple(ratios.values()))


def _check_fig11_gvf099(tables):
    sigmas, lines = _fig11_lines(tables["fig11"])
    keep = _region(sigmas, "above")
    gvf = [v[keep] for (p, _s), v in lines.items() if p == "gvf"]
    if not gvf:
        raise MissingDataError("fig11.csv has no gvf")
    best = np.nanmax(np.array(gvf), axis=0)
    return Result(f"μ_gvf η̂_450 ≥ {np.nanmin(best):.4f} for σ̂ > {_p(_SPLIT)}",
                  grade_inequality(FIG11_GVF_FLOOR - best),
                  _with_note(f"best γ_des of μ_gvf at each σ̂ > {_p(_SPLIT)}; inequality rule",
                             best),
                  (float(np.nanmin(best)),))


def _check_table1(policy: str):
    def check(tables):
        rows = {r["policy"]: r for r in table1_comparison(tables)}
        if policy not in rows:
            raise MissingDataError(f"no {policy} row")
        row = rows[policy]
        text = " / ".join(f"{row['standoff'][q[0]]:.2f}" for q in TABLE1_QUANTITIES)
        detail = row["detail"] or "all four within the paper's rounding"
        return Result(text, row["verdict"], f"{detail} [{row['source']}]",
                      tuple(row["standoff"][q[0]] for q in TABLE1_QUANTITIES))
    return check


def _check_min_range(tables):
    fig3 = _nonempty(tables["fig3"])
    lows = {str(p): float(np.nanmin(np.minimum(fig3.where(policy=p)["r1_m"],
                                               fig3.where(policy=p)["r2_m"])))
            for p in fig3.unique("policy")}
    error = max(abs(v - DESIRED_RANGE_M) for v in lows.values())
    return Result(", ".join(f"{POLICY_TEXT.get(p, p)} {v:.2f} m" for p, v in lows.items()),
                  grade(error / DESIRED_RANGE_M, TABLE1_M / DESIRED_RANGE_M, TABLE1_REL_APPROX),
                  "min over both aircraft", tuple(lows.values()))


_TABLE1_TOL = (f"each of the four numbers within the paper's rounding (±{TABLE1_DEG}° / "
               f"±{TABLE1_M} m) → reproduced; within ±{TABLE1_DEG_APPROX:g}° / "
               f"±{100 * TABLE1_REL_APPROX:g} % → approximately; else not reproduced")
_ETA_TOL_TEXT = (f"|η̂ − v| ≤ {ETA_TOL} → reproduced, ≤ {ETA_TOL_APPROX} → approximately")
_INEQ_TEXT = (f"holds at every point → reproduced; at ≥ {100 * INEQ_FRACTION:.0f} % of points "
              f"and violated by ≤ {INEQ_MARGIN} elsewhere → approximately")
_EXCESS_TEXT = (f"η̂ above 1 by ≤ {ETA_EXCESS_TOL:g} counts as < 1 (the paper's bound holds for "
                "r ≥ r_min; the closed loop dips slightly inside r_min, see docs/tables.md); a "
                "larger excess counts in full")

_X1, _X2 = (_p(x) for x in SEC4_CROSSINGS)
_S_LOW, _S_MID, _S_HIGH = (_p(s) for s in FIG10_SIGMA_HAT)
_SEP = _p(FIG11_BEST_SEPARATION_DEG)
_LO_S, _HI_S = (_p(t) for t in SETTLING_WINDOW_S)


def _table1_check(policy: str) -> Check:
    return Check(f"table1.{policy}",
                 f"Table 1, {POLICY_TEXT[policy]}: min γ / max γ [deg] / max r₁ / max r₂ [m]",
                 paper_text(PAPER_TABLE1[policy], TABLE1_DECIMALS), _TABLE1_TOL,
                 (("table1",), ("fig3",)), _check_table1(policy),
                 "standoff's min γ, max γ [deg], max r₁, max r₂ [m]")


def _crossing_statement(sigma: float, first: bool) -> str:
    if first:
        return (f"Sec. IV, σ̂ = {_p(sigma)}: Ĵ_γ and Ĵ_r cross at x ≈ {_X1} and x ≈ {_X2} "
                "(between them a phase error costs more than a range error)")
    return f"Sec. IV, σ̂ = {_p(sigma)}: the same crossings ≈ {_X1} and ≈ {_X2}"


CHECKS: tuple[Check, ...] = (
    Check(f"sec4.crossings.{_p(SEC4_CROSSINGS_SIGMA_HAT[0])}",
          _crossing_statement(SEC4_CROSSINGS_SIGMA_HAT[0], True), f"≈ {_X1} and ≈ {_X2}",
          f"each crossing within ±{CROSSING_TOL} (the paper's rounding) → reproduced, within "
          f"±{100 * CROSSING_REL_APPROX:g} % → approximately; not exactly two crossings → not "
          "reproduced", (("sec4",),), _crossings_check(SEC4_CROSSINGS_SIGMA_HAT[0]),
          "the crossings x, ascending"),
    Check(f"sec4.crossings.{_p(SEC4_CROSSINGS_SIGMA_HAT[1])}",
          _crossing_statement(SEC4_CROSSINGS_SIGMA_HAT[1], False), f"≈ {_X1} and ≈ {_X2}",
          f"as for σ̂ = {_p(SEC4_CROSSINGS_SIGMA_HAT[0])} (±{CROSSING_TOL}, "
          f"±{100 * CROSSING_REL_APPROX:g} %)",
          (("sec4",),), _crossings_check(SEC4_CROSSINGS_SIGMA_HAT[1]),
          "the crossings x, ascending"),
    Check("sec4.threshold",
          "Fig. 7: the cost is more robust to phase than to range error for σ̂ below a threshold",
          f"σ̂ ≤ {_p(PHASE_RANGE_THRESHOLD)}",
          f"within ±{100 * THRESHOLD_REL:g} % of {_p(PHASE_RANGE_THRESHOLD)} → reproduced; within "
          f"a factor {THRESHOLD_FACTOR_APPROX} (read off a log axis) → approximately",
          (("sec4",), ("fig7",)), _check_threshold, "the threshold σ̂"),
    Check("fig5.flat",
          f"Fig. 5: at σ̂ = {_p(FIG5_PHASE_FLAT_SIGMA)} the phase has no effect on η̂_D; at "
          f"σ̂ = {_p(FIG5_RANGE_FLAT_SIGMA)} the range has none",
          "no effect",
          f"largest change ≤ {FLAT_TOL} → reproduced, ≤ {FLAT_TOL_APPROX} → approximately",
          (("fig5",),), _check_fig5_flat, "phase effect, range effect"),
    Check("fig7.closed_form",
          "Eqs. 31, 32: min Ĵ_r = σ̂²/(σ̂²+1), min Ĵ_γ = 4σ̂²/(σ̂²+1)²", "closed forms",
          f"max |Δ| ≤ {CLOSED_FORM_TOL:g} → reproduced, ≤ {CLOSED_FORM_TOL_APPROX:g} → "
          "approximately", (("fig7",),), _check_fig7_closed_form, "max |Δ| of Ĵ_r, of Ĵ_γ"),
    Check("fig8.r0_limit",
          "Fig. 8: with r̂ = 0, η̂_k → 1 for every γ̂ and σ̂ (phase does not matter in the long "
          "run)", "η̂_k → 1", f"lowest final η̂ ≈ 1: {_ETA_TOL_TEXT}", (("fig8",),),
          _check_fig8_r0, "the final η̂ farthest from 1"),
    Check("fig8.gamma0_below",
          "Fig. 8: with γ̂ = 0 and r̂ > 0, η̂_k stays below 1, except for large σ̂ where the "
          "limit → 1", "η̂ → η₀(r̂, σ̂) ≤ 1; → 1 only for σ̂ → ∞",
          f"σ̂ ≤ {_p(FIG8_BELOW_ONE_UP_TO)}: max η̂ < {_p(FIG8_BELOW_ONE_CLEAR)} → reproduced, "
          f"< 1 → approximately; σ̂ ≥ {_p(FIG8_LARGE_SIGMA)}: final η̂ ≈ 1 "
          f"({ETA_TOL}/{ETA_TOL_APPROX})", (("fig8",),), _check_fig8_gamma0,
          "per σ̂, ascending: max η̂ (small σ̂) or min final η̂ (large σ̂)"),
    Check("fig9.settling",
          f"Fig. 9b: ρ_max falls below {_p(FIG9_RHO_THRESHOLD_M)} m within {_LO_S}–{_HI_S} s "
          "for every offset of the r̂ sweep (γ̂ = 0) and the γ̂ sweep (r̂ = 0) "
          f"(σ̂ = {_p(FIG9_SIGMA_HAT)})",
          f"{_LO_S}–{_HI_S} s",
          "graded on the r_hat and gamma_hat sweep rows only (the r̂ × γ̂ grid goes beyond the "
          "paper; its range is in the detail): all settled within "
          f"[{SETTLING_WINDOW_S[0] - SETTLING_SLACK_S:g}, "
          f"{SETTLING_WINDOW_S[1] + SETTLING_SLACK_S:g}] s (±1 sample) → reproduced; within "
          f"[{SETTLING_WINDOW_APPROX_S[0]:g}, {SETTLING_WINDOW_APPROX_S[1]:g}] s → approximately; "
          "any sweep configuration unsettled → not reproduced",
          (("fig9_settling",), ("fig9",)), _check_fig9_settling,
          "shortest, longest settling time [s], sweep configurations, unsettled"),
    Check("fig9.fraction_metre",
          "Fig. 9a: the information lost to a range offset (γ̂ = 0, r̂ > 0) costs only fractions "
          "of a metre in ρ_max", f"< {_p(FIG9_RANGE_OFFSET_COST_M)} m",
          f"largest final ρ_max gap to r̂ = 0 below {_p(FIG9_RANGE_OFFSET_COST_M)} m → "
          f"reproduced, below {_p(FRACTION_APPROX_M)} m → approximately",
          (("fig9",),), _check_fig9_fraction, "largest final ρ_max gap [m], at t [s]"),
    Check(f"fig10.three_orbits.{_S_LOW}",
          f"Fig. 10a (σ̂ = {_S_LOW}): μ_gvf captures most information after about "
          f"{_ORBITS_TEXT} orbits, for every γ_des", f"η̂^gvf ≈ 1 for t̂ > {_SIX_PI_TEXT}",
          f"every point with t̂ > {_SIX_PI_TEXT} ≈ 1: {_ETA_TOL_TEXT}", (("fig10",),),
          _check_fig10_three_orbits(FIG10_SIGMA_HAT[0]),
          f"min η̂ for t̂ > {_SIX_PI_TEXT}, max |1 − η̂| there"),
    Check(f"fig10.three_orbits.{_S_HIGH}",
          f"Fig. 10c (σ̂ = {_S_HIGH}): μ_gvf again ≈ 1 after several orbits",
          f"η̂^gvf ≈ 1 for t̂ > {_SIX_PI_TEXT}",
          f"every point with t̂ > {_SIX_PI_TEXT} ≈ 1: {_ETA_TOL_TEXT}", (("fig10",),),
          _check_fig10_three_orbits(FIG10_SIGMA_HAT[2]),
          f"min η̂ for t̂ > {_SIX_PI_TEXT}, max |1 − η̂| there"),
    Check("fig10.circular_gvf",
          f"Fig. 10b (σ̂ = {_S_MID}): μ_gvf is ideal at every step", "η̂^gvf = 1.0 ∀k",
          f"max |η̂ − 1| over all k and γ_des: {_ETA_TOL_TEXT}", (("fig10",),),
          _check_fig10_circular_gvf, "max |η̂ − 1|"),
    Check("fig10.circular_rad",
          f"Fig. 10b (σ̂ = {_S_MID}, γ_des = 0): μ_gvf_rad and μ_rad are ideal at every step",
          "η̂^gvf_rad = η̂^rad = 1.0 ∀k", f"max |η̂ − 1| over all k: {_ETA_TOL_TEXT}",
          (("fig10",),), _check_fig10_circular_rad, "max |η̂ − 1| of μ_gvf_rad, of μ_rad"),
    Check("fig10.small_separation",
          f"Fig. 10a (σ̂ = {_S_LOW}): μ_gvf_rad and μ_rad gain more information the smaller "
          "γ_des", "better for smaller γ_des",
          "final η̂ strictly decreasing in γ_des for both → reproduced; smallest γ_des better "
          "than the largest → approximately", (("fig10",),), _check_fig10_small_separation,
          "final η̂ by increasing γ_des, μ_gvf_rad then μ_rad"),
    Check("fig10.range_only",
          f"Fig. 10c (σ̂ = {_S_HIGH}): μ_gvf_rad and μ_rad capture most information for every "
          f"γ_des, best at γ_des = {_p(FIG10_RANGE_ONLY_BEST_SEPARATION_DEG)}°",
          f"η̂ ≈ 1, best at {_p(FIG10_RANGE_ONLY_BEST_SEPARATION_DEG)}°",
          f"final η̂ ≈ 1 ({ETA_TOL}/{ETA_TOL_APPROX}) and "
          f"{_p(FIG10_RANGE_ONLY_BEST_SEPARATION_DEG)}° best within 1e-3 ({INEQ_MARGIN} "
          "approximately)", (("fig10",),), _check_fig10_range_only,
          "per policy (μ_gvf_rad, μ_rad): min final η̂, final η̂ at the best γ_des"),
    Check("fig11.gvf90_best",
          f"Fig. 11a: for σ̂ < {_p(_SPLIT)} the best policy is μ_gvf with γ_des = {_SEP}°, with "
          f"{_p(FIG11_GVF90_LOWER)} < η̂_450 < 1",
          f"best; {_p(FIG11_GVF90_LOWER)} < η̂_450^gvf < 1", f"{_INEQ_TEXT}; {_EXCESS_TEXT}",
          (("fig11",),),
          _check_fig11_gvf90_best, "min, max η̂_450, share of σ̂ where best"),
    Check("fig11.gamma0_095",
          f"Fig. 11a: with γ_des = 0 all three policies reach the same η̂_450 ≈ "
          f"{_p(FIG11_GAMMA0_VALUE)} (σ̂ < {_p(_SPLIT)})",
          f"η̂_450 ≈ {_p(FIG11_GAMMA0_VALUE)}, all three alike",
          f"|η̂ − {_p(FIG11_GAMMA0_VALUE)}| and the spread between policies: {_ETA_TOL_TEXT}",
          (("fig11",),), _check_fig11_gamma0, "min, max η̂_450, largest spread between policies"),
    Check("fig11.rad90_poor",
          f"Fig. 11a: with γ_des = {_SEP}° μ_gvf_rad and μ_rad stay below "
          f"{_p(FIG11_RAD90_CEILING)} over most of the σ̂ range",
          f"η̂_450 < {_p(FIG11_RAD90_CEILING)} over most of the range",
          f"below {_p(FIG11_RAD90_CEILING)} at more than half of the σ̂ points (both) → "
          f"reproduced; below {RAD90_CEILING_APPROX:.2f} → approximately", (("fig11",),),
          _check_fig11_rad90_poor,
          "share of σ̂ below the bound (μ_gvf_rad, μ_rad), then below the relaxed bound"),
    Check("fig11.rad_best_large",
          f"Fig. 11a: for σ̂ > {_p(_SPLIT)} μ_gvf_rad and μ_rad perform best and capture most "
          "information",
          "best; η̂_450 ≈ 1.0", f"'best': {_INEQ_TEXT}; value: {_ETA_TOL_TEXT}",
          (("fig11",),), _check_fig11_rad_best,
          "min η̂_450 of the better radial policy, share of σ̂ where it beats μ_gvf"),
    Check("fig11.rad_improves",
          f"Fig. 11b: for σ̂ > {_p(_SPLIT)} μ_rad keeps improving with σ̂ while the others "
          "plateau",
          "1 − η̂^rad decreasing; others flat",
          f"μ_rad's 1 − η̂ monotone, at least halved from σ̂ = {_p(_SPLIT)} to the largest σ̂ and "
          "the lowest there, others less than halved → reproduced; μ_rad so but another policy "
          "also halved → approximately", (("fig11",),), _check_fig11_rad_improves,
          "ratio of 1 − η̂_450 at the largest σ̂ to that at the split: μ_gvf, μ_gvf_rad, μ_rad"),
    Check("fig11.gvf_099",
          f"Fig. 11a: even where the others are better (σ̂ > {_p(_SPLIT)}), μ_gvf keeps "
          f"η̂_450 > {_p(FIG11_GVF_FLOOR)}",
          f"η̂_450^gvf > {_p(FIG11_GVF_FLOOR)}", _INEQ_TEXT, (("fig11",),), _check_fig11_gvf099,
          "min η̂_450 of μ_gvf's best γ_des"),
    _table1_check("gvf"),
    _table1_check("gvf_rad"),
    _table1_check("rad"),
    Check("table1.min_range",
          f"Sec. II: in all cases the minimum range is the desired {_p(DESIRED_RANGE_M)} m",
          f"min r = {_p(DESIRED_RANGE_M)} m",
          f"within ±{TABLE1_M} m → reproduced, ±{100 * TABLE1_REL_APPROX:g} % → approximately",
          (("fig3",),), _check_min_range, "min range [m] per policy (μ_gvf, μ_gvf_rad, μ_rad)"),
)


def run_checks(tables: Mapping[str, Table], checks: Sequence[Check] = CHECKS) -> list[Outcome]:
    """Evaluate every check on the loaded tables (name -> Table).

    A check whose tables are absent is ``not computed (artifact missing)``; one that raises
    :class:`MissingDataError` is ``not computed (data missing)``.  Any other exception is not
    caught: it propagates, with a note naming the check."""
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
            value, verdict, detail, headline = check.function(tables)
        except MissingDataError as missing:
            value, verdict, detail, headline = "—", NO_DATA, str(missing), ()
        except Exception as error:
            if hasattr(error, "add_note"):  # Python >= 3.11; the error propagates either way
                error.add_note(f"while evaluating check '{check.id}' on "
                               f"{', '.join(n + '.csv' for n in used)}")
            raise
        why = WHY.get(check.id, "") if verdict in (CALIBRATED, APPROXIMATELY,
                                                   NOT_REPRODUCED) else ""
        outcomes.append(Outcome(**base, standoff=value, verdict=verdict, detail=detail,
                                artifacts=used, headline=tuple(float(v) for v in headline),
                                why=why))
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


# -- beyond the paper: the info policy ----------------------------------------------------------
#: Verdicts of the info policy's bar (issue: "info ≥ the best paper policy"): it holds, or it
#: falls short (by how much is in the detail).  Not paper statements: they are graded apart from
#: :data:`CHECKS` and shown in their own report section.
HOLDS = "holds"
FALLS_SHORT = "falls short"
INFO_VERDICTS = (HOLDS, FALLS_SHORT, NO_DATA, NOT_COMPUTED)
#: The hard constraint: every aircraft's horizontal range ≥ standoff − 1 m.
INFO_STANDOFF_TOLERANCE_M = 1.0
INFO_SCENARIOS = ("table1", "fast_target", "crosswind")

#: Why info falls short where it does: one sentence per check, shown in the report.
_MYOPIA = (
    "The receding horizon (30 steps, about a third of an orbit) is myopic about the team's "
    "phase: at some σ̂ the planner trades phase for near-term information, the aircraft drift "
    "towards each other for longer than the horizon can see, and the information lost while "
    "they recover is not made up; longer or shorter horizons (25, 40 steps) fix some σ̂ and "
    "break others, so this is a limit of the receding-horizon design, not of one setting.")
INFO_WHY: dict[str, str] = {
    "info.dominance.table1": _MYOPIA,
    "info.dominance.fast_target": _MYOPIA,
    "info.dominance.crosswind": (
        "In the crosswind the ground speed differs by 20 m/s between the upwind and downwind "
        "sides of the orbit, so holding the team's phase needs plans spanning most of an orbit "
        "while the 30-step horizon sees about a third of one: at the σ̂ listed the planner "
        "trades phase for near-term information and the pair drifts together for longer than "
        "the horizon can see; horizons of 25 and 40 steps fix some of these σ̂ and break "
        "others, so this is a limit of the receding-horizon design, not of one setting."),
    "info.bearings_only": _MYOPIA,
    "info.range_only": _MYOPIA,
    "info.team3": (
        "With three aircraft the policy searches all 42875 joint choices of the 35 candidates "
        "each (7 speeds × 5 radii), so a shortfall comes from the myopic horizon: it sees a "
        "third of an orbit, and μ_gvf's evenly spaced orbit can come out slightly ahead at "
        "some σ̂."),
    "info.team4": (
        "With four aircraft the 35 candidates each give up to 1500625 joint choices, far more than the "
        "50000 the policy enumerates, so it improves one aircraft at a time (coordinate ascent), "
        "which can stop where a joint search would go on; with the myopic horizon this leaves "
        "μ_gvf's evenly spaced orbit slightly ahead at some σ̂."),
    "info.standoff": (
        "The rollout is exact, so a run inside r_des − 1 m means that no candidate kept the "
        "standoff over the horizon, and the policy took the one with the largest minimum "
        "range."),
}


def info_dominance_rows(tables: Mapping[str, Table]) -> list[dict[str, Any]]:
    """One row per (scenario, σ̂) of ``info_dominance``: η̂_450 of info, of the best paper policy
    (and which, at which γ_des), the margin info − best and the verdict (holds: margin ≥ 0)."""
    if "info_dominance" not in tables:
        return []
    t = tables["info_dominance"]
    rows = []
    for i in range(t.nrows):
        policy = str(t["best_paper_policy"][i])
        margin = float(t["info_margin"][i])
        rows.append(dict(
            scenario=str(t["scenario"][i]), sigma_hat=float(t["sigma_hat"][i]),
            eta_info=float(t["eta_hat_info"][i]), eta_best=float(t["eta_hat_best_paper"][i]),
            best_policy=policy,
            best_separation_deg=float(t[f"best_{policy}_separation_deg"][i]),
            margin=margin, min_range_m=float(t["info_min_range_m"][i]),
            verdict=HOLDS if margin >= 0 else FALLS_SHORT))
    return rows


def _check_info_dominance(scenario: str):
    def check(tables):
        rows = [r for r in info_dominance_rows(tables) if r["scenario"] == scenario]
        if not rows:
            raise MissingDataError(f"info_dominance.csv has no rows for scenario {scenario}")
        margins = np.array([r["margin"] for r in rows])
        sigmas = np.array([r["sigma_hat"] for r in rows])
        worst_index = int(np.argmin(margins))
        short = int(np.count_nonzero(margins < 0))
        verdict = HOLDS if short == 0 else FALLS_SHORT
        value = (f"min margin {margins[worst_index]:+.4f} at {_sigma_text(sigmas[worst_index])}"
                 f"; short at {short} of {len(rows)} σ̂")
        detail = (f"η̂_450 of info − best of μ_gvf / μ_gvf_rad over γ_des ∈ {{0°, 5°, …, 180°}}: "
                  f"from {margins.min():+.4f} to {margins.max():+.4f} (median "
                  f"{np.median(margins):+.4f})")
        if short:
            worst = rows[worst_index]
            detail += (f"; worst at {_sigma_text(worst['sigma_hat'])}: info "
                       f"{worst['eta_info']:.4f} against {POLICY_TEXT.get(worst['best_policy'], worst['best_policy'])} "
                       f"at {worst['best_separation_deg']:g}° {worst['eta_best']:.4f}")
        return value, verdict, detail, (float(margins[worst_index]), float(sigmas[worst_index]),
                                         float(short), float(np.median(margins)))
    return check


def _sensor_rows(tables, scenario: str) -> Table:
    rows = _rows(tables["info_sensors"], scenario=scenario)
    if not rows.nrows:
        raise MissingDataError(f"info_sensors.csv has no rows for scenario {scenario}")
    return rows


def _check_info_pure(scenario: str):
    def check(tables):
        rows = _sensor_rows(tables, scenario)
        info, gvf = float(rows["eta_hat_info"][0]), float(rows["eta_hat_gvf"][0])
        separation = float(rows["info_settled_separation_deg"][0])
        closed = float(rows["closed_form_separation_deg"][0])
        settled_range = float(rows["info_settled_range_m"][0])
        verdict = HOLDS if info >= gvf else FALLS_SHORT
        value = (f"η̂_450 {info:.4f} vs μ_gvf {gvf:.4f}; settles at {separation:.1f}° "
                 f"(closed form {closed:g}°), r ≈ {settled_range:.1f} m")
        detail = (f"info − μ_gvf at 90° = {info - gvf:+.4f}; mean |γ| over the second half "
                  f"{separation:.2f}°, {separation - closed:+.2f}° from the closed form")
        return value, verdict, detail, (info, gvf, separation, settled_range)
    return check


def _check_info_team(scenario: str):
    def check(tables):
        rows = _sensor_rows(tables, scenario)
        info, gvf = rows["eta_hat_info"], rows["eta_hat_gvf"]
        margins = info - gvf
        short = int(np.count_nonzero(margins < 0))
        value = ", ".join(f"{_sigma_text(s)}: {a:.4f} vs {b:.4f}"
                          for s, a, b in zip(rows["sigma_hat"], info, gvf))
        detail = (f"info − μ_gvf at 360°/N: from {margins.min():+.4f} to {margins.max():+.4f}; "
                  f"short at {short} of {rows.nrows}")
        return value, HOLDS if short == 0 else FALLS_SHORT, detail, tuple(float(m) for m in margins)
    return check


def _check_info_standoff(tables):
    t = tables["info_ranges"]
    if not t.nrows:
        raise MissingDataError("info_ranges.csv has no rows")
    margin = t["min_range_minus_standoff_m"]
    worst = int(np.argmin(margin))
    inside = int(np.count_nonzero(margin < -INFO_STANDOFF_TOLERANCE_M))
    value = (f"min r − r_des = {margin[worst]:+.4f} m ({t['scenario'][worst]}, aircraft "
             f"{int(t['aircraft'][worst])})")
    detail = (f"{t.nrows} aircraft-runs; {inside} inside r_des − {INFO_STANDOFF_TOLERANCE_M:g} m; "
              f"median min r − r_des {np.median(margin):+.3f} m")
    return value, HOLDS if inside == 0 else FALLS_SHORT, detail, (float(margin[worst]),
                                                                  float(inside))


INFO_CHECKS: tuple[Check, ...] = tuple(
    Check(f"info.dominance.{scenario}",
          f"info: η̂_450 ≥ the best of μ_gvf and μ_gvf_rad over γ_des ∈ {{0°, 5°, …, 180°}} at "
          f"every σ̂ ({scenario.replace('_', ' ')} scenario)",
          "info ≥ best paper policy", "holds if info − best ≥ 0 at every σ̂ (no tolerance)",
          (("info_dominance",),), _check_info_dominance(scenario),
          "worst margin, its σ̂, σ̂ points short, median margin")
    for scenario in INFO_SCENARIOS) + (
    Check("info.bearings_only",
          "info, bearings only: finds its own separation (closed form 90° at r_min) and beats "
          "μ_gvf at 90°", "90°; η̂ ≥ μ_gvf", "holds if η̂_info ≥ η̂_gvf",
          (("info_sensors",),), _check_info_pure("bearings_only"),
          "η̂_info, η̂_gvf, settled |γ| [deg], settled range [m]"),
    Check("info.range_only",
          "info, range only: finds its own separation (closed form 90°) and beats μ_gvf at 90°",
          "90°; η̂ ≥ μ_gvf", "holds if η̂_info ≥ η̂_gvf",
          (("info_sensors",),), _check_info_pure("range_only"),
          "η̂_info, η̂_gvf, settled |γ| [deg], settled range [m]"),
    Check("info.team3", "info, three aircraft: η̂_450 ≥ μ_gvf at 120° (σ̂ = 0.1, 1, 10)",
          "η̂ ≥ μ_gvf", "holds if info ≥ μ_gvf at every σ̂", (("info_sensors",),),
          _check_info_team("team3"), "info − μ_gvf per σ̂"),
    Check("info.team4", "info, four aircraft: η̂_450 ≥ μ_gvf at 90° (σ̂ = 0.1, 1, 10)",
          "η̂ ≥ μ_gvf", "holds if info ≥ μ_gvf at every σ̂", (("info_sensors",),),
          _check_info_team("team4"), "info − μ_gvf per σ̂"),
    Check("info.standoff",
          f"info: never inside the standoff by more than {INFO_STANDOFF_TOLERANCE_M:g} m",
          f"r ≥ r_des − {INFO_STANDOFF_TOLERANCE_M:g} m",
          "holds if every aircraft of every info run stays outside r_des − 1 m",
          (("info_ranges",),), _check_info_standoff, "min r − r_des [m], runs inside"),
)


def run_info_checks(tables: Mapping[str, Table]) -> list[Outcome]:
    """The info policy's bar (:data:`INFO_CHECKS`), graded like :func:`run_checks`; a row that
    falls short carries :data:`INFO_WHY`'s sentence."""
    outcomes = run_checks(tables, INFO_CHECKS)
    for o in outcomes:
        o.why = INFO_WHY.get(o.id, "") if o.verdict == FALLS_SHORT else ""
    return outcomes
