"""The grading machinery of the checklist: verdicts, standoff's tolerances, the rules that turn
an error into a verdict, the data-access helpers every check uses, and :func:`run_checks`.
"""
from __future__ import annotations

import math
from dataclasses import dataclass, field
from typing import Any, Callable, Mapping, NamedTuple, Sequence

import numpy as np

from ..facts import (FIG10_ORBITS, FIG10_THREE_ORBITS_T_HAT, FIG11_RAD90_CEILING, FIG11_SIGMA_SPLIT, FIG9_SETTLING_WINDOW_S)
from ..tables import Table

__all__ = [
    "REPRODUCED", "APPROXIMATELY", "NOT_REPRODUCED", "NOT_COMPUTED", "NO_DATA", "CALIBRATED",
    "HOLDS", "FALLS_SHORT", "VERDICTS", "CALIBRATED_TABLE1_ROWS", "ETA_TOL", "ETA_TOL_APPROX",
    "INEQ_FRACTION", "INEQ_MARGIN", "TIE", "TABLE1_DEG", "TABLE1_M", "TABLE1_DEG_APPROX",
    "TABLE1_REL_APPROX", "CROSSING_TOL", "CROSSING_REL_APPROX", "THRESHOLD_REL", "THRESHOLD_FACTOR_APPROX", "SETTLING_WINDOW_S",
    "SETTLING_SLACK_S", "SETTLING_WINDOW_APPROX_S", "FRACTION_APPROX_M", "ETA_EXCESS_TOL", "ETA_EXCESS_NOTE", "FLAT_TOL",
    "FLAT_TOL_APPROX", "CLOSED_FORM_TOL", "CLOSED_FORM_TOL_APPROX", "FIG8_BELOW_ONE_UP_TO", "FIG8_BELOW_ONE_CLEAR", "FIG8_LARGE_SIGMA",
    "RAD90_CEILING_APPROX", "SIX_PI", "MissingDataError", "NoData", "worst", "grade",
    "grade_inequality", "log_crossing", "Result", "Check", "Outcome", "run_checks",
    "summary", "summary_text",
]

REPRODUCED = "reproduced"
APPROXIMATELY = "approximately"
NOT_REPRODUCED = "not reproduced"
NOT_COMPUTED = "not computed (artifact missing)"
NO_DATA = "not computed (data missing)"
#: A row whose numbers were used to fit a parameter (Table 1's μ_gvf row fixed k_p): agreement
#: there is by construction, not a reproduction.
CALIBRATED = "calibrated"
#: The verdicts of statements beyond the paper (the info policy's bar): it holds, or it falls
#: short (by how much is in the detail).
HOLDS = "holds"
FALLS_SHORT = "falls short"
VERDICTS = (REPRODUCED, CALIBRATED, APPROXIMATELY, NOT_REPRODUCED, NO_DATA, NOT_COMPUTED)
_RANK = {REPRODUCED: 0, CALIBRATED: 0, APPROXIMATELY: 1, NOT_REPRODUCED: 2}
#: Table 1 rows used for a calibration: the phase gain k_p was fitted to μ_gvf's min/max γ.
CALIBRATED_TABLE1_ROWS = ("gvf",)


