"""The plot of one Monte Carlo study: what ``standoff montecarlo --plot`` and
``standoff plot DIR`` (on a montecarlo folder) draw.

One figure, four panels (three for a static target), all against time:

(a) position RMSE over the runs against √trace of the bound's position block (√CRLB), with the
    RMSE's ±2 Monte Carlo standard errors shaded (log y: errors fall by decades);
(b) the same for the velocity (constant-velocity model only), in m/s;
(c) the efficiency RMSE/√CRLB (1 = the bound is attained) for position and velocity, with the
    final value and its standard error printed;
(d) ANEES, the mean NEES per state dimension (1 = consistent), with its χ² 95 % band for the
    number of runs (log y when it spans more than a decade), and the runs diverged on a second
    axis when there are any.

Everything is read from ``montecarlo.csv`` and ``run.json`` (docs/estimation.md), so a folder
renders without the compiled library::

    from standoff import montecarlo_plot
    fig = montecarlo_plot.plot_montecarlo_directory("out/mc")
    montecarlo_plot.save_montecarlo_plot("out/mc")          # montecarlo.png + montecarlo.svg
"""
from __future__ import annotations

import math
import os
from pathlib import Path
from typing import Any, Mapping, Sequence

import numpy as np
from matplotlib.figure import Figure
from matplotlib.ticker import FuncFormatter, LogLocator

from .figures import OKABE_ITO, _new_figure, _styled, save_figure
from .tables import read_csv, read_run_json

__all__ = ["MONTECARLO_PLOT_NAME", "is_montecarlo_directory", "plot_montecarlo",
           "plot_montecarlo_directory", "save_montecarlo_plot"]

#: The file stem the plot is saved under (montecarlo.png, montecarlo.svg).
MONTECARLO_PLOT_NAME = "montecarlo"
_FILES = ("run.json", "montecarlo.csv")
_REQUIRED = ("k", "t_s", "rmse_position_m", "crlb_position_m", "rmse_velocity_mps",
             "crlb_velocity_mps", "anees", "anees_lower_95", "anees_upper_95", "runs_diverged")
_ESTIMATE = OKABE_ITO["blue"]
_BOUND = OKABE_ITO["black"]
_VELOCITY = OKABE_ITO["vermillion"]
_DIVERGED = OKABE_ITO["purple"]


def is_montecarlo_directory(directory: str | os.PathLike) -> bool:
    """True when ``directory`` holds the outputs of ``standoff montecarlo`` (complete: run.json
    is written last)."""
    directory = Path(directory)
    return all((directory / name).is_file() for name in _FILES)


def _log_axis(ax) -> None:
    ax.set_yscale("log")
    ax.yaxis.set_major_locator(LogLocator(subs=(1.0, 2.0, 5.0)))
    ax.yaxis.set_major_formatter(FuncFormatter(lambda v, _pos: f"{v:g}"))
    ax.yaxis.set_minor_formatter(FuncFormatter(lambda _v, _pos: ""))


def _positive(values: np.ndarray) -> np.ndarray:
    values = np.asarray(values, dtype=float)
    return np.where(np.isfinite(values) & (values > 0), values, np.nan)


def _error_panel(ax, t, rmse, se, bound, unit: str, what: str, colour: str) -> None:
    ax.plot(t, _positive(bound), color=_BOUND, lw=1.3, ls="--", label=r"$\sqrt{\mathrm{CRLB}}$")
    ax.plot(t, _positive(rmse), color=colour, lw=1.3, label="RMSE over the runs")
    if se is not None and np.any(np.isfinite(se)):
        low = _positive(rmse - 2.0 * se)
        high = _positive(rmse + 2.0 * se)
        ax.fill_between(t, np.where(np.isfinite(low), low, _positive(rmse)), high, color=colour,
                        alpha=0.2, lw=0, label="RMSE ± 2 s.e. (Monte Carlo)")
    if np.any(np.isfinite(_positive(rmse))) or np.any(np.isfinite(_positive(bound))):
        _log_axis(ax)
    ax.set_ylabel(f"{what} error [{unit}]")
    ax.legend(loc="upper right", fontsize=7)


