"""Reading the tables `standoff reproduce --out DIR` writes.

Every artifact is ``DIR/<name>.csv`` (a header line, one row per point, numbers in shortest
round-trip form, ``nan``/``inf``/``-inf`` allowed, RFC 4180 quoting for text) plus a JSON sidecar
``DIR/<name>.json`` with the parameters that produced it, ``standoff_version`` and ``columns``.

A table is read into a :class:`Table`: a ``dict`` of column name -> 1-D NumPy array (``float64``
for numbers, ``str`` for the text columns ``policy``, ``sweep`` and ``quantity``), carrying the
sidecar in ``.meta``.  The column of every artifact is documented in ``docs/tables.md``.

Only the standard library and NumPy are used.
"""
from __future__ import annotations

import csv
import json
import math
import os
from dataclasses import dataclass
from pathlib import Path
from typing import Any, Iterable, Mapping

import numpy as np

__all__ = [
    "ARTIFACTS",
    "ArtifactSpec",
    "FIGURE_ARTIFACTS",
    "MissingArtifactError",
    "SETTLING_GRID",
    "SETTLING_SWEEPS",
    "Table",
    "TableError",
    "TEXT_COLUMNS",
    "as_table",
    "load",
    "load_all",
    "missing_artifacts",
    "present_artifacts",
    "read_csv",
    "read_run_json",
    "read_sidecar",
    "settling_parts",
    "standoff_versions",
]

#: Columns that hold text; every other column is numeric.
TEXT_COLUMNS = frozenset({"policy", "sweep", "quantity", "estimator", "init", "scenario",
                          "sensor", "best_paper_policy"})


@dataclass(frozen=True)
class ArtifactSpec:
    """What one artifact's CSV must contain."""

    name: str
    columns: tuple[str, ...]
    title: str
    #: columns that tables written by older versions may lack (readers supply a default)
    optional: tuple[str, ...] = ()

    @property
    def text_columns(self) -> tuple[str, ...]:
        return tuple(c for c in self.columns if c in TEXT_COLUMNS)

    @property
    def required(self) -> tuple[str, ...]:
        return tuple(c for c in self.columns if c not in self.optional)


def _spec(name: str, columns: str, title: str, optional: str = "") -> tuple[str, ArtifactSpec]:
    return name, ArtifactSpec(name, tuple(columns.split()), title, tuple(optional.split()))


