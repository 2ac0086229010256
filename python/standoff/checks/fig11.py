"""Fig. 11: moving target, final cost against σ̂ (fig11.csv).

Each check grades one quantitative statement of the paper; :mod:`standoff.checks` registers
this module's :data:`CHECKS` (with :data:`WHY`, the reason of every row that is not
"reproduced").
"""
from __future__ import annotations

import math

import numpy as np

from ..facts import (FIG11_BEST_SEPARATION_DEG, FIG11_GAMMA0_VALUE, FIG11_GVF90_LOWER, FIG11_GVF_FLOOR, FIG11_RAD90_CEILING, POLICY_TEXT)
from ..tables import (Table)
from .grading import (APPROXIMATELY, Check, ETA_EXCESS_TOL, ETA_TOL, ETA_TOL_APPROX, MissingDataError, NOT_REPRODUCED, RAD90_CEILING_APPROX, REPRODUCED, Result, TIE, _ETA_TOL_TEXT, _EXCESS_TEXT, _INEQ_TEXT, _SPLIT, _p, _upper_violation, _with_note, grade, grade_inequality, worst)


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


_SEP = _p(FIG11_BEST_SEPARATION_DEG)

#: Why a row is not "reproduced": one sentence each (the cause; numbers stay in the detail).
WHY: dict[str, str] = {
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
}

#: The checks of this artifact, in report order.
CHECKS: tuple[Check, ...] = (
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
)
