"""The checklist of the paper's quantitative statements: for each, standoff's number and a
verdict computed from the tables.  One module per artifact holds its checks and the reason of
every deviation (``sec4``, ``fig5``, ..., ``table1``; ``info`` and ``estimators`` go beyond the
paper); :mod:`standoff.checks.grading` holds the verdicts, tolerances and grading rules, and
this module registers the artifacts' checks in report order (:data:`CHECKS`).  NumPy only (no matplotlib): :mod:`standoff.report` writes
the results into files, :mod:`standoff.figures` tints Table 1 with them.

Verdicts: ``reproduced``, ``calibrated`` (a row a parameter was fitted to: Table 1's μ_gvf row
fixed k_p), ``approximately``, ``not reproduced``; every row that is not ``reproduced`` carries
a one-sentence ``why`` (:data:`WHY`, gathered from the artifacts' modules), shown in the
report.  A check whose tables are absent
says ``not computed (artifact missing)``, one whose tables lack the rows it needs (it raises
:class:`MissingDataError`) says ``not computed (data missing)``.  Any other exception inside a
check is a defect -- of the tables or of the check -- and propagates out of :func:`run_checks`
(with a note naming the check).

The paper's numbers come from :mod:`standoff.facts`; the tolerances (in
:mod:`standoff.checks.grading`) are standoff's.  Each
check documents its tolerance (``Check.tolerance``); the general rules are

* numbers the paper prints (Table 1, the Sec. IV crossings): reproduced within the paper's
  rounding (half a unit of its last digit), approximately within a stated looser bound;
* "≈ v" or "= v" on the unit η̂ axis, read off the paper's plots: reproduced if |η̂ − v| ≤ 0.05,
  approximately if ≤ 0.10 (:data:`ETA_TOL`, :data:`ETA_TOL_APPROX`);
* inequalities (η̂ > 0.99, 0.95 < η̂ < 1, "best"): reproduced if they hold at every point,
  approximately if they hold at ≥ 80 % of the points and are violated by ≤ 0.01 elsewhere
  (:data:`INEQ_FRACTION`, :data:`INEQ_MARGIN`); "best" allows ties within 1e-6;
* η̂ slightly above 1 in the closed-loop (moving-target) runs is physics, not a defect: the
  turn-limited loop dips inside r_min, and closer measurements carry more information than the
  ideal's at r_min.  The paper's "η̂ < 1" is the bound for r ≥ r_min, so an upper bound η̂ < 1
  is not counted as violated by an excess ≤ 0.005 (:data:`ETA_EXCESS_TOL`), and any excess up
  to 0.01 (:data:`ETA_EXCESS_NOTE`) is explained in the check's detail (see docs/tables.md).

Every outcome also carries ``headline``: the unrounded numbers its verdict was computed from
(named by ``Check.headline``), which ``python/tests/test_verdicts.py`` pins on the real tables.
"""
from __future__ import annotations

from dataclasses import replace

from . import fig5, fig7, fig8, fig9, fig10, fig11, sec4, table1
from .grading import *  # noqa: F401,F403
from .grading import _g  # noqa: F401  (used by standoff.report)
from .info import (INFO_CHECKS, INFO_SCENARIOS, INFO_STANDOFF_TOLERANCE_M,  # noqa: F401
                   INFO_VERDICTS, INFO_WHY, info_dominance_rows, run_info_checks)
from .table1 import CALIBRATED_TABLE1_ROWS, _TABLE1_TOL, table1_comparison  # noqa: F401
from .fig7 import _check_fig7_closed_form  # noqa: F401
from . import grading as _grading

#: The paper's artifacts whose statements the checklist grades, in report order: one module
#: each, exporting CHECKS and WHY.  A new artifact's checks are one module and one entry here.
ARTIFACT_CHECKS = (sec4, fig5, fig7, fig8, fig9, fig10, fig11, table1)



def collect(modules) -> tuple[Check, ...]:
    """The checks of ``modules`` (each with ``CHECKS`` and ``WHY``), in order, each carrying
    its WHY sentence; an id registered twice is an error."""
    out: list[Check] = []
    for module in modules:
        out += [replace(check, why=module.WHY.get(check.id, "")) for check in module.CHECKS]
    ids = [c.id for c in out]
    twice = sorted({i for i in ids if ids.count(i) > 1})
    if twice:
        raise ValueError(f"check ids registered twice: {', '.join(twice)}")
    return tuple(out)


#: Why a row is not "reproduced", by check id (every artifact's WHY).
WHY: dict[str, str] = {key: text for module in ARTIFACT_CHECKS for key, text in module.WHY.items()}

#: Every check of the paper's statements, in report order, each with its WHY sentence.
CHECKS: tuple[Check, ...] = collect(ARTIFACT_CHECKS)


def run_checks(tables, checks=CHECKS):
    """Evaluate ``checks`` (default: every paper statement, :data:`CHECKS`) on the loaded tables
    (name -> Table); see :func:`standoff.checks.grading.run_checks`."""
    return _grading.run_checks(tables, checks)


__all__ = [
    "APPROXIMATELY", "ARTIFACT_CHECKS", "CHECKS", "Check", "MissingDataError", "NOT_COMPUTED",
    "NO_DATA", "CALIBRATED", "NOT_REPRODUCED", "NoData", "Outcome", "REPRODUCED", "Result",
    "VERDICTS", "WHY", "collect", "grade", "grade_inequality", "log_crossing", "run_checks", "summary",
    "summary_text", "table1_comparison", "worst",
]