#: Every artifact the C++ side writes, in paper order.
ARTIFACTS: dict[str, ArtifactSpec] = dict(
    [
        _spec("fig3", "policy k t_s x1_m y1_m x2_m y2_m target_x_m target_y_m r1_m r2_m gamma_rad",
              "Fig. 3: trajectories of the three policies"),
        _spec("table1", "policy min_gamma_deg max_gamma_deg max_r1_m max_r2_m paper_min_gamma_deg "
              "paper_max_gamma_deg paper_max_r1_m paper_max_r2_m",
              "Table 1: deviations from the optimal configuration"),
        _spec("sec4", "quantity sigma_hat value paper_value",
              "Sec. IV: crossings of the cost projections and the phase-vs-range threshold"),
        _spec("fig5", "sigma_hat r_hat gamma_hat_rad eta_hat", "Fig. 5: surfaces of Eq. 28"),
        _spec("fig6", "sigma_hat x J_r J_gamma", "Fig. 6: projections of the cost (Eqs. 29, 30)"),
        _spec("fig7", "sigma_hat J_r_min J_gamma_min", "Fig. 7: minima of the projections"),
        _spec("fig8", "sigma_hat sweep r_hat gamma_hat_rad k t_hat eta_hat",
              "Fig. 8: static target, cost vs time (Eq. 33)"),
        _spec("fig9", "sweep r_hat gamma_hat_rad k t_s t_hat rho_max_m",
              "Fig. 9a: static target, error bound vs time"),
        _spec("fig9_settling", "sweep r_hat gamma_hat_rad settling_time_s settled",
              "Fig. 9b, c: static target, settling time to 2 m (sweeps and grid)",
              optional="sweep"),
        _spec("fig10", "sigma_hat policy separation_deg k t_hat eta_hat rho_max_m",
              "Fig. 10: moving target, cost vs time per policy"),
        _spec("fig11", "sigma_hat policy separation_deg eta_hat",
              "Fig. 11: moving target, final cost vs sigma_hat"),
        _spec("estimators", "policy sigma_hat estimator init runs k rmse_position_m "
              "rmse_position_se_m crlb_position_m position_ratio position_ratio_se "
              "rmse_velocity_mps crlb_velocity_mps velocity_ratio anees anees_lower_95 "
              "anees_upper_95 epochs_anees_outside_band runs_diverged_final runs_ever_diverged "
              "position_ratio_k10 position_ratio_k50 settled_k epochs_scored",
              "Beyond the paper: is the bound attained? EKF and batch MLE in Monte Carlo "
              "(Table 1 set-up)"),
        _spec("info_dominance", "scenario sigma_hat eta_hat_info eta_hat_best_gvf "
              "best_gvf_separation_deg eta_hat_best_gvf_rad best_gvf_rad_separation_deg "
              "gvf_feasible_separations gvf_rad_feasible_separations best_paper_policy "
              "eta_hat_best_paper info_margin info_settled_separation_deg info_min_range_m",
              "Beyond the paper: info against the best gvf / gvf_rad separation, per sigma_hat"),
        _spec("info_sensors", "scenario sensor aircraft sigma_hat eta_hat_info eta_hat_gvf "
              "gvf_separation_deg info_settled_separation_deg closed_form_separation_deg "
              "info_settled_range_m info_min_range_m",
              "Beyond the paper: info with pure sensors and teams of 3 and 4"),
        _spec("info_ranges", "scenario sensor sigma_hat aircraft min_range_m "
              "min_range_minus_standoff_m",
              "Beyond the paper: minimum range of every aircraft in every info run"),
    ]
)


#: Every figure :mod:`standoff.figures` draws -> the artifacts it draws (any one present is
#: enough), in report order.
FIGURE_ARTIFACTS: dict[str, tuple[str, ...]] = {
    "fig3": ("fig3",),
    "table1": ("table1", "fig3"),
    "fig5": ("fig5",),
    "fig6": ("fig6",),
    "fig7": ("fig7",),
    "fig8": ("fig8",),
    "fig9": ("fig9", "fig9_settling"),
    "fig10": ("fig10",),
    "fig11": ("fig11",),
    "info": ("info_dominance", "info_sensors"),
}


class TableError(ValueError):
    """A table file exists but cannot be used (malformed CSV, missing column, bad number)."""


class MissingArtifactError(FileNotFoundError):
    """The CSV of an artifact is not in the folder."""


