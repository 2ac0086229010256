"""Fig. 9: static target, error bound and settling time (fig9.csv, fig9_settling.csv).

Each check grades one quantitative statement of the paper; :mod:`standoff.checks` registers
this module's :data:`CHECKS` (with :data:`WHY`, the reason of every row that is not
"reproduced").
"""
from __future__ import annotations

import math

import numpy as np

from ..facts import (FIG9_RANGE_OFFSET_COST_M, FIG9_RHO_THRESHOLD_M, FIG9_SIGMA_HAT)
from ..tables import (settling_parts)
from .grading import (APPROXIMATELY, Check, FRACTION_APPROX_M, MissingDataError, NOT_REPRODUCED, REPRODUCED, Result, SETTLING_SLACK_S, SETTLING_WINDOW_APPROX_S, SETTLING_WINDOW_S, _p, _rows)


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


_LO_S, _HI_S = (_p(t) for t in SETTLING_WINDOW_S)

WHY: dict[str, str] = {}

#: The checks of this artifact, in report order.
CHECKS: tuple[Check, ...] = (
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
)