# -- tolerances (standoff's; the paper's numbers are in standoff.facts) ------------------------
ETA_TOL = 0.05          # "≈ v" on the η̂ axis: reproduced
ETA_TOL_APPROX = 0.10   # ... approximately
INEQ_FRACTION = 0.8     # inequality: approximately if it holds at this fraction of points ...
INEQ_MARGIN = 0.01      # ... and is violated by at most this much elsewhere
TIE = 1e-6              # "best" allows ties this close
TABLE1_DEG = 0.05       # Table 1 printed to 0.1 deg / 0.1 m: half a unit of the last digit
TABLE1_M = 0.05
TABLE1_DEG_APPROX = 1.0
TABLE1_REL_APPROX = 0.01
CROSSING_TOL = 0.05     # "1.1", "1.8": half a unit of the last digit
CROSSING_REL_APPROX = 0.10
THRESHOLD_REL = 0.05    # "σ̂ ≤ 2" read off Fig. 7's log axis
THRESHOLD_FACTOR_APPROX = 1.25
SETTLING_WINDOW_S = FIG9_SETTLING_WINDOW_S  # the paper's (standoff.facts), named here as before
SETTLING_SLACK_S = 1.0  # one sample period (T_s = 1 s): settling is counted in whole epochs
SETTLING_WINDOW_APPROX_S = (4.0, 30.0)
FRACTION_APPROX_M = 2.0  # Fig. 9a "fractions of a metre": approximately below this
ETA_EXCESS_TOL = 0.005  # "η̂ < 1" (closed loop): an excess this small does not count
ETA_EXCESS_NOTE = 0.01  # an excess up to this is explained (dip inside r_min) in the detail
FLAT_TOL = 0.01         # "no effect" on the η̂ axis
FLAT_TOL_APPROX = 0.05
CLOSED_FORM_TOL = 1e-6
CLOSED_FORM_TOL_APPROX = 1e-3
FIG8_BELOW_ONE_UP_TO = 1.0   # Fig. 8 "stays below 1" read for σ̂ ≤ this ...
FIG8_BELOW_ONE_CLEAR = 0.99  # ... reproduced if the peak is below this, approximately below 1
FIG8_LARGE_SIGMA = 10.0      # "except for large σ̂": σ̂ ≥ this
RAD90_CEILING_APPROX = FIG11_RAD90_CEILING + ETA_TOL
SIX_PI = FIG10_THREE_ORBITS_T_HAT  # t̂ of three orbits (standoff.facts)

_SIX_PI_TEXT = f"{2 * FIG10_ORBITS}π"
_ORBITS_TEXT = {1: "one", 2: "two", 3: "three", 4: "four", 5: "five"}.get(FIG10_ORBITS,
                                                                         str(FIG10_ORBITS))
_SPLIT = FIG11_SIGMA_SPLIT

class MissingDataError(LookupError):
    """A present table lacks the rows a check needs: the check's verdict is "not computed (data
    missing)".  Raise it only for absent rows or values; anything malformed must raise something
    else (and then propagates out of :func:`run_checks`)."""


#: The earlier name of :class:`MissingDataError`.
NoData = MissingDataError


def worst(*verdicts: str) -> str:
    return max(verdicts, key=lambda v: _RANK.get(v, 3))


def grade(error: float, reproduced: float, approximately: float) -> str:
    """Verdict for a non-negative error against two bounds (inclusive, with float slack)."""
    if error is None or not np.isfinite(error):
        return NOT_REPRODUCED
    if error <= reproduced * (1 + 1e-9) + 1e-12:
        return REPRODUCED
    if error <= approximately * (1 + 1e-9) + 1e-12:
        return APPROXIMATELY
    return NOT_REPRODUCED


def grade_inequality(violations: np.ndarray) -> str:
    """``violations``: per point, by how much the inequality fails (≤ 0 where it holds)."""
    v = np.asarray(violations, dtype=float)
    if v.size == 0:
        raise MissingDataError("no points to test")
    v = np.where(np.isnan(v), np.inf, v)
    holds = v <= 1e-12
    if holds.all():
        return REPRODUCED
    if holds.mean() >= INEQ_FRACTION and v.max() <= INEQ_MARGIN:
        return APPROXIMATELY
    return NOT_REPRODUCED


def log_crossing(s: np.ndarray, f: np.ndarray, g: np.ndarray) -> float | None:
    """First σ̂ where f - g changes sign, interpolated in log σ̂ (``None`` if it never does)."""
    s, f, g = (np.asarray(a, dtype=float) for a in (s, f, g))
    keep = np.isfinite(s) & np.isfinite(f) & np.isfinite(g) & (s > 0)
    s, d = s[keep], (f - g)[keep]
    for i in range(len(d) - 1):
        if d[i] == 0:
            return float(s[i])
        if (d[i] < 0) != (d[i + 1] < 0) and d[i + 1] != 0:
            ls = np.log10(s[i]) - d[i] * (np.log10(s[i + 1]) - np.log10(s[i])) / (d[i + 1] - d[i])
            return float(10 ** ls)
    return None


