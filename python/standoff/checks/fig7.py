"""Fig. 7: the minima of the projections against Eqs. 31, 32 (fig7.csv).

Each check grades one quantitative statement of the paper; :mod:`standoff.checks` registers
this module's :data:`CHECKS` (with :data:`WHY`, the reason of every row that is not
"reproduced").
"""
from __future__ import annotations


import numpy as np

from .grading import (CLOSED_FORM_TOL, CLOSED_FORM_TOL_APPROX, Check, MissingDataError, Result, _nonempty, grade, worst)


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



WHY: dict[str, str] = {}

#: The checks of this artifact, in report order.
CHECKS: tuple[Check, ...] = (
    Check("fig7.closed_form",
          "Eqs. 31, 32: min Ĵ_r = σ̂²/(σ̂²+1), min Ĵ_γ = 4σ̂²/(σ̂²+1)²", "closed forms",
          f"max |Δ| ≤ {CLOSED_FORM_TOL:g} → reproduced, ≤ {CLOSED_FORM_TOL_APPROX:g} → "
          "approximately", (("fig7",),), _check_fig7_closed_form, "max |Δ| of Ĵ_r, of Ĵ_γ"),
)
