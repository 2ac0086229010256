"""Fig. 8: static target, cost against time (fig8.csv).

Each check grades one quantitative statement of the paper; :mod:`standoff.checks` registers
this module's :data:`CHECKS` (with :data:`WHY`, the reason of every row that is not
"reproduced").
"""
from __future__ import annotations

import math

import numpy as np

from .grading import (APPROXIMATELY, Check, ETA_TOL, ETA_TOL_APPROX, FIG8_BELOW_ONE_CLEAR, FIG8_BELOW_ONE_UP_TO, FIG8_LARGE_SIGMA, MissingDataError, NOT_REPRODUCED, REPRODUCED, Result, SIX_PI, _ETA_TOL_TEXT, _ORBITS_TEXT, _angle_text, _final, _g, _p, _rows, _sigma_text, grade, worst)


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



WHY: dict[str, str] = {}

#: The checks of this artifact, in report order.
CHECKS: tuple[Check, ...] = (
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
)