def _g(x: float) -> str:
    return "nan" if x is None or not np.isfinite(x) else f"{x:.4g}"


def _p(x: float) -> str:
    """A paper value in prose (``2``, ``0.95``, ``100``)."""
    return f"{x:g}"


def _sigma_text(s: float) -> str:
    return f"σ̂={s:g}"


def _angle_text(value: float) -> str:
    """An angle in rad as plain text, as a multiple of π when it is one (π/8, 3π/8, π)."""
    if abs(value) < 1e-12:
        return "0"
    for d in (1, 2, 3, 4, 6, 8, 12, 16):
        n = value / math.pi * d
        if abs(n - round(n)) < 1e-6:
            n = int(round(n))
            top = ("-" if n < 0 else "") + ("π" if abs(n) == 1 else f"{abs(n)}π")
            return top if d == 1 else f"{top}/{d}"
    return f"{value:.3g} rad"


# -- data access --------------------------------------------------------------------------------
def _rows(table: Table, **conditions) -> Table:
    rows = table.where(**conditions)
    if rows.nrows == 0:
        shown = ", ".join(f"{k}={v}" for k, v in conditions.items())
        raise MissingDataError(f"{table.name}.csv has no rows with {shown}")
    return rows


def _sigma(table: Table, target: float) -> float:
    """The σ̂ value of the table closest to ``target`` (within 1 % in log), else
    MissingDataError."""
    values = table.unique("sigma_hat")
    values = values[values > 0]
    if values.size:
        best = values[np.argmin(np.abs(np.log10(values) - math.log10(target)))]
        if abs(math.log10(best) - math.log10(target)) < 0.005:
            return float(best)
    raise MissingDataError(f"{table.name}.csv has no σ̂ = {target:g}")


def _nonempty(table: Table) -> Table:
    if table.nrows == 0:
        raise MissingDataError(f"{table.name}.csv has no rows")
    return table


def _final(rows: Table, value: str = "eta_hat", order: str = "k") -> float:
    return float(rows[value][np.nanargmax(rows[order])])


def _excess_note(values: Any) -> str:
    """For the closed-loop η̂ of fig10/fig11: a note when η̂ exceeds 1 (explained up to
    1 + ETA_EXCESS_NOTE by the aircraft's dip inside r_min), else ""."""
    v = np.asarray(values, dtype=float)
    v = v[np.isfinite(v)]
    if v.size == 0 or v.max() <= 1.0 + 1e-12:
        return ""
    peak = float(v.max())
    if peak <= 1.0 + ETA_EXCESS_NOTE + 1e-12:
        return f"η̂ up to {peak:.4f} > 1: the aircraft dip inside r_min; see docs/tables.md"
    return (f"η̂ up to {peak:.4f} > 1, more than the aircraft's dip inside r_min explains "
            f"(≤ {1 + ETA_EXCESS_NOTE:g}); see docs/tables.md")


def _with_note(detail: str, values: Any) -> str:
    note = _excess_note(values)
    return f"{detail}; {note}" if note and detail else note or detail


def _upper_violation(values: np.ndarray) -> np.ndarray:
    """By how much "η̂ < 1" fails per point: an excess ≤ ETA_EXCESS_TOL does not count (the
    closed loop dips inside r_min), a larger one counts in full."""
    excess = np.asarray(values, dtype=float) - 1.0
    return np.where(excess <= ETA_EXCESS_TOL + 1e-12, 0.0, excess)



# -- checks -------------------------------------------------------------------------------------
class Result(NamedTuple):
    """What a check function returns."""

    standoff: str                  # standoff's number(s), as text for the checklist
    verdict: str
    detail: str
    headline: tuple[float, ...]    # the unrounded numbers behind the verdict (Check.headline)


