"""Is the bound attained?  Verdicts and findings on ``estimators.csv`` (NumPy only).

``standoff reproduce`` writes ``estimators.csv``: on the Table 1 set-up, for each policy and
σ̂ ∈ {0.1, 1, 10}, the EKF (prior and measurement initialisation) and the batch MLE run in
Monte Carlo against the Cramér–Rao bound by the C++ library (docs/estimation.md).  This module
grades each row and states, from the numbers, where and why an estimator falls short; the
report (:mod:`standoff.report`) shows both.  Nothing here is a statement of the paper, so these
rows are kept apart from the paper's checklist (:data:`standoff.checks.CHECKS`).  Also known as
:mod:`standoff.attainment`.

Verdict of a row, from r = RMSE_pos/√CRLB_pos at k = 450 and its Monte Carlo standard error s
(delta method; with N runs of a 2-D Gaussian error s ≈ r/(2√N)):

* ``attained``: |r − 1| ≤ 3s -- the bound and the estimator cannot be told apart with these
  runs (a 3-standard-error test: a false "not attained" once in ~370 rows);
* ``nearly attained``: r − 1 ≤ NEAR_EXCESS + 3s (within 10 % of the bound, allowing for the
  sampling error);
* ``not attained``: anything larger;
* ``below the bound``: r < 1 − 3s, which an unbiased estimator cannot do: a defect of the bound
  or of the study, never a success.

Consistency is graded separately: ANEES at k = 450 inside its χ² 95 % band → ``consistent``.
"""
from __future__ import annotations

import math
from typing import Any, Mapping, Sequence

import numpy as np

from ..facts import POLICY_TEXT
from ..tables import Table
from .grading import Outcome

__all__ = ["ATTAINED", "BELOW", "NEAR_EXCESS", "NEARLY", "NOT_ATTAINED", "SE_FACTOR",
           "ATTAINMENT_VERDICTS", "TOLERANCE", "WHY", "attainment_rows", "findings",
           "run_attainment_checks"]

ATTAINED = "attained"
NEARLY = "nearly attained"
NOT_ATTAINED = "not attained"
BELOW = "below the bound"
ATTAINMENT_VERDICTS = (ATTAINED, NEARLY, NOT_ATTAINED, BELOW)
SE_FACTOR = 3.0     # standard errors: the sampling allowance of every verdict
NEAR_EXCESS = 0.10  # "nearly attained": within 10 % of the bound
SETTLED_RATIO = 1.1  # settled_k of estimators.csv (the C++ side's kSettledRatio)
EARLY_FAR = 2.0      # an early-epoch ratio this large is reported as a shortfall
TOLERANCE = (f"r = RMSE/√CRLB (position, k = 450), s its Monte Carlo standard error: "
             f"|r − 1| ≤ {SE_FACTOR:g}s → {ATTAINED}; r − 1 ≤ {NEAR_EXCESS:g} + {SE_FACTOR:g}s → "
             f"{NEARLY}; larger → {NOT_ATTAINED}; r < 1 − {SE_FACTOR:g}s → {BELOW}. ANEES at "
             "k = 450 inside its χ² 95 % band → consistent")

_ESTIMATOR_TEXT = {("ekf", "prior"): "EKF, prior init", ("ekf", "measurements"):
                   "EKF, measurement init", ("mle", "measurements"): "batch MLE",
                   ("mle", "prior"): "batch MLE (prior start)",
                   ("ukf", "prior"): "UKF, prior init", ("ukf", "measurements"):
                   "UKF, measurement init"}


#: Why a row falls short of the bound, by (estimator, init): the cause :func:`findings` states,
#: as one sentence for the row's ``why`` (the numbers stay in its detail).  Rows of other
#: estimators that fall short have no single cause and keep an empty ``why``.
WHY: dict[tuple[str, str], str] = {
    ("ekf", "prior"): (
        "Started from x̂₀ drawn from the prior (Eq. 36: 1000 m, 100 m/s), the EKF's first updates "
        "linearise the measurements about a point ~1000 m from the truth, far outside the "
        "region where h is close to linear, and the covariance contracts around a wrong "
        "solution; not the bound's fault: on the same draws the measurement-initialised EKF "
        "attains it."),
}