class Table(dict):
    """A dict of column name -> 1-D ``np.ndarray``, all of the same length.

    ``name`` is the artifact name (or ``None``), ``meta`` the JSON sidecar (``{}`` if absent),
    ``path`` the CSV it came from (or ``None`` for a table built in memory).
    """

    def __init__(self, columns: Mapping[str, Any] | None = None, *, name: str | None = None,
                 meta: Mapping[str, Any] | None = None, path: Path | None = None):
        super().__init__()
        self.name = name
        self.meta: dict[str, Any] = dict(meta or {})
        self.path = path
        length = None
        for column, values in (columns or {}).items():
            array = _as_column(column, values)
            if length is not None and len(array) != length:
                raise TableError(f"{name or 'table'}: column '{column}' has {len(array)} rows, "
                                 f"the others have {length}")
            length = len(array)
            self[column] = array

    # -- shape -------------------------------------------------------------------------------
    @property
    def nrows(self) -> int:
        return len(next(iter(self.values()))) if self else 0

    # -- metadata ----------------------------------------------------------------------------
    @property
    def version(self) -> str | None:
        version = self.meta.get("standoff_version")
        return None if version is None else str(version)

    @property
    def parameters(self) -> dict[str, Any]:
        """The parameters that produced the table: the sidecar's ``parameters`` object if it
        has one, else every sidecar key but the bookkeeping ones."""
        if isinstance(self.meta.get("parameters"), Mapping):
            return dict(self.meta["parameters"])
        skip = {"artifact", "standoff_version", "columns", "rows"}
        return {k: v for k, v in self.meta.items() if k not in skip}

    # -- selection ---------------------------------------------------------------------------
    def mask(self, keep: np.ndarray) -> "Table":
        """The rows where the boolean array ``keep`` is true."""
        keep = np.asarray(keep, dtype=bool)
        out = Table(name=self.name, meta=self.meta, path=self.path)
        for column, values in self.items():
            out[column] = values[keep]
        return out

    def where(self, **conditions: Any) -> "Table":
        """Rows where every ``column=value`` holds (numbers compared with a relative tolerance
        of 1e-9, so ``sigma_hat=0.01`` matches whatever the writer printed for 0.01)."""
        keep = np.ones(self.nrows, dtype=bool)
        for column, value in conditions.items():
            keep &= match(self.column(column), value)
        return self.mask(keep)

    def column(self, name: str) -> np.ndarray:
        try:
            return self[name]
        except KeyError:
            raise TableError(f"{self.name or 'table'}: no column '{name}' "
                             f"(has: {', '.join(self) or 'none'})") from None

    def unique(self, name: str) -> np.ndarray:
        """Distinct values of a column: sorted for numbers (nan dropped), in order of first
        appearance for text."""
        values = self.column(name)
        if values.dtype.kind in "US":
            seen: dict[str, None] = {}
            for v in values:
                seen.setdefault(str(v), None)
            return np.array(list(seen), dtype=str)
        values = values[~np.isnan(values)]
        return np.unique(values)

    def sorted_by(self, name: str) -> "Table":
        order = np.argsort(self.column(name), kind="stable")
        out = Table(name=self.name, meta=self.meta, path=self.path)
        for column, values in self.items():
            out[column] = values[order]
        return out

    def __repr__(self) -> str:  # pragma: no cover - convenience
        return f"Table({self.name!r}, rows={self.nrows}, columns={list(self)})"


def match(values: np.ndarray, value: Any) -> np.ndarray:
    """Element-wise ``values == value`` (text), or closeness for numbers."""
    values = np.asarray(values)
    if values.dtype.kind in "US" or isinstance(value, str):
        return values.astype(str) == str(value)
    value = float(value)
    if math.isnan(value):
        return np.isnan(values)
    return np.isclose(values, value, rtol=1e-9, atol=1e-12) | (values == value)


def _as_column(column: str, values: Any) -> np.ndarray:
    array = np.asarray(values)
    if array.ndim != 1:
        array = array.reshape(-1)
    if column in TEXT_COLUMNS or array.dtype.kind in "USO":
        if array.dtype.kind == "O" and column not in TEXT_COLUMNS:
            try:
                return array.astype(float)
            except (TypeError, ValueError):
                pass
        return array.astype(str)
    return array.astype(float)


def _parse_number(text: str) -> float:
    text = text.strip()
    if text == "":
        return math.nan
    return float(text)  # accepts nan, inf, -inf, Infinity, NaN


def read_run_json(directory: str | os.PathLike, files: Iterable[str], kind: str) -> dict:
    """``DIR/run.json`` of an output folder of ``standoff <kind>`` that must hold ``files``;
    :class:`FileNotFoundError` naming what is missing otherwise."""
    directory = Path(directory)
    missing = [n for n in files if not (directory / n).is_file()]
    if missing:
        raise FileNotFoundError(f"{directory}: not a {kind} folder (missing "
                                f"{', '.join(missing)})")
    return json.loads((directory / "run.json").read_text(encoding="utf-8"))


