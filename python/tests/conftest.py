"""Shared fixtures: small synthetic tables for every artifact, written the way the C++ side
writes them (CSV with a header line + JSON sidecar with the parameters at the top level).

The "good" synthetic data satisfies every quantitative statement of the paper the report
checks (so every check must say "reproduced" on it); tests then break one table at a time.
Figs. 5-7 use the paper's closed forms (Eqs. 28-32) and Figs. 8-9 the actual static-target
Fisher recursion of Sec. V.A; the moving-target tables (Figs. 10, 11) and the trajectories
(Fig. 3) are smooth made-up curves shaped like the paper's description.
"""
from __future__ import annotations

import copy
import json
import math
import sys
from pathlib import Path

import numpy as np
import pytest

try:  # PYTHONPATH may point at build/python or python/; fall back to the source tree.
    import standoff  # noqa: F401
except ImportError:  # pragma: no cover - depends on how pytest is started
    sys.path.insert(0, str(Path(__file__).resolve().parents[1]))

from standoff.facts import PAPER_TABLE1, PHASE_RANGE_THRESHOLD, SEC4_CROSSINGS  # noqa: E402
from standoff.tables import TEXT_COLUMNS  # noqa: E402

def pytest_configure(config):
    config.addinivalue_line(
        "markers", "full_size: needs `standoff reproduce` at its default (full) sizes, about a "
        "minute of CPU; scripts/test.sh deselects it, scripts/test.sh --full (CI) runs it")


TEST_VERSION = "0.0.0-synthetic"
SIGMAS = (0.01, 1.0, 100.0)
POLICIES = ("gvf", "gvf_rad", "rad")


# -- closed forms (Eqs. 28-32) ------------------------------------------------------------------
def eta_hat_d(r_hat, gamma_hat, sigma_hat):
    s2 = sigma_hat ** 2
    q = 1.0 / (1.0 + np.asarray(r_hat)) ** 2
    sin2, cos2 = np.sin(gamma_hat) ** 2, np.cos(gamma_hat) ** 2
    return (s2 * (1 + sin2) * (1 + q) + cos2 * (s2 * s2 + q)) / (s2 + 1) ** 2


# -- static target (Sec. V.A): aircraft 1 on the circle, aircraft 2 at a rigid offset -----------
def static_information(r_hat, gamma_hat, sigma_theta_rad, sigma_r_m, steps, r_min=300.0,
                       speed=20.0, sample_time=1.0):
    a = 1.0 / sigma_r_m ** 2
    k = np.arange(1, steps + 1)
    theta1 = k * speed * sample_time / r_min
    J = np.zeros((steps, 2, 2))
    for theta, r in ((theta1, r_min), (theta1 + math.pi / 2 + gamma_hat, r_min * (1 + r_hat))):
        b = 1.0 / (r * sigma_theta_rad) ** 2
        c, s = np.cos(theta), np.sin(theta)
        J[:, 0, 0] += a * c * c + b * s * s
        J[:, 0, 1] += c * s * (a - b)
        J[:, 1, 1] += a * s * s + b * c * c
    J[:, 1, 0] = J[:, 0, 1]
    J = np.cumsum(J, axis=0)
    eta_star = (a + 1.0 / (r_min * sigma_theta_rad) ** 2) ** 2
    return k, J, np.linalg.det(J) / (k.astype(float) ** 2 * eta_star)