def policy_text(p: str) -> str:
    """μ_gvf, ..., μ_ideal."""
    return {**POLICY_TEXT, "ideal": "μ_ideal"}.get(p, p)


_policy = policy_text


def verdict(ratio: float, se: float) -> str:
    """The verdict of one row (module docstring)."""
    if not (math.isfinite(ratio) and math.isfinite(se)):
        return NOT_ATTAINED
    slack = 1e-12  # boundaries inclusive despite round-off (as checks.grade)
    if abs(ratio - 1.0) <= SE_FACTOR * se + slack:
        return ATTAINED
    if ratio < 1.0:
        return BELOW
    if ratio - 1.0 <= NEAR_EXCESS + SE_FACTOR * se + slack:
        return NEARLY
    return NOT_ATTAINED


def attainment_rows(table: Table) -> list[dict[str, Any]]:
    """One dict per row of estimators.csv, with its verdict and consistency."""
    rows = []
    for i in range(table.nrows):
        row = {name: (str(values[i]) if values.dtype.kind in "US" else float(values[i]))
               for name, values in table.items()}
        row["verdict"] = verdict(row["position_ratio"], row["position_ratio_se"])
        row["consistent"] = bool(row["anees_lower_95"] <= row["anees"] <= row["anees_upper_95"])
        row["label"] = _ESTIMATOR_TEXT.get((row["estimator"], row["init"]),
                                           f"{row['estimator']}, {row['init']} init")
        rows.append(row)
    return rows


def _id(row: Mapping[str, Any]) -> str:
    return f"estimators.{row['policy']}.{row['sigma_hat']:g}.{row['estimator']}_{row['init']}"


def _ratio_text(x: float) -> str:
    if not math.isfinite(x):
        return "nan"
    return f"{x:.3f}" if x < 10 else f"{x:.3g}"


def run_attainment_checks(tables: Mapping[str, Table]) -> list[Outcome]:
    """The rows of the "Is the bound attained?" section as checklist outcomes (empty when
    estimators.csv is absent).  ``headline``: r, s, velocity ratio, ANEES at k = 450, epochs
    outside the band, runs diverged at k = 450."""
    if "estimators" not in tables:
        return []
    outcomes = []
    for row in attainment_rows(tables["estimators"]):
        runs = int(row["runs"])
        consistency = "consistent" if row["consistent"] else "inconsistent"
        settled = ("never within 10 %" if not math.isfinite(row["settled_k"])
                   else f"within 10 % from k = {int(row['settled_k'])}")
        detail = (f"ANEES {row['anees']:.3g} in [{row['anees_lower_95']:.3f}, "
                  f"{row['anees_upper_95']:.3f}] → {consistency} (outside the band at "
                  f"{int(row['epochs_anees_outside_band'])} of {int(row['epochs_scored'])} "
                  "epochs); "
                  f"diverged {int(row['runs_diverged_final'])} of {runs} runs at k = "
                  f"{int(row['k'])} ({int(row['runs_ever_diverged'])} ever); "
                  f"r = {_ratio_text(row['position_ratio_k10'])} at k = 10, "
                  f"{_ratio_text(row['position_ratio_k50'])} at k = 50, {settled}; velocity "
                  f"r = {_ratio_text(row['velocity_ratio'])}")
        outcomes.append(Outcome(
            id=_id(row),
            statement=(f"{_policy(row['policy'])}, σ̂ = {row['sigma_hat']:g}: {row['label']} "
                       f"({runs} runs)"),
            paper="RMSE = √CRLB",
            standoff=(f"r = {_ratio_text(row['position_ratio'])} ± "
                      f"{row['position_ratio_se']:.3f}"),
            verdict=row["verdict"], detail=detail, tolerance=TOLERANCE,
            artifacts=["estimators"],
            why=(WHY.get((row["estimator"], row["init"]), "")
                 if row["verdict"] in (NEARLY, NOT_ATTAINED) else ""),
            headline=(row["position_ratio"], row["position_ratio_se"], row["velocity_ratio"],
                      row["anees"], row["epochs_anees_outside_band"],
                      row["runs_diverged_final"])))
    return outcomes


