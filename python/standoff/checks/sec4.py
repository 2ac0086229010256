"""Sec. IV: the crossings of the cost projections and the phase-vs-range threshold (sec4.csv, fig7.csv).

Each check grades one quantitative statement of the paper; :mod:`standoff.checks` registers
this module's :data:`CHECKS` (with :data:`WHY`, the reason of every row that is not
"reproduced").
"""
from __future__ import annotations

import math

import numpy as np

from ..facts import (PHASE_RANGE_THRESHOLD, SEC4_CROSSINGS, SEC4_CROSSINGS_SIGMA_HAT)
from ..tables import (Table)
from .grading import (APPROXIMATELY, CROSSING_REL_APPROX, CROSSING_TOL, Check, MissingDataError, NOT_REPRODUCED, REPRODUCED, Result, THRESHOLD_FACTOR_APPROX, THRESHOLD_REL, _numbers, _p, _rows, _sigma, log_crossing, worst)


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


_X1, _X2 = (_p(x) for x in SEC4_CROSSINGS)

def _crossing_statement(sigma: float, first: bool) -> str:
    if first:
        return (f"Sec. IV, σ̂ = {_p(sigma)}: Ĵ_γ and Ĵ_r cross at x ≈ {_X1} and x ≈ {_X2} "
                "(between them a phase error costs more than a range error)")
    return f"Sec. IV, σ̂ = {_p(sigma)}: the same crossings ≈ {_X1} and ≈ {_X2}"



#: Why a row is not "reproduced": one sentence each (the cause; numbers stay in the detail).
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
}

#: The checks of this artifact, in report order.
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
)
