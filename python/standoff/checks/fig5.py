"""Fig. 5: the surfaces of Eq. 28 (fig5.csv).

Each check grades one quantitative statement of the paper; :mod:`standoff.checks` registers
this module's :data:`CHECKS` (with :data:`WHY`, the reason of every row that is not
"reproduced").
"""
from __future__ import annotations


import numpy as np

from ..facts import (FIG5_PHASE_FLAT_SIGMA, FIG5_RANGE_FLAT_SIGMA)
from .grading import (Check, FLAT_TOL, FLAT_TOL_APPROX, Result, _p, _sigma, grade, worst)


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



WHY: dict[str, str] = {}

#: The checks of this artifact, in report order.
CHECKS: tuple[Check, ...] = (
    Check("fig5.flat",
          f"Fig. 5: at σ̂ = {_p(FIG5_PHASE_FLAT_SIGMA)} the phase has no effect on η̂_D; at "
          f"σ̂ = {_p(FIG5_RANGE_FLAT_SIGMA)} the range has none",
          "no effect",
          f"largest change ≤ {FLAT_TOL} → reproduced, ≤ {FLAT_TOL_APPROX} → approximately",
          (("fig5",),), _check_fig5_flat, "phase effect, range effect"),
)