def _where(row: Mapping[str, Any]) -> str:
    return f"{_policy(row['policy'])}, σ̂ = {row['sigma_hat']:g}"


def _span(values: Sequence[float]) -> str:
    values = [v for v in values if math.isfinite(v)]
    if not values:
        return "nan"
    low, high = min(values), max(values)
    return _ratio_text(low) if abs(high - low) < 5e-4 else f"{_ratio_text(low)}–{_ratio_text(high)}"


def findings(tables: Mapping[str, Table]) -> list[str]:
    """Sentences stating, from estimators.csv, where the estimators attain the bound and where
    and why they do not (empty when the table is absent)."""
    if "estimators" not in tables:
        return []
    rows = attainment_rows(tables["estimators"])
    out: list[str] = []

    def select(estimator: str, init: str) -> list[dict[str, Any]]:
        return [r for r in rows if r["estimator"] == estimator and r["init"] == init]

    prior, measured, mle = select("ekf", "prior"), select("ekf", "measurements"), \
        select("mle", "measurements")
    sigmas = sorted({r["sigma_hat"] for r in rows})
    if measured:
        good = [r for r in measured if r["verdict"] == ATTAINED]
        consistent = [r for r in measured if r["consistent"]]
        text = (f"Initialised from the measurements, the EKF attains the bound at k = "
                f"{int(measured[0]['k'])} in {len(good)} of {len(measured)} cases "
                f"(RMSE/√CRLB {_span([r['position_ratio'] for r in measured])}), and its ANEES "
                f"is inside the χ² band at k = {int(measured[0]['k'])} in {len(consistent)} of "
                f"{len(measured)}.")
        short = [r for r in measured if r["verdict"] != ATTAINED]
        if short:
            text += " It falls short at " + "; ".join(
                f"{_where(r)} ({r['verdict']}, r = {_ratio_text(r['position_ratio'])} ± "
                f"{r['position_ratio_se']:.3f})" for r in short) + "."
        out.append(text)
    if prior:
        bad = [r for r in prior if r["verdict"] != ATTAINED]
        text = (f"Prior-initialised divergence: started from x̂₀ drawn from the prior (Eq. 36: "
                f"1000 m, 100 m/s) the EKF attains the bound in {len(prior) - len(bad)} of "
                f"{len(prior)} cases.")
        if bad:
            worst = max(bad, key=lambda r: r["position_ratio"] if math.isfinite(
                r["position_ratio"]) else math.inf)
            text += (f" Where it does not, RMSE/√CRLB at k = {int(worst['k'])} is "
                     f"{_span([r['position_ratio'] for r in bad])} and "
                     f"{_span([r['runs_diverged_final'] for r in bad])} of "
                     f"{int(worst['runs'])} runs end diverged (worst: {_where(worst)}, r = "
                     f"{_ratio_text(worst['position_ratio'])}, "
                     f"{int(worst['runs_diverged_final'])} diverged): the first updates "
                     "linearise the measurements about a point ~1000 m from the truth, where "
                     "the bearing seen from an aircraft 300 m away differs by tens of degrees or "
                     "more "
                     "from the truth's, far outside the region where h is close to linear, and "
                     "the covariance contracts around a wrong solution (ANEES up to "
                     f"{max(r['anees'] for r in bad):.3g}).")
            by_sigma = {s: [r for r in bad if r["sigma_hat"] == s] for s in sigmas}
            shares = {s: float(np.mean([r["runs_diverged_final"] / r["runs"] for r in g]))
                      for s, g in by_sigma.items() if g}
            if len(shares) > 1:
                most, least = max(shares, key=shares.get), min(shares, key=shares.get)
                text += (f" It is worst where the measurements are most precise: on average "
                         f"{100 * shares[most]:.0f} % of the runs diverge at σ̂ = {most:g} against "
                         f"{100 * shares[least]:.0f} % at σ̂ = {least:g} — with a small noise the "
                         "linearisation error, not the noise, dominates the innovation, and the "
                         "gain trusts it.")
            text += (" Not the bound's fault: on the same draws the measurement-initialised "
                     "EKF does attain it.")
        out.append(text)
    if measured:
        k10 = max(measured, key=lambda r: r["position_ratio_k10"])
        k50 = max(measured, key=lambda r: r["position_ratio_k50"])
        if k10["position_ratio_k10"] <= SETTLED_RATIO and k50["position_ratio_k50"] <= \
                SETTLED_RATIO:
            text = ("Early epochs: initialised from the measurements the EKF is within 10 % "
                    f"of the bound already at k = 10 in every case (largest r = "
                    f"{_ratio_text(k10['position_ratio_k10'])}, {_where(k10)}; at k = 50 at "
                    f"most {_ratio_text(k50['position_ratio_k50'])}): the first fixes put the "
                    "linearisation point within metres of the truth, where h is nearly linear "
                    "on the scale of the errors.")
        else:
            text = ("Early epochs: before the information has built up the measurement-"
                    "initialised EKF is above the bound — up to "
                    f"{_ratio_text(k10['position_ratio_k10'])} at k = 10 ({_where(k10)}) and "
                    f"{_ratio_text(k50['position_ratio_k50'])} at k = 50 ({_where(k50)}).")
        low = [r for r in measured if r["sigma_hat"] == min(sigmas)]
        if low:
            sigma = min(sigmas)
            text += (f" Bearings-dominated geometry (σ̂ = {sigma:g}: σ_R = r_min σ_θ/σ̂ = "
                     f"{300 * math.radians(1) / sigma:.3g} m, so the range adds little) is the "
                     "classic hard case of the EKF; here it gives RMSE/√CRLB "
                     f"{_span([r['position_ratio'] for r in low])} at k = "
                     f"{int(low[0]['k'])}: the two aircraft see the target from different "
                     "directions and triangulate, so it is never bearings-only along a single "
                     "line of sight.")
        out.append(text)
    if mle:
        good = [r for r in mle if r["verdict"] == ATTAINED]
        ses = [r["position_ratio_se"] for r in mle]
        text = (f"The batch MLE attains the bound in {len(good)} of {len(mle)} cases "
                f"(RMSE/√CRLB {_span([r['position_ratio'] for r in mle])}, "
                f"{int(mle[0]['runs'])} runs each, standard error {_span(ses)}).")
        early = [r for r in mle if r["position_ratio_k10"] > EARLY_FAR]
        if early:
            text += (" Early epochs: at k = 10 it is far above the bound at " + "; ".join(
                f"{_where(r)} (r = {_ratio_text(r['position_ratio_k10'])}, "
                f"{_ratio_text(r['position_ratio_k50'])} at k = 50)" for r in early)
                + ": a few runs are far off with ten epochs of data (likely Gauss–Newton started "
                "from the first fix with the prior draw's velocity, tens of m/s off, not yet at "
                "the global maximum of the likelihood) and recover as the batch grows.")
        inconsistent = [r for r in mle if not r["consistent"]]
        if inconsistent:
            text += (f" Its ANEES is outside the band at k = {int(mle[0]['k'])} in "
                     f"{len(inconsistent)} of {len(mle)} cases (" + ", ".join(
                         f"{_where(r)}: {r['anees']:.3g}" for r in inconsistent) + "; its "
                     "covariance is N⁻¹ at the solution, a large-sample approximation).")
        out.append(text)
    if rows:
        runs = sorted({int(r["runs"]) for r in rows})
        ses = {n: float(np.median([r["position_ratio_se"] for r in rows
                                   if int(r["runs"]) == n and r["verdict"] == ATTAINED]
                                  or [math.nan])) for n in runs}
        out.append("Run counts: " + ", ".join(
            f"{n} runs give a standard error of about {ses[n]:.3f} in RMSE/√CRLB (≈ 1/(2√N) "
            f"= {1 / (2 * math.sqrt(n)):.3f} for a 2-D Gaussian error)" for n in runs)
            + f"; a verdict allows {SE_FACTOR:g} standard errors, so 'attained' means within "
            + " / ".join(f"±{SE_FACTOR * ses[n]:.3f}" for n in runs) + " of 1.")
    return out
