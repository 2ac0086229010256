"""The paper's printed facts: the numbers it prints, the thresholds its statements quote, the
parameters of its figures and its captions.

They are read from ``paper_facts.json`` beside this module -- the only copy in the project (the
C++ test ``tests/simulation/table1_test.cpp`` reads the same file).  This module names them for
the checks (:mod:`standoff.checks`), the figures and the report; it imports nothing but the
standard library.  The tolerances that turn a difference from these facts into a verdict are
standoff's, not the paper's, and live in :mod:`standoff.checks`.
"""
from __future__ import annotations

import json
import math
from pathlib import Path
from typing import Any, Mapping

__all__ = [
    "CAPTIONS", "DESIRED_RANGE_M", "FACTS", "FACTS_FILE", "FIG10_ORBITS",
    "FIG10_RANGE_ONLY_BEST_SEPARATION_DEG", "FIG10_SIGMA_HAT", "FIG10_THREE_ORBITS_T_HAT",
    "FIG11_BEST_SEPARATION_DEG", "FIG11_FINAL_TIME_S", "FIG11_GAMMA0_VALUE", "FIG11_GVF90_LOWER",
    "FIG11_GVF_FLOOR", "FIG11_RAD90_CEILING", "FIG11_SIGMA_SPLIT", "FIG5_PHASE_FLAT_SIGMA",
    "FIG5_RANGE_FLAT_SIGMA", "FIG9_RANGE_OFFSET_COST_M", "FIG9_RHO_THRESHOLD_M",
    "FIG9_SETTLING_WINDOW_S", "FIG9_SIGMA_HAT", "FactsError", "PAPER_TABLE1", "PAPER_TITLE",
    "PHASE_RANGE_THRESHOLD", "POLICY_TEXT", "SEC4_CROSSINGS", "SEC4_CROSSINGS_SIGMA_HAT",
    "SEC4_DECIMALS", "TABLE1_DECIMALS", "TABLE1_QUANTITIES", "load_facts", "paper_text",
]

#: The data file (installed with the package, beside this module).
FACTS_FILE = Path(__file__).with_name("paper_facts.json")


class FactsError(RuntimeError):
    """``paper_facts.json`` is missing, not valid JSON, or lacks an entry."""


def load_facts(path: str | Path = FACTS_FILE) -> dict[str, Any]:
    """The facts file as a dict; :class:`FactsError` naming the file if it cannot be used."""
    path = Path(path)
    try:
        text = path.read_text(encoding="utf-8")
    except OSError as error:
        raise FactsError(f"{path}: cannot be read ({error}); the package is incomplete") from None
    try:
        record = json.loads(text)
    except json.JSONDecodeError as error:
        raise FactsError(f"{path}: not valid JSON: {error}") from None
    if not isinstance(record, dict):
        raise FactsError(f"{path}: expected a JSON object at the top level")
    return record


#: The whole facts file (read once, at import).
FACTS: dict[str, Any] = load_facts()


def _get(*keys: str) -> Any:
    node: Any = FACTS
    for depth, key in enumerate(keys):
        if not isinstance(node, Mapping) or key not in node:
            raise FactsError(f"{FACTS_FILE}: no entry {'.'.join(keys[:depth + 1])}")
        node = node[key]
    return node


def _number(*keys: str) -> float:
    value = _get(*keys)
    if isinstance(value, bool) or not isinstance(value, (int, float)):
        raise FactsError(f"{FACTS_FILE}: {'.'.join(keys)} must be a number, not {value!r}")
    return float(value)


def _numbers(*keys: str, count: int | None = None) -> tuple[float, ...]:
    values = _get(*keys)
    if not isinstance(values, list) or (count is not None and len(values) != count) or \
            not all(isinstance(v, (int, float)) and not isinstance(v, bool) for v in values):
        shape = f"a list of {count} numbers" if count is not None else "a list of numbers"
        raise FactsError(f"{FACTS_FILE}: {'.'.join(keys)} must be {shape}, not {values!r}")
    return tuple(float(v) for v in values)


PAPER_TITLE: str = _get("paper", "title")

# -- Table 1 (Sec. II) --------------------------------------------------------------------------
#: Decimals Table 1 is printed with.
TABLE1_DECIMALS = int(_number("table1", "decimals"))
#: (column, mathtext label, unit, kind, plain-text label) of Table 1, in the paper's order.
TABLE1_QUANTITIES: tuple[tuple[str, str, str, str, str], ...] = tuple(
    (c["key"], c["mathtext"], c["unit"], c["unit"], c["label"]) for c in _get("table1", "columns"))