def _fig3():
    cols = {c: [] for c in "policy k t_s x1_m y1_m x2_m y2_m target_x_m target_y_m r1_m r2_m "
                            "gamma_rad".split()}
    t = np.arange(0, 451, dtype=float)
    w = 20.0 / 300.0
    # (min gamma, max gamma, max r1, max r2) as the paper's Table 1 (standoff.facts)
    for policy, (gmin, gmax, r1max, r2max) in PAPER_TABLE1.items():
        wave = np.clip(0.5 + 0.6 * np.sin(1.3 * w * t), 0.0, 1.0)  # attains 0 and 1 exactly
        gamma = np.deg2rad(gmin + (gmax - gmin) * wave)
        r1 = 300.0 + (r1max - 300.0) * np.clip(0.5 + 0.6 * np.sin(w * t + 1.0), 0, 1)
        r2 = 300.0 + (r2max - 300.0) * np.clip(0.5 + 0.6 * np.sin(w * t + 2.0), 0, 1)
        theta1 = w * t
        tx, ty = 10.0 * t, np.zeros_like(t)
        cols["policy"] += [policy] * len(t)
        cols["k"] += list(t)
        cols["t_s"] += list(t)
        cols["x1_m"] += list(tx + r1 * np.cos(theta1))
        cols["y1_m"] += list(ty + r1 * np.sin(theta1))
        cols["x2_m"] += list(tx + r2 * np.cos(theta1 + gamma))
        cols["y2_m"] += list(ty + r2 * np.sin(theta1 + gamma))
        cols["target_x_m"] += list(tx)
        cols["target_y_m"] += list(ty)
        cols["r1_m"] += list(r1)
        cols["r2_m"] += list(r2)
        cols["gamma_rad"] += list(gamma)
    return cols


def _table1():
    cols = {c: [] for c in "policy min_gamma_deg max_gamma_deg max_r1_m max_r2_m "
                           "paper_min_gamma_deg paper_max_gamma_deg paper_max_r1_m "
                           "paper_max_r2_m".split()}
    for policy, paper in PAPER_TABLE1.items():
        cols["policy"].append(policy)
        for name, ours, theirs in zip(("min_gamma_deg", "max_gamma_deg", "max_r1_m", "max_r2_m"),
                                      (paper[0] + 0.01, paper[1] - 0.02, paper[2] + 0.01,
                                       paper[3]), paper):
            cols[name].append(ours)
            cols["paper_" + name].append(theirs)
    return cols


def _sec4():
    """The paper's crossings and threshold (standoff.facts), each off by less than its
    rounding."""
    low, high = SEC4_CROSSINGS
    rows = [("crossing", 0.01, low - 0.02, low), ("crossing", 0.01, high + 0.02, high),
            ("crossing", 0.1, low + 0.01, low), ("crossing", 0.1, high - 0.01, high),
            ("phase_range_threshold", math.nan, PHASE_RANGE_THRESHOLD - 0.02,
             PHASE_RANGE_THRESHOLD)]
    return {"quantity": [r[0] for r in rows], "sigma_hat": [r[1] for r in rows],
            "value": [r[2] for r in rows], "paper_value": [r[3] for r in rows]}


def _fig5(n=41):
    cols = {"sigma_hat": [], "r_hat": [], "gamma_hat_rad": [], "eta_hat": []}
    r, g = np.meshgrid(np.linspace(0, 2, n), np.linspace(0, math.pi, n), indexing="ij")
    for s in SIGMAS:
        cols["sigma_hat"] += [s] * r.size
        cols["r_hat"] += list(r.ravel())
        cols["gamma_hat_rad"] += list(g.ravel())
        cols["eta_hat"] += list(eta_hat_d(r, g, s).ravel())
    return cols


def _fig6(n=121):
    cols = {"sigma_hat": [], "x": [], "J_r": [], "J_gamma": []}
    x = np.linspace(0, math.pi, n)
    for s in SIGMAS:
        cols["sigma_hat"] += [s] * n
        cols["x"] += list(x)
        cols["J_r"] += list(eta_hat_d(x, 0.0, s))
        cols["J_gamma"] += list(eta_hat_d(0.0, x, s))
    return cols


def _fig7(n=41):
    s = np.logspace(-2, 2, n)
    return {"sigma_hat": s, "J_r_min": s ** 2 / (s ** 2 + 1),
            "J_gamma_min": 4 * s ** 2 / (s ** 2 + 1) ** 2}


R_OFFSETS = (0.0, 0.25, 0.5, 1.0, 2.0)
G_OFFSETS = (0.0, math.pi / 8, math.pi / 4, 3 * math.pi / 8, math.pi / 2)


