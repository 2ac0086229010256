"""The error-budget plot: what ``standoff budget --plot`` and ``standoff plot DIR`` (on a budget
folder) draw.

One horizontal bar per row of ``budget.csv`` (noise only, each error source alone, all
together): the final position bound's ρ_max (1σ semi-major axis) as the bar, CEP50 and CEP95 as
markers on it, and the ratio to the noise-only bound printed at the bar's end, on a log axis
when the rows span more than a decade. Everything is read from ``budget.csv`` and ``run.json``
(docs/error-budget.md)::

    from standoff import budget_plot
    budget_plot.save_budget_plot("out/budget")          # budget.png + budget.svg
"""
from __future__ import annotations

import math
import os
from pathlib import Path
from typing import Sequence

import numpy as np
from matplotlib.figure import Figure
from matplotlib.ticker import FuncFormatter

from .figures import OKABE_ITO, _new_figure, _styled, save_figure
from .tables import read_csv, read_run_json

__all__ = ["BUDGET_PLOT_NAME", "is_budget_directory", "plot_budget", "plot_budget_directory",
           "save_budget_plot"]

#: The file stem the plot is saved under (budget.png, budget.svg).
BUDGET_PLOT_NAME = "budget"
_FILES = ("run.json", "budget.csv")
_REQUIRED = ("rho_max_m", "sqrt_trace_m", "cep50_m", "cep95_m", "rho_max_ratio")


def is_budget_directory(directory: str | os.PathLike) -> bool:
    """True when ``directory`` holds the outputs of ``standoff budget`` (run.json is written
    last)."""
    directory = Path(directory)
    return all((directory / name).is_file() for name in _FILES)


@_styled
def plot_budget(columns, *, title: str = "") -> Figure:
    """The bar chart of one budget table (a mapping of column name to values)."""
    labels = [str(text) for text in columns["description"]]
    rho = np.asarray(columns["rho_max_m"], dtype=float)
    cep50 = np.asarray(columns["cep50_m"], dtype=float)
    cep95 = np.asarray(columns["cep95_m"], dtype=float)
    ratio = np.asarray(columns["rho_max_ratio"], dtype=float)
    rows = len(labels)
    fig = _new_figure(7.0, 1.5 + 0.42 * rows)
    ax = fig.add_subplot(1, 1, 1)
    y = np.arange(rows)[::-1]
    colours = [OKABE_ITO["sky"]] + [OKABE_ITO["orange"]] * max(rows - 2, 0)
    if rows > 1:
        colours.append(OKABE_ITO["vermillion"])
    ax.barh(y, rho, color=colours[:rows], height=0.6,
            label=r"$\rho_{max}$ (1$\sigma$ semi-major axis)")
    ax.plot(cep50, y, "|", color=OKABE_ITO["black"], markersize=12, markeredgewidth=2,
            label="CEP50")
    ax.plot(cep95, y, "|", color=OKABE_ITO["purple"], markersize=12, markeredgewidth=2,
            label="CEP95")
    finite = np.concatenate([rho, cep95])
    finite = finite[np.isfinite(finite) & (finite > 0)]
    if finite.size and finite.max() / finite.min() > 30.0:
        # Rows decades apart (a huge navigation error beside a fine sensor): a log axis, with
        # plain numbers on it.
        ax.set_xscale("log")
        ax.xaxis.set_major_formatter(FuncFormatter(lambda v, _pos: f"{v:g}"))
    for row, (value, factor) in enumerate(zip(rho, ratio)):
        if math.isfinite(value) and math.isfinite(factor):
            ax.annotate(f"{factor:.2f}×", (max(value, cep95[row]), y[row]), xytext=(6, 0),
                        textcoords="offset points", va="center", fontsize=8)
    ax.set_yticks(y, labels)
    ax.set_xlabel("final position bound (m)")
    ax.margins(x=0.15)
    ax.legend(loc="upper center", bbox_to_anchor=(0.5, -0.16 - 0.25 / max(rows, 1)), ncol=3,
              fontsize=8, frameon=False)
    if title:
        ax.set_title(title, fontsize=9)
    return fig


def plot_budget_directory(directory: str | os.PathLike) -> Figure:
    """The budget plot of a folder written by ``standoff budget``."""
    directory = Path(directory)
    run = read_run_json(directory, _FILES, "budget")
    columns = read_csv(directory / "budget.csv", required=_REQUIRED)
    budget = run.get("budget", {})
    horizon = budget.get("horizon_s")
    scenario = Path(str(run.get("scenario_file", directory))).name
    title = f"error budget of {scenario}" + (f" after {horizon:g} s" if horizon else "")
    return plot_budget(columns, title=title)


def save_budget_plot(directory: str | os.PathLike,
                     formats: Sequence[str] = ("png", "svg")) -> list[Path]:
    """Draw the plot of a budget folder and write DIR/budget.png and .svg."""
    fig = plot_budget_directory(directory)
    return save_figure(fig, directory, BUDGET_PLOT_NAME, formats=formats)