def read_csv(path: str | os.PathLike, *, name: str | None = None,
             required: Iterable[str] = ()) -> Table:
    """Read one CSV file into a :class:`Table` (without its sidecar).

    Text columns are ``policy``, ``sweep`` and ``quantity``; any other column must hold numbers
    (``nan``, ``inf``, ``-inf`` and empty fields allowed) unless it is not ``required`` and not
    parseable, in which case it is kept as text.  Raises :class:`TableError` naming the file,
    line and column of the first problem.
    """
    path = Path(path)
    shown = path.name
    try:
        with path.open(newline="", encoding="utf-8") as stream:
            rows = list(csv.reader(stream))
    except FileNotFoundError:
        raise MissingArtifactError(f"{path}: no such file") from None
    except (OSError, UnicodeDecodeError, csv.Error) as error:
        raise TableError(f"{shown}: cannot be read: {error}") from None
    if not rows:
        raise TableError(f"{shown}: empty file (no header line)")
    header = [h.strip() for h in rows[0]]
    if len(set(header)) != len(header):
        raise TableError(f"{shown}: duplicate column names in the header")
    body = [r for r in rows[1:] if r != []]
    for line, row in enumerate(body, start=2):
        if len(row) != len(header):
            raise TableError(f"{shown} line {line}: {len(row)} fields, the header has "
                             f"{len(header)}")
    required = set(required)
    missing = [c for c in required if c not in header]
    if missing:
        raise TableError(f"{shown}: missing column(s) {', '.join(sorted(missing))} "
                         f"(has: {', '.join(header)})")
    columns: dict[str, np.ndarray] = {}
    for index, column in enumerate(header):
        raw = [row[index] for row in body]
        if column in TEXT_COLUMNS:
            columns[column] = np.array(raw, dtype=str) if raw else np.array([], dtype=str)
            continue
        numbers = np.empty(len(raw), dtype=float)
        for line, text in enumerate(raw, start=2):
            try:
                numbers[line - 2] = _parse_number(text)
            except ValueError:
                if column in required:
                    raise TableError(f"{shown} line {line}, column {column}: {text!r} is not a "
                                     f"number") from None
                numbers = None
                break
        columns[column] = numbers if numbers is not None else np.array(raw, dtype=str)
    return Table(columns, name=name, path=path)


def read_sidecar(path: str | os.PathLike) -> dict[str, Any]:
    """The JSON sidecar as a dict; ``{}`` if there is none. Raises :class:`TableError` when the
    file exists but is not a JSON object."""
    path = Path(path)
    try:
        text = path.read_text(encoding="utf-8")
    except FileNotFoundError:
        return {}
    except OSError as error:
        raise TableError(f"{path.name}: cannot be read: {error}") from None
    try:
        record = json.loads(text)
    except json.JSONDecodeError as error:
        raise TableError(f"{path.name}: not valid JSON: {error}") from None
    if not isinstance(record, dict):
        raise TableError(f"{path.name}: expected a JSON object")
    return record


def load(directory: str | os.PathLike, name: str) -> Table:
    """Read ``DIR/<name>.csv`` and its sidecar, checking the artifact's required columns
    (``ArtifactSpec.optional`` ones, e.g. fig9_settling's ``sweep``, may be absent).

    Raises :class:`MissingArtifactError` if the CSV is absent, :class:`TableError` if it is
    malformed, and ``KeyError`` for an unknown artifact name.
    """
    if name not in ARTIFACTS:
        raise KeyError(f"unknown artifact '{name}' (known: {', '.join(ARTIFACTS)})")
    directory = Path(directory)
    csv_path = directory / f"{name}.csv"
    if not csv_path.is_file():
        raise MissingArtifactError(f"{csv_path}: no such file")
    table = read_csv(csv_path, name=name, required=ARTIFACTS[name].required)
    table.meta = read_sidecar(directory / f"{name}.json")
    sidecar_columns = table.meta.get("columns")
    if isinstance(sidecar_columns, list) and list(sidecar_columns) != list(table):
        table.meta.setdefault("_warnings", []).append(
            f"{name}.json lists columns {sidecar_columns}, the CSV has {list(table)}")
    return table