def _fig8(steps=300):
    cols = {c: [] for c in "sigma_hat sweep r_hat gamma_hat_rad k t_hat eta_hat".split()}
    sigma_theta = math.radians(1.0)
    for s in SIGMAS:
        sigma_r = 300.0 * sigma_theta / s
        for sweep, offsets in (("r_hat", R_OFFSETS), ("gamma_hat", G_OFFSETS)):
            for off in offsets:
                rh, gh = (off, 0.0) if sweep == "r_hat" else (0.0, off)
                k, _, eta = static_information(rh, gh, sigma_theta, sigma_r, steps)
                cols["sigma_hat"] += [s] * steps
                cols["sweep"] += [sweep] * steps
                cols["r_hat"] += [rh] * steps
                cols["gamma_hat_rad"] += [gh] * steps
                cols["k"] += list(k)
                cols["t_hat"] += list(k / 15.0)
                cols["eta_hat"] += list(eta)
    return cols


def _rho(J):
    return np.sqrt(np.linalg.eigvalsh(np.linalg.inv(J))[:, -1])


def _fig9(steps=60):
    cols = {c: [] for c in "sweep r_hat gamma_hat_rad k t_s t_hat rho_max_m".split()}
    for sweep, offsets in (("r_hat", R_OFFSETS), ("gamma_hat", G_OFFSETS)):
        for off in offsets:
            rh, gh = (off, 0.0) if sweep == "r_hat" else (0.0, off)
            k, J, _ = static_information(rh, gh, math.radians(1.0), 52.35, steps)
            cols["sweep"] += [sweep] * steps
            cols["r_hat"] += [rh] * steps
            cols["gamma_hat_rad"] += [gh] * steps
            cols["k"] += list(k)
            cols["t_s"] += list(k.astype(float))
            cols["t_hat"] += list(k / 15.0)
            cols["rho_max_m"] += list(_rho(J))
    return cols


def settling_time(r_hat, gamma_hat, steps=60):
    """(first time after which ρ_max ≤ 2 m for good [s] or nan, settled) of the Fig. 9 setup."""
    k, J, _ = static_information(r_hat, gamma_hat, math.radians(1.0), 52.35, steps)
    above = np.nonzero(_rho(J) > 2.0)[0]
    first = 0 if above.size == 0 else above[-1] + 1
    return (float(k[first]), True) if first < steps else (math.nan, False)


def _fig9_settling(n=6):
    """The two sweeps of Fig. 9b (7-24 s, inside the paper's 5-25 s) and the n × n grid beyond
    the paper (7-27 s: large r̂ and γ̂ together take longer)."""
    cols = {c: [] for c in "sweep r_hat gamma_hat_rad settling_time_s settled".split()}
    radii, phases = np.linspace(0, 2, n), np.linspace(0, math.pi / 2, n)
    configurations = ([("r_hat", rh, 0.0) for rh in radii]
                      + [("gamma_hat", 0.0, gh) for gh in phases]
                      + [("grid", rh, gh) for rh in radii for gh in phases])
    for sweep, rh, gh in configurations:
        time, settled = settling_time(rh, gh)
        cols["sweep"].append(sweep)
        cols["r_hat"].append(rh)
        cols["gamma_hat_rad"].append(gh)
        cols["settling_time_s"].append(time)
        cols["settled"].append(1.0 if settled else 0.0)
    return cols


def _fig10(steps=450):
    cols = {c: [] for c in "sigma_hat policy separation_deg k t_hat eta_hat rho_max_m".split()}
    k = np.arange(1, steps + 1, dtype=float)
    t = k / 15.0
    for s in SIGMAS:
        for policy in POLICIES:
            for sep in (0.0, 30.0, 60.0, 90.0):
                if policy == "gvf":
                    limit = 1.0 if s == 1.0 else 0.97 + 0.02 * sep / 90
                    start = 1.0 if s == 1.0 else 0.4 + 0.4 * sep / 90
                elif s == 0.01:
                    limit, start = 0.95 - 0.7 * sep / 90, 0.3
                elif s == 1.0:
                    limit = 1.0 - 0.5 * sep / 90
                    start = limit
                else:
                    limit, start = 0.96 + 0.035 * sep / 90, 0.5
                eta = limit - (limit - start) * np.exp(-t / 3.0) * (1 + 0.3 * np.sin(t))
                eta = np.minimum(eta, 1.0)
                cols["sigma_hat"] += [s] * steps
                cols["policy"] += [policy] * steps
                cols["separation_deg"] += [sep] * steps
                cols["k"] += list(k)
                cols["t_hat"] += list(t)
                cols["eta_hat"] += list(eta)
                cols["rho_max_m"] += list(30.0 / np.sqrt(k) / np.sqrt(eta))
    return cols


