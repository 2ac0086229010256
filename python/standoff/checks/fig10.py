"""Fig. 10: moving target, cost against time per policy (fig10.csv).

Each check grades one quantitative statement of the paper; :mod:`standoff.checks` registers
this module's :data:`CHECKS` (with :data:`WHY`, the reason of every row that is not
"reproduced").
"""
from __future__ import annotations


import numpy as np

from ..facts import (FIG10_RANGE_ONLY_BEST_SEPARATION_DEG, FIG10_SIGMA_HAT, POLICY_TEXT)
from ..tables import (Table)
from .grading import (APPROXIMATELY, Check, ETA_TOL, ETA_TOL_APPROX, INEQ_MARGIN, MissingDataError, NOT_REPRODUCED, REPRODUCED, Result, SIX_PI, _ETA_TOL_TEXT, _ORBITS_TEXT, _SIX_PI_TEXT, _final, _numbers, _p, _rows, _sigma, _with_note, grade, worst)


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


_S_LOW, _S_MID, _S_HIGH = (_p(s) for s in FIG10_SIGMA_HAT)

#: Why a row is not "reproduced": one sentence each (the cause; numbers stay in the detail).
WHY: dict[str, str] = {
    "fig10.three_orbits.0.01": (
        "μ_gvf holds the range but lets the phase swing (56°–147° in Table 1), so after three "
        "orbits η̂ still oscillates with the phase error and its low points sit just beyond the "
        "0.05 we allow for \"≈ 1\"."),
    "fig10.three_orbits.100": (
        "μ_gvf holds the range but lets the phase swing (56°–147° in Table 1), so after three "
        "orbits η̂ still oscillates with the phase error and its low points sit just beyond the "
        "0.05 we allow for \"≈ 1\"."),
}

#: The checks of this artifact, in report order.
CHECKS: tuple[Check, ...] = (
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
)