def present_artifacts(directory: str | os.PathLike) -> list[str]:
    """Known artifacts whose CSV is in the folder, in paper order."""
    directory = Path(directory)
    return [name for name in ARTIFACTS if (directory / f"{name}.csv").is_file()]


def missing_artifacts(directory: str | os.PathLike) -> list[str]:
    directory = Path(directory)
    return [name for name in ARTIFACTS if not (directory / f"{name}.csv").is_file()]


def load_all(directory: str | os.PathLike, names: Iterable[str] | None = None,
             errors: dict[str, str] | None = None) -> dict[str, Table]:
    """Every present artifact (or those of ``names`` that are present) as name -> Table.

    Malformed tables raise :class:`TableError`, unless an ``errors`` dict is given: then the
    message is stored there under the artifact's name and the table is skipped.
    """
    wanted = list(ARTIFACTS) if names is None else list(names)
    out: dict[str, Table] = {}
    for name in wanted:
        try:
            out[name] = load(directory, name)
        except MissingArtifactError:
            continue
        except TableError as error:
            if errors is None:
                raise
            errors[name] = str(error)
    return out


def as_table(source: Any, name: str) -> Table:
    """Resolve a figure function's data argument to the Table of artifact ``name``.

    ``source`` may be a folder (str or path; the CSV is read), a :class:`Table`, a mapping of
    column name -> array (the table itself), or a mapping of artifact name -> table.
    """
    if isinstance(source, (str, os.PathLike)):
        return load(source, name)
    if isinstance(source, Mapping):
        if name in source and isinstance(source[name], Mapping):
            inner = source[name]
            if isinstance(inner, Table):
                return inner
            return Table(inner, name=name)
        if isinstance(source, Table):
            return source
        if any(k in ARTIFACTS for k in source) and not any(k in TEXT_COLUMNS for k in source):
            raise MissingArtifactError(f"no '{name}' table among {', '.join(source)}")
        return Table(source, name=name)
    raise TypeError(f"expected a folder or a mapping of columns for '{name}', got "
                    f"{type(source).__name__}")


def standoff_versions(tables: Mapping[str, Table]) -> dict[str, list[str]]:
    """version -> the artifacts that report it (``"unknown"`` for tables without a sidecar
    version)."""
    versions: dict[str, list[str]] = {}
    for name, table in tables.items():
        versions.setdefault(table.version or "unknown", []).append(name)
    return versions


#: The values of fig9_settling's ``sweep`` column: the paper's two 1-D sweeps (Fig. 9b) and the
#: full r̂ × γ̂ grid (beyond the paper).
SETTLING_SWEEPS = ("r_hat", "gamma_hat")
SETTLING_GRID = "grid"


def settling_parts(table: Table) -> tuple[Table, Table, Table, bool]:
    """Split fig9_settling into (r̂ sweep, γ̂ sweep, grid, derived).

    The sweeps are the rows with ``sweep`` = ``r_hat`` (γ̂ = 0) and ``gamma_hat`` (r̂ = 0), the
    grid those with ``grid``.  A table without a ``sweep`` column (written before it existed)
    is all grid; then, as when the sweep rows are absent, the sweeps are read off the grid's
    γ̂ = 0 and r̂ = 0 lines and ``derived`` is True."""
    if "sweep" in table:
        r_rows = table.where(sweep=SETTLING_SWEEPS[0]).sorted_by("r_hat")
        g_rows = table.where(sweep=SETTLING_SWEEPS[1]).sorted_by("gamma_hat_rad")
        grid = table.where(sweep=SETTLING_GRID)
    else:
        r_rows = g_rows = table.mask(np.zeros(table.nrows, dtype=bool))
        grid = table
    if r_rows.nrows or g_rows.nrows or grid.nrows == 0:
        return r_rows, g_rows, grid, False
    return (grid.where(gamma_hat_rad=0.0).sorted_by("r_hat"),
            grid.where(r_hat=0.0).sorted_by("gamma_hat_rad"), grid, True)