def _smoothstep(x):
    x = np.clip(x, 0.0, 1.0)
    return x * x * (3 - 2 * x)


def fig11_curves(sigma):
    x = np.log10(sigma)
    low = x <= 1.0
    curves = {
        ("gvf", 90.0): 0.975 + 0.02 * _smoothstep((x - 0.3) / 0.7),
        ("gvf", 0.0): 0.95 + 0.003 * np.sin(x),
        ("gvf_rad", 0.0): np.where(low, 0.952, 0.96),
        ("rad", 0.0): np.where(low, 0.948, 0.96),
        ("gvf_rad", 90.0): np.where(low, 0.25 + 0.747 * _smoothstep((x - 0.4) / 0.6), 0.997),
        ("rad", 90.0): np.where(low, 0.25 + 0.746 * _smoothstep((x - 0.4) / 0.6),
                                1 - 0.004 * 10 ** (-2 * (x - 1))),
    }
    return curves


def _fig11(n=41):
    sigma = np.logspace(-2, 2, n)
    cols = {"sigma_hat": [], "policy": [], "separation_deg": [], "eta_hat": []}
    for (policy, sep), eta in fig11_curves(sigma).items():
        cols["sigma_hat"] += list(sigma)
        cols["policy"] += [policy] * n
        cols["separation_deg"] += [sep] * n
        cols["eta_hat"] += list(eta)
    return cols


def _info_dominance(n=41):
    sigma = np.logspace(-2, 2, n)
    cols = {c: [] for c in (
        "scenario", "sigma_hat", "eta_hat_info", "eta_hat_best_gvf", "best_gvf_separation_deg",
        "eta_hat_best_gvf_rad", "best_gvf_rad_separation_deg", "gvf_feasible_separations",
        "gvf_rad_feasible_separations", "best_paper_policy", "eta_hat_best_paper", "info_margin",
        "info_settled_separation_deg", "info_min_range_m")}
    for scenario in ("table1", "fast_target", "crosswind"):
        gvf = 0.99 - 0.01 * np.log10(sigma) ** 2 / 4
        gvf_rad = 0.5 + 0.49 * _smoothstep((np.log10(sigma) + 0.5) / 2)
        info = np.maximum(gvf, gvf_rad) + 0.002
        best = np.maximum(gvf, gvf_rad)
        cols["scenario"] += [scenario] * n
        cols["sigma_hat"] += list(sigma)
        cols["eta_hat_info"] += list(info)
        cols["eta_hat_best_gvf"] += list(gvf)
        cols["best_gvf_separation_deg"] += [90.0] * n
        cols["eta_hat_best_gvf_rad"] += list(gvf_rad)
        cols["best_gvf_rad_separation_deg"] += [85.0] * n
        cols["gvf_feasible_separations"] += [37.0] * n
        cols["gvf_rad_feasible_separations"] += [37.0] * n
        cols["best_paper_policy"] += ["gvf" if g >= r else "gvf_rad" for g, r in zip(gvf, gvf_rad)]
        cols["eta_hat_best_paper"] += list(best)
        cols["info_margin"] += list(info - best)
        cols["info_settled_separation_deg"] += [90.0] * n
        cols["info_min_range_m"] += [299.4] * n
    return cols


