"""Beyond the paper: the information-seeking policy's bar (info_dominance.csv, info_sensors.csv,
info_ranges.csv).
"""
from __future__ import annotations

from dataclasses import replace
from typing import Any, Mapping

import numpy as np

from ..facts import POLICY_TEXT
from ..tables import Table
from .grading import (FALLS_SHORT, HOLDS, NO_DATA, NOT_COMPUTED, Check, MissingDataError, Outcome,
                      _rows, _sigma_text, run_checks)


#: Verdicts of the info policy's bar ("info ≥ the best paper policy"): it holds, or it falls
#: short (by how much is in the detail).  Not paper statements: they are graded apart from the
#: paper's checklist and shown in their own report section.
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


_INFO_CHECKS: tuple[Check, ...] = tuple(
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


#: The info policy's bar, each check with its INFO_WHY sentence (shown when it falls short).
INFO_CHECKS: tuple[Check, ...] = tuple(replace(c, why=INFO_WHY.get(c.id, "")) for c in _INFO_CHECKS)


def run_info_checks(tables: Mapping[str, Table]) -> list[Outcome]:
    """The info policy's bar (:data:`INFO_CHECKS`), graded like :func:`run_checks`; a row that
    falls short carries :data:`INFO_WHY`'s sentence."""
    return run_checks(tables, INFO_CHECKS)
