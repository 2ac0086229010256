"""standoff: sensitivity of cooperative target geolocalization to orbit coordination.

The compiled library (``standoff._core``, re-exported here) simulates teams of aircraft and
computes Cramer-Rao / Fisher-information bounds of the target estimate. Units: metres, seconds,
radians (degrees only where a name ends in ``_deg``). A typical session::

    import standoff
    scenario = standoff.load_scenario("examples/fig3_gvf.toml")   # or Scenario.from_dict({...})
    trajectory = standoff.simulate(scenario)                       # NumPy views, no copies
    history = standoff.scenario_information(scenario, trajectory)  # eta_hat, rho_max_m, ...
    standoff.eta_hat_d(r_hat, gamma_hat, sigma_hat)                # Eq. 28, vectorised

Closed forms of Sec. III-IV: ``eta_d``, ``eta_d_star``, ``eta_hat_d``, ``j_r``, ``j_gamma``,
``j_r_min``, ``j_gamma_min``, ``j_crossings``, ``phase_versus_range_threshold``. Information:
``fisher_information``, ``InformationBasis`` (fast sweeps over sigma_hat), ``evaluate_criteria``,
``information_history``. Paper artifacts as tables: ``compute_artifact(name)``,
``artifact_catalog()``. Estimators against the bound: ``monte_carlo(scenario, runs=, seed=,
estimator='ekf'|'ukf'|'mle', init='measurements'|'prior', threads=)`` returns the columns of
``standoff montecarlo``'s montecarlo.csv as NumPy arrays (docs/estimation.md). Map files of a
simulate folder at a site: ``export(run_dir, "geojson"|"kml"|"czml", out=)`` (docs/maps.md). Bad
input raises ``ValueError`` with the CLI's message.

The pure-Python part renders the tables of ``standoff reproduce --out DIR`` into figures and a
report::

    python3 -m standoff.render DIR [--only fig5,fig6]

Submodules (imported on demand, so ``import standoff`` stays light):

* :mod:`standoff.facts`   -- the paper's printed numbers, thresholds and captions (read from
  ``paper_facts.json``, their only copy);
* :mod:`standoff.tables`  -- CSV + JSON sidecar reading into dicts of NumPy arrays;
* :mod:`standoff.checks`  -- the checklist of the paper's statements: verdicts (NumPy only;
  a package, one module per artifact);
* :mod:`standoff.figures` -- one matplotlib figure per paper artifact, ``save_figure``;
* :mod:`standoff.document` -- a document as plain data, written as HTML or Markdown;
* :mod:`standoff.report`  -- ``report.html``/``.md`` and ``checklist.csv`` (one document, no
  matplotlib);
* :mod:`standoff.render`  -- the command-line entry point.

Imports go one way: facts, tables <- checks <- figures, report <- render; document <- report.

When the compiled module ``standoff._core`` (pybind11) is present, its names are re-exported
here; without it the package imports fine and :data:`HAVE_CORE` is ``False``.
"""
from __future__ import annotations

__all__ = ["HAVE_CORE", "CORE_IMPORT_ERROR"]

try:
    from ._core import *  # noqa: F401,F403  (re-export the compiled API when it is built)
    from . import _core as _core_module
except ImportError as _error:  # not built, or built for another interpreter
    HAVE_CORE = False
    #: Why ``standoff._core`` could not be imported (``None`` when it was).
    CORE_IMPORT_ERROR: str | None = str(_error)
else:
    HAVE_CORE = True
    CORE_IMPORT_ERROR = None
    __all__ += [name for name in getattr(_core_module, "__all__", dir(_core_module))
                if not name.startswith("_")]
    if hasattr(_core_module, "__version__"):
        __version__ = _core_module.__version__


def sweep(spec, threads: int = 1):
    """Run a sweep (``docs/sweeps.md``) in memory and return its results table.

    ``spec`` is a spec file's path, the TOML text of a spec, or a dict with the same keys
    (``{"base": {...scenario...} or "file.toml", "axis": [{"key": ..., "values": [...]}], ...}``;
    relative base files are read from the current folder). Every case is validated first; an
    invalid case is a row with ``status`` "invalid" and its ``error``. Returns a pandas
    ``DataFrame`` when pandas is installed, else a dict of column name -> NumPy array (numbers,
    nan where a metric does not apply) or NumPy array of str (text). The columns are ``case,
    status, <axis keys>, <metrics>, error, seconds``, as ``standoff sweep`` writes to
    results.csv; the results do not depend on ``threads``.
    """
    if not HAVE_CORE:
        raise ImportError(f"standoff._core is not built: {CORE_IMPORT_ERROR}")
    import numpy as np

    columns = _core_module._sweep_table(spec if not hasattr(spec, "__fspath__") else str(spec),
                                        threads)
    columns = {name: (value if isinstance(value, np.ndarray) else np.asarray(value, dtype=str))
               for name, value in columns.items()}
    try:
        import pandas
    except ImportError:
        return columns
    return pandas.DataFrame(columns)