def _info_sensors():
    rows = [("bearings_only", "bearings_only", 2, 0.0), ("range_only", "range_only", 2, math.inf),
            ("team3", "sigma_hat", 3, 0.1), ("team3", "sigma_hat", 3, 1.0),
            ("team3", "sigma_hat", 3, 10.0), ("team4", "sigma_hat", 4, 0.1),
            ("team4", "sigma_hat", 4, 1.0), ("team4", "sigma_hat", 4, 10.0)]
    return {"scenario": [r[0] for r in rows], "sensor": [r[1] for r in rows],
            "aircraft": [r[2] for r in rows], "sigma_hat": [r[3] for r in rows],
            "eta_hat_info": [0.99] * len(rows), "eta_hat_gvf": [0.98] * len(rows),
            "gvf_separation_deg": [90.0, 90.0, 120.0, 120.0, 120.0, 90.0, 90.0, 90.0],
            "info_settled_separation_deg": [90.0, 90.0] + [math.nan] * 6,
            "closed_form_separation_deg": [90.0, 90.0] + [math.nan] * 6,
            "info_settled_range_m": [300.0] * len(rows), "info_min_range_m": [299.4] * len(rows)}


def _info_ranges():
    return {"scenario": ["table1", "table1"], "sensor": ["sigma_hat", "sigma_hat"],
            "sigma_hat": [1.0, 1.0], "aircraft": [1.0, 2.0], "min_range_m": [299.4, 299.5],
            "min_range_minus_standoff_m": [-0.6, -0.5]}


_BUILDERS = {
    "fig3": _fig3, "table1": _table1, "sec4": _sec4, "fig5": _fig5, "fig6": _fig6,
    "fig7": _fig7, "fig8": _fig8, "fig9": _fig9, "fig9_settling": _fig9_settling,
    "fig10": _fig10, "fig11": _fig11, "info_dominance": _info_dominance,
    "info_sensors": _info_sensors, "info_ranges": _info_ranges,
}
_CACHE: dict[str, dict] = {}


def synthetic_data() -> dict[str, dict[str, np.ndarray]]:
    """A fresh (deep-copied) dict artifact -> {column: array} of good synthetic data."""
    if not _CACHE:
        for name, build in _BUILDERS.items():
            cols = build()
            _CACHE[name] = {c: np.asarray(v, dtype=str if c in TEXT_COLUMNS
                                          else float) for c, v in cols.items()}
    return copy.deepcopy(_CACHE)


def _format(value) -> str:
    if isinstance(value, (str, np.str_)):
        text = str(value)
        return f'"{text}"' if any(ch in text for ch in ',"\n') else text
    value = float(value)
    if math.isnan(value):
        return "nan"
    if math.isinf(value):
        return "inf" if value > 0 else "-inf"
    return repr(value)


def write_artifact(directory: Path, name: str, columns: dict, version: str = TEST_VERSION,
                   parameters: dict | None = None) -> None:
    directory = Path(directory)
    directory.mkdir(parents=True, exist_ok=True)
    names = list(columns)
    n = len(columns[names[0]])
    lines = [",".join(names)]
    for i in range(n):
        lines.append(",".join(_format(columns[c][i]) for c in names))
    (directory / f"{name}.csv").write_text("\n".join(lines) + "\n")
    record = dict(parameters or {"note": "synthetic test data"})
    record.update(artifact=name, standoff_version=version, columns=names, rows=n)
    (directory / f"{name}.json").write_text(json.dumps(record, indent=2) + "\n")


def write_all(directory: Path, data: dict, names=None, version: str = TEST_VERSION) -> Path:
    for name in names or data:
        write_artifact(directory, name, data[name], version=version)
    return Path(directory)


@pytest.fixture
def data():
    """Good synthetic data, a fresh copy per test (mutate freely)."""
    return synthetic_data()


@pytest.fixture
def artifact_dir(tmp_path, data):
    """A folder with every artifact's CSV + JSON."""
    return write_all(tmp_path / "out", data)


@pytest.fixture
def tables_of():
    """data dict -> {name: standoff.tables.Table} (what the checks take)."""
    from standoff.tables import Table

    def convert(data, names=None):
        return {n: Table(data[n], name=n) for n in (names or data)}
    return convert


@pytest.fixture(scope="session")
def rendered_dir(tmp_path_factory):
    """A folder with every artifact, rendered once by the command-line entry point
    (``standoff.render.main``) -- figures, report, checklist."""
    from standoff import render

    directory = write_all(tmp_path_factory.mktemp("rendered"), synthetic_data())
    assert render.main([str(directory)]) == 0
    return directory
