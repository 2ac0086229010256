"""Table 1 and Sec. II's minimum range (table1.csv, else fig3.csv).

Each check grades one quantitative statement of the paper; :mod:`standoff.checks` registers
this module's :data:`CHECKS` (with :data:`WHY`, the reason of every row that is not
"reproduced").
"""
from __future__ import annotations

from typing import Any, Mapping

import numpy as np

from ..facts import (DESIRED_RANGE_M, PAPER_TABLE1, POLICY_TEXT, TABLE1_DECIMALS, TABLE1_QUANTITIES, paper_text)
from ..tables import (Table)
from .grading import (APPROXIMATELY, CALIBRATED, CALIBRATED_TABLE1_ROWS, Check, MissingDataError, NOT_REPRODUCED, REPRODUCED, Result, TABLE1_DEG, TABLE1_DEG_APPROX, TABLE1_M, TABLE1_REL_APPROX, _nonempty, _p, grade, worst)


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

def _table1_check(policy: str) -> Check:
    return Check(f"table1.{policy}",
                 f"Table 1, {POLICY_TEXT[policy]}: min γ / max γ [deg] / max r₁ / max r₂ [m]",
                 paper_text(PAPER_TABLE1[policy], TABLE1_DECIMALS), _TABLE1_TOL,
                 (("table1",), ("fig3",)), _check_table1(policy),
                 "standoff's min γ, max γ [deg], max r₁, max r₂ [m]")



#: Why a row is not "reproduced": one sentence each (the cause; numbers stay in the detail).
WHY: dict[str, str] = {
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

#: The checks of this artifact, in report order.
CHECKS: tuple[Check, ...] = (
    _table1_check("gvf"),
    _table1_check("gvf_rad"),
    _table1_check("rad"),
    Check("table1.min_range",
          f"Sec. II: in all cases the minimum range is the desired {_p(DESIRED_RANGE_M)} m",
          f"min r = {_p(DESIRED_RANGE_M)} m",
          f"within ±{TABLE1_M} m → reproduced, ±{100 * TABLE1_REL_APPROX:g} % → approximately",
          (("fig3",),), _check_min_range, "min range [m] per policy (μ_gvf, μ_gvf_rad, μ_rad)"),
)