@dataclass(frozen=True)
class Check:
    """One quantitative statement of the paper.

    ``needs`` lists alternatives: the check runs when every artifact of at least one
    alternative is present (e.g. ``(("table1",), ("fig3",))``).  ``headline`` names the numbers
    of ``Result.headline``; ``why`` the one sentence shown when the verdict is neither
    "reproduced" nor "holds" nor "not computed" (set at registration from the module's WHY)."""

    id: str
    statement: str
    paper: str
    tolerance: str
    needs: tuple[tuple[str, ...], ...]
    function: Callable[[Mapping[str, Table]], Result]
    headline: str = ""
    why: str = ""


@dataclass
class Outcome:
    id: str
    statement: str
    paper: str
    standoff: str
    verdict: str
    detail: str
    tolerance: str
    artifacts: list[str] = field(default_factory=list)
    #: the unrounded numbers behind the verdict (empty when not computed)
    headline: tuple[float, ...] = ()
    #: one sentence: why the row is not "reproduced" (WHY; "" when it is, or not computed)
    why: str = ""


def _numbers(*values: Any) -> tuple[float, ...]:
    out: list[float] = []
    for value in values:
        if np.ndim(value):
            out += [float(v) for v in np.asarray(value, dtype=float).ravel()]
        else:
            out.append(float(value))
    return tuple(out)



_ETA_TOL_TEXT = (f"|η̂ − v| ≤ {ETA_TOL} → reproduced, ≤ {ETA_TOL_APPROX} → approximately")
_INEQ_TEXT = (f"holds at every point → reproduced; at ≥ {100 * INEQ_FRACTION:.0f} % of points "
              f"and violated by ≤ {INEQ_MARGIN} elsewhere → approximately")
_EXCESS_TEXT = (f"η̂ above 1 by ≤ {ETA_EXCESS_TOL:g} counts as < 1 (the paper's bound holds for "
                "r ≥ r_min; the closed loop dips slightly inside r_min, see docs/tables.md); a "
                "larger excess counts in full")


def run_checks(tables: Mapping[str, Table], checks: Sequence[Check]) -> list[Outcome]:
    """Evaluate every check on the loaded tables (name -> Table).

    A check whose tables are absent is ``not computed (artifact missing)``; one that raises
    :class:`MissingDataError` is ``not computed (data missing)``.  Any other exception is not
    caught: it propagates, with a note naming the check."""
    outcomes = []
    for check in checks:
        available = [alt for alt in check.needs if all(name in tables for name in alt)]
        base = dict(id=check.id, statement=check.statement, paper=check.paper,
                    tolerance=check.tolerance)
        if not available:
            wanted = " or ".join("+".join(f"{n}.csv" for n in alt) for alt in check.needs)
            outcomes.append(Outcome(**base, standoff="—", verdict=NOT_COMPUTED,
                                    detail=f"needs {wanted}"))
            continue
        used = sorted({n for alt in available for n in alt})
        try:
            value, verdict, detail, headline = check.function(tables)
        except MissingDataError as missing:
            value, verdict, detail, headline = "—", NO_DATA, str(missing), ()
        except Exception as error:
            if hasattr(error, "add_note"):  # Python >= 3.11; the error propagates either way
                error.add_note(f"while evaluating check '{check.id}' on "
                               f"{', '.join(n + '.csv' for n in used)}")
            raise
        why = check.why if verdict not in (REPRODUCED, HOLDS, NO_DATA) else ""
        outcomes.append(Outcome(**base, standoff=value, verdict=verdict, detail=detail,
                                artifacts=used, headline=tuple(float(v) for v in headline),
                                why=why))
    return outcomes


def summary(outcomes: Sequence[Outcome]) -> dict[str, int]:
    """verdict -> count, every verdict present (zeros included)."""
    counts = {v: 0 for v in VERDICTS}
    for o in outcomes:
        counts[o.verdict] = counts.get(o.verdict, 0) + 1
    return counts


def summary_text(counts: Mapping[str, int]) -> str:
    total = sum(counts.values())
    return f"{total} statements: " + ", ".join(f"{n} {v}" for v, n in counts.items() if n)


