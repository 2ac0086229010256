"""The figure of ``standoff recommend``: the criterion against gamma_des for each policy.

``python3 -m standoff.recommend_plot DIR`` reads ``DIR/recommendation.csv`` and writes
``DIR/recommendation.png`` and ``.svg``: one line per policy at the recommended standoff (the
standoff of rank 1), flyable policies solid, references (rad, ideal: they place aircraft)
dashed, a policy that finds its own separation (info: no gamma_des) a horizontal line, the
recommendation marked, the band within the tolerance of the best shaded. A table with no case
that ran gives a figure that says so; ``main`` prints one line, never a traceback, when a figure
cannot be drawn. NumPy and matplotlib only.
"""
from __future__ import annotations

import csv
import sys
from pathlib import Path

import numpy as np

from . import figures

_LABELS = {
    "final_rho_max_m": (r"$\rho_{max}$ at the horizon [m]", True),
    "final_eta_hat": (r"$\hat\eta$ at the horizon (ideal pair at the minimum standoff)", False),
    "time_to_rho": (r"time until $\rho_{max} \leq X$ [s]", True),
}


def _read(path: Path) -> dict[str, np.ndarray]:
    """recommendation.csv as columns: numbers as float arrays (nan, inf allowed), text as str
    arrays. The csv module reads the quoted error messages (they hold commas) as one field."""
    with open(path, newline="", encoding="utf-8") as handle:
        rows = list(csv.reader(handle))
    names, body = rows[0], rows[1:]
    columns: dict[str, np.ndarray] = {}
    for index, name in enumerate(names):
        values = [row[index] if index < len(row) else "" for row in body]
        try:
            columns[name] = np.array([float(v) for v in values], dtype=float)
        except ValueError:
            columns[name] = np.array(values, dtype=str)
    return columns


def plot_recommendation(directory: str | Path):
    """The figure (matplotlib Figure) of DIR/recommendation.csv."""
    directory = Path(directory)
    table = _read(directory / "recommendation.csv")
    value_name = [n for n in table if n.startswith(("worst_", "mean_"))][0]
    label, _ = next((v for k, v in _LABELS.items() if k in value_name), (value_name, True))
    aggregate = value_name.split("_", 1)[0]
    fig = figures._new_figure(6.0, 3.8)
    ax = fig.add_subplot(1, 1, 1)
    ran = table["status"] == "ok"
    if not ran.any():
        ax.text(0.5, 0.5, "no candidate ran: see the error column of recommendation.csv",
                transform=ax.transAxes, ha="center", va="center", color="#555555")
        ax.set_axis_off()
        return fig
    standoff = float(table["standoff_m"][0])
    policies = list(dict.fromkeys(table["policy"].tolist()))
    colours = list(figures.SERIES_COLOURS)
    for number, policy in enumerate(policies):
        rows = (table["policy"] == policy) & (table["standoff_m"] == standoff) & \
               (table["status"] == "ok")
        if not rows.any():
            continue
        order = np.argsort(table["separation_deg"][rows])
        flyable = str(table["flyable"][rows][0]) == "yes"
        colour = figures.POLICY_COLOURS.get(policy, colours[number % len(colours)])
        label = figures.POLICY_LABELS.get(policy, policy) + \
            ("" if flyable else " (reference, not flyable)")
        if np.all(np.isnan(table["separation_deg"][rows])):
            # No gamma_des (info finds its own separation): one value, a horizontal line.
            ax.axhline(float(table[value_name][rows][0]), color=colour,
                       linestyle="-" if flyable else "--", lw=1.2,
                       label=label + " (finds its own separation)")
            continue
        ax.plot(table["separation_deg"][rows][order], table[value_name][rows][order],
                color=colour, linestyle="-" if flyable else "--", marker="o", markersize=3,
                label=label)
    best = (table["rank"] == 1) & ran
    if "within_tolerance" in table:
        within = (table["within_tolerance"] == 1) & (table["standoff_m"] == standoff)
        ax.plot(table["separation_deg"][within], table[value_name][within], marker="o",
                markersize=7, markerfacecolor="none", color="#777777", linestyle="none",
                label="within the tolerance of the best")
    if np.isnan(table["separation_deg"][best]).all():
        ax.axhline(float(table[value_name][best][0]), color="black", lw=0.8, ls=":",
                   label="recommended (no gamma_des)")
    else:
        ax.plot(table["separation_deg"][best], table[value_name][best], marker="*",
                markersize=14, color="black", linestyle="none", label="recommended")
    ax.set_xlabel(r"$\gamma_{des}$ [deg]")
    ax.set_ylabel(label)
    ax.set_title(f"{aggregate} over the uncertain cases, at the recommended standoff "
                 f"{standoff:g} m", fontsize=9)
    ax.set_xticks(np.arange(0, 181, 30))
    ax.grid(True, alpha=0.3)
    ax.legend(fontsize=8)
    return fig


def main(argv: list[str] | None = None) -> int:
    argv = sys.argv[1:] if argv is None else argv
    if len(argv) != 1:
        print("usage: python3 -m standoff.recommend_plot DIR", file=sys.stderr)
        return 2
    try:
        fig = plot_recommendation(argv[0])
        figures.save_figure(fig, argv[0], "recommendation")
    except Exception as error:  # a figure that cannot be drawn: one line, the tables stand
        print(f"recommend_plot: cannot draw {argv[0]}/recommendation.png: "
              f"{type(error).__name__}: {error}", file=sys.stderr)
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())