#: policy -> (min γ deg, max γ deg, max r1 m, max r2 m), as printed.
PAPER_TABLE1: dict[str, tuple[float, ...]] = {
    policy: tuple(_number("table1", "rows", policy, q[0]) for q in TABLE1_QUANTITIES)
    for policy in _get("table1", "rows")}
#: The paper's names of the policies, as plain text.
POLICY_TEXT = {"gvf": "μ_gvf", "gvf_rad": "μ_gvf-rad", "rad": "μ_rad"}

#: Sec. II: "in all cases the minimum range is the desired" standoff distance [m].
DESIRED_RANGE_M = _number("sec2", "desired_range_m")

# -- Sec. IV and Figs. 5-7 ----------------------------------------------------------------------
#: σ̂ of the Sec. IV crossing statements, and where Ĵ_γ and Ĵ_r cross (printed to 1 decimal).
SEC4_CROSSINGS_SIGMA_HAT = _numbers("sec4", "crossings", "sigma_hat")
SEC4_CROSSINGS = _numbers("sec4", "crossings", "x")
SEC4_DECIMALS = int(_number("sec4", "crossings", "decimals"))
#: Fig. 7 / Sec. IV: phase is the more robust below this σ̂.
PHASE_RANGE_THRESHOLD = _number("sec4", "phase_range_threshold_sigma_hat")
#: Fig. 5: phase has no effect on η̂_D at this σ̂, range none at the other.
FIG5_PHASE_FLAT_SIGMA = _number("fig5", "phase_flat_sigma_hat")
FIG5_RANGE_FLAT_SIGMA = _number("fig5", "range_flat_sigma_hat")

# -- Fig. 9 (Sec. V.A) --------------------------------------------------------------------------
FIG9_SIGMA_HAT = _number("fig9", "sigma_hat")
FIG9_RHO_THRESHOLD_M = _number("fig9", "rho_max_threshold_m")
FIG9_SETTLING_WINDOW_S = _numbers("fig9", "settling_window_s", count=2)
#: "fractions of a metre": the ρ_max a range offset costs stays below this [m].
FIG9_RANGE_OFFSET_COST_M = _number("fig9", "range_offset_cost_m")

# -- Figs. 10, 11 (Sec. V.B) --------------------------------------------------------------------
#: σ̂ of Fig. 10's panels a), b), c).
FIG10_SIGMA_HAT = _numbers("fig10", "sigma_hat", count=3)
FIG10_ORBITS = int(_number("fig10", "orbits"))
#: t̂ after FIG10_ORBITS orbits (2π per orbit): 6π.
FIG10_THREE_ORBITS_T_HAT = 2 * math.pi * FIG10_ORBITS
FIG10_RANGE_ONLY_BEST_SEPARATION_DEG = _number("fig10", "range_only_best_separation_deg")
FIG11_FINAL_TIME_S = _number("fig11", "final_time_s")
FIG11_SIGMA_SPLIT = _number("fig11", "sigma_hat_split")
FIG11_BEST_SEPARATION_DEG = _number("fig11", "best_separation_deg")
FIG11_GVF90_LOWER = _number("fig11", "gvf90_lower")
FIG11_GAMMA0_VALUE = _number("fig11", "gamma0_value")
FIG11_RAD90_CEILING = _number("fig11", "rad90_ceiling")
FIG11_GVF_FLOOR = _number("fig11", "gvf_floor")

# -- captions -----------------------------------------------------------------------------------
#: figure -> (title, the paper's caption, what to look for), in report order.
CAPTIONS: dict[str, tuple[str, str, str]] = {
    name: (entry["title"], entry["caption"], entry["look_for"])
    for name, entry in _get("figures").items()}
#: Beyond the paper (not one of its figures, so not in paper_facts.json): μ_info's comparison.
CAPTIONS["info"] = (
    "μ_info against the paper's policies",
    "Beyond the paper: η̂_450 against σ̂ of the information-seeking policy μ_info and of the best "
    "μ_gvf and μ_gvf_rad over γ_des ∈ {0°, 5°, …, 180°} (picked per σ̂), on a) the Table 1 "
    "scenario, b) a fast target (15 m/s) and c) a 10 m/s crosswind; d) the margin info − best.",
    "The info curve on or above both others in a)–c), and its margin above 0 in d); where it "
    "dips below 0, info falls short (the report's μ_info section says by how much).")


def paper_text(values: tuple[float, ...] | list[float], decimals: int,
               separator: str = " / ") -> str:
    """Numbers as the paper prints them (fixed decimals): ``(1, 2.25), 1`` -> ``1.0 / 2.2``."""
    return separator.join(f"{v:.{decimals}f}" for v in values)