__all__ += ["sweep"]


def recommend(scenario, *, horizon_s=None, criterion: str = "rho_max", target_m=None,
              vary=(), vary_points: int = 3, aggregate: str = "worst", tolerance: float = 0.02,
              policies=(), separations_deg=(), standoff_factors=(), threads: int = 1,
              min_measured_fraction: float = 0.95, max_mean_power_w=None):
    """``standoff recommend`` in memory: which policy, gamma_des and standoff to fly.

    ``scenario`` is a scenario file's path or a dict of its sections (two aircraft; its
    ``policy.minimum_standoff_m``, or else ``policy.standoff_m``, is the minimum standoff). The
    keyword arguments are the CLI's options: ``horizon_s`` (s), ``criterion`` ("rho_max",
    "eta_hat" or "time_to_m" with ``target_m`` in metres), ``vary`` (a list of "KEY=LOW:HIGH"),
    ``vary_points``, ``aggregate`` ("worst" or "mean"), ``tolerance`` (a fraction, 0.02 = 2 %),
    ``policies``, ``separations_deg`` (deg), ``standoff_factors`` (multiples >= 1 of the
    minimum), ``threads``, ``min_measured_fraction`` (every aircraft must have the target in
    view at this fraction of the epochs or more, default 0.95), ``max_mean_power_w`` (W: no
    aircraft may draw more on average; needs ``[[aircraft]] power``, docs/flight-cost.md).
    Returns a dict: ``table`` (the columns of recommendation.csv, ranked,
    NumPy arrays; a pandas DataFrame when pandas is installed), ``answer``, ``binding`` and
    ``flatness`` (the sentences the CLI prints), ``tradeoff`` (the information-energy trade-off
    the CLI prints with power models, else ""), ``record`` (recommendation.json's content) and
    ``recommended_scenario`` (the dict of recommended.toml, for ``Scenario.from_dict``; None when
    nothing is admissible). Bad input raises ``ValueError`` with the CLI's message.
    """
    if not HAVE_CORE:
        raise ImportError(f"standoff._core is not built: {CORE_IMPORT_ERROR}")
    import numpy as np

    if isinstance(vary, str):
        vary = [vary]
    result = _core_module._recommend(
        scenario if isinstance(scenario, dict) else str(scenario), horizon_s, criterion,
        target_m, list(vary), vary_points, aggregate, tolerance, list(policies),
        [float(v) for v in separations_deg], [float(v) for v in standoff_factors], threads,
        float(min_measured_fraction),
        None if max_mean_power_w is None else float(max_mean_power_w))
    columns = {name: (value if isinstance(value, np.ndarray) else np.asarray(value, dtype=str))
               for name, value in result["table"].items()}
    try:
        import pandas
        result["table"] = pandas.DataFrame(columns)
    except ImportError:
        result["table"] = columns
    return result


__all__ += ["recommend"]


def export(run_dir, format: str = "geojson", out=None, *, ellipse_every_s: float = 60.0,
           start_utc: str = "2000-01-01T00:00:00Z") -> str:
    """``standoff export``: a folder of ``standoff simulate`` as a file for map tools.

    ``format`` is "geojson" (RFC 7946), "kml" (KML 2.2, Google Earth) or "czml" (Cesium); the run
    needs a site (its scenario's ``[site]``). Returns the file's text; with ``out`` (a path) it
    is also written there atomically, byte for byte what the CLI writes. ``ellipse_every_s``:
    seconds of run time between the drawn 1-sigma and 95 % ellipses (and the last epoch; 0: the
    last only); ``start_utc``: the UTC time of t = 0 for KML's and CZML's times. What the file
    holds: docs/maps.md. Bad input (no site, an unknown format) raises ``ValueError`` with the
    CLI's message.
    """
    if not HAVE_CORE:
        raise ImportError(f"standoff._core is not built: {CORE_IMPORT_ERROR}")
    return _core_module._export_map(str(run_dir), format,
                                    None if out is None else str(out), float(ellipse_every_s),
                                    start_utc)


__all__ += ["export"]