@_styled
def plot_montecarlo(columns: Mapping[str, Any], *, title: str | None = None,
                    runs: int | None = None) -> Figure:
    """The Monte Carlo plot from the columns of montecarlo.csv (a dict of arrays)."""
    c = {k: np.asarray(v, dtype=float) for k, v in columns.items()}
    missing = [name for name in _REQUIRED if name not in c]
    if missing:
        raise ValueError(f"montecarlo columns: missing {', '.join(missing)} (not the columns of "
                         "montecarlo.csv)")
    t = c["t_s"]
    velocity = bool(np.any(np.isfinite(c["crlb_velocity_mps"])))
    fig = _new_figure(7.2, 6.4 if velocity else 5.0)
    grid = fig.add_gridspec(2, 2)
    ax_position = fig.add_subplot(grid[0, 0])
    ax_velocity = fig.add_subplot(grid[0, 1], sharex=ax_position) if velocity else None
    ax_ratio = fig.add_subplot(grid[1, 0] if velocity else grid[0, 1], sharex=ax_position)
    ax_anees = fig.add_subplot(grid[1, 1] if velocity else grid[1, :], sharex=ax_position)

    # (a), (b) errors against the bound
    _error_panel(ax_position, t, c["rmse_position_m"], c.get("rmse_position_se_m"),
                 c["crlb_position_m"], "m", "position", _ESTIMATE)
    ax_position.set_title("(a) position: RMSE against the bound")
    if ax_velocity is not None:
        _error_panel(ax_velocity, t, c["rmse_velocity_mps"], c.get("rmse_velocity_se_mps"),
                     c["crlb_velocity_mps"], "m/s", "velocity", _VELOCITY)
        ax_velocity.set_title("(b) velocity: RMSE against the bound")

    # (c) efficiency
    with np.errstate(divide="ignore", invalid="ignore"):
        ratio_position = c["rmse_position_m"] / c["crlb_position_m"]
        ratio_velocity = c["rmse_velocity_mps"] / c["crlb_velocity_mps"]
    ax_ratio.axhline(1.0, color=_BOUND, ls="--", lw=0.9, label="bound attained")
    ax_ratio.plot(t, _positive(ratio_position), color=_ESTIMATE, lw=1.3, label="position")
    if velocity:
        ax_ratio.plot(t, _positive(ratio_velocity), color=_VELOCITY, lw=1.1, ls="-.",
                      label="velocity")
    finite = _positive(ratio_position)
    finite = finite[np.isfinite(finite)]
    if finite.size and (finite.max() / max(finite.min(), 1e-300) > 10.0 or finite.max() > 10.0):
        _log_axis(ax_ratio)
    last = len(t) - 1
    text = None
    if last >= 0 and np.isfinite(ratio_position[last]):
        text = f"k = {int(c['k'][last])}: position {ratio_position[last]:.3f}"
        se = c.get("rmse_position_se_m")
        if se is not None and np.isfinite(se[last]):
            text += f" ± {se[last] / c['crlb_position_m'][last]:.3f}"
        if velocity and np.isfinite(ratio_velocity[last]):
            text += f", velocity {ratio_velocity[last]:.3f}"
    ax_ratio.set_ylabel(r"RMSE / $\sqrt{\mathrm{CRLB}}$")
    ax_ratio.set_xlabel("t [s]")
    ax_ratio.set_title("(c) efficiency (1 = bound attained)" if velocity else
                       "(b) efficiency (1 = bound attained)")
    ax_ratio.legend(loc="best", fontsize=7, title=text, title_fontsize=7)

    # (d) ANEES with its band
    anees = _positive(c["anees"])
    lower, upper = c["anees_lower_95"], c["anees_upper_95"]
    ax_anees.fill_between(t, lower, upper, color="#bbbbbb", alpha=0.5, lw=0,
                          label=r"$\chi^2$ 95 % band" + (f" ({runs} runs)" if runs else ""))
    ax_anees.axhline(1.0, color=_BOUND, ls="--", lw=0.8)
    ax_anees.plot(t, anees, color=_ESTIMATE, lw=1.2, label="ANEES")
    values = anees[np.isfinite(anees)]
    if values.size and (values.max() > 10.0 or values.min() < 0.1):
        _log_axis(ax_anees)
    inside = (c["anees"] >= lower) & (c["anees"] <= upper)
    ax_anees.set_ylabel("ANEES (NEES / state dim.)")
    ax_anees.set_xlabel("t [s]")
    ax_anees.set_title("(d) consistency: ANEES" if velocity else "(c) consistency: ANEES")
    handles, labels = ax_anees.get_legend_handles_labels()
    diverged = c["runs_diverged"]
    if np.nanmax(diverged, initial=0.0) > 0:
        twin = ax_anees.twinx()
        twin.plot(t, diverged, color=_DIVERGED, lw=1.0, ls=":", label="runs diverged")
        twin.set_ylabel("runs diverged", color=_DIVERGED)
        twin.tick_params(axis="y", colors=_DIVERGED)
        twin.grid(False)
        twin.set_ylim(bottom=0)
        more_handles, more_labels = twin.get_legend_handles_labels()
        handles, labels = handles + more_handles, labels + more_labels
    ax_anees.legend(handles, labels, loc="best", fontsize=7, title_fontsize=7,
                    title=f"inside the band at {int(inside.sum())} of {len(t)} epochs")
    for ax in (ax_position, ax_velocity):
        if ax is not None and velocity:
            ax.tick_params(labelbottom=False)
    if not velocity:
        ax_position.set_xlabel("t [s]")
    if title:
        fig.suptitle(title, x=0.01, ha="left", fontsize=9.5)
    return fig


def _title(run: Mapping[str, Any], directory: Path) -> str:
    estimator = run.get("estimator", {})
    name = estimator.get("name", "?")
    init = str(estimator.get("init_used", estimator.get("init", "?"))).split(" ")[0]
    source = Path(str(run.get("scenario_file") or directory.name)).name
    policy = run.get("scenario", {}).get("policy", {}).get("name", "?")
    sigma_hat = run.get("sigma_hat")
    sigma_text = (f", σ̂ = {sigma_hat:.3g}" if isinstance(sigma_hat, (int, float)) and
                  math.isfinite(sigma_hat) else "")
    return (f"{source}: {name.upper()} ({init} init) against the bound\npolicy {policy}"
            f"{sigma_text}, {run.get('runs', '?')} runs, seed {run.get('seed', '?')}")


def plot_montecarlo_directory(directory: str | os.PathLike) -> Figure:
    """The Monte Carlo plot of a folder written by ``standoff montecarlo``."""
    directory = Path(directory)
    run = read_run_json(directory, _FILES, "montecarlo")
    columns = read_csv(directory / "montecarlo.csv", required=_REQUIRED)
    runs = run.get("runs")
    return plot_montecarlo(columns, title=_title(run, directory),
                           runs=int(runs) if isinstance(runs, int) else None)


def save_montecarlo_plot(directory: str | os.PathLike,
                         formats: Sequence[str] = ("png", "svg")) -> list[Path]:
    """Draw the plot of a montecarlo folder and write DIR/montecarlo.png and .svg."""
    fig = plot_montecarlo_directory(directory)
    return save_figure(fig, directory, MONTECARLO_PLOT_NAME, formats=formats)
