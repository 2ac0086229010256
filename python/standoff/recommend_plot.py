"""The figure of ``standoff recommend``: the criterion against gamma_des for each policy.

``python3 -m standoff.recommend_plot DIR`` reads ``DIR/recommendation.csv`` and writes
``DIR/recommendation.png`` and ``.svg``: one line per policy at the recommended standoff (the
standoff of rank 1), flyable policies solid, references (rad, ideal: they place aircraft)
dashed, a policy that finds its own separation (info: no gamma_des) a horizontal line, the
recommendation marked, the band within the tolerance of the best shaded. A table with no case
that ran gives a figure that says so; ``main`` prints one line, never a traceback, when a figure
cannot be drawn. NumPy and matplotlib only.

When the aircraft have power models (the table has ``pareto``), it also writes
``DIR/recommendation_tradeoff.png`` and ``.svg``: the criterion against the team's energy for
every candidate that ran, the non-dominated admissible ones joined and marked, candidates over
``--max-mean-power-w`` hollow, the recommendation starred (docs/flight-cost.md).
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


def pareto_front(values: np.ndarray, energies: np.ndarray, lower_is_better: bool) -> np.ndarray:
    """A boolean mask of the points no other point matches or beats in both the value and the
    energy (lower energy is better) while beating it in one: the rule of the C++ ranking
    (``Candidate::pareto``), written again here for the tests to compare."""
    v = np.asarray(values, dtype=float)
    e = np.asarray(energies, dtype=float)
    sign = 1.0 if lower_is_better else -1.0
    mask = np.zeros(len(v), dtype=bool)
    for i in range(len(v)):
        no_worse = (sign * v <= sign * v[i]) & (e <= e[i])
        strictly = (sign * v < sign * v[i]) | (e < e[i])
        mask[i] = not np.any(no_worse & strictly)
    return mask


def plot_tradeoff(directory: str | Path):
    """The trade-off figure (matplotlib Figure) of DIR/recommendation.csv: criterion against
    the team's energy (kJ), one colour per policy, the Pareto candidates joined."""
    directory = Path(directory)
    table = _read(directory / "recommendation.csv")
    value_name = [n for n in table if n.startswith(("worst_", "mean_")) and
                  not n.endswith("energy_j")][0]
    energy_name = [n for n in table if n.endswith("_energy_j")][0]
    label, _ = next((v for k, v in _LABELS.items() if k in value_name), (value_name, True))
    fig = figures._new_figure(6.0, 3.8)
    ax = fig.add_subplot(1, 1, 1)
    ran = (table["status"] == "ok") & (table["flyable"] == "yes")
    energy = table[energy_name] / 1e3
    colours = list(figures.SERIES_COLOURS)
    for number, policy in enumerate(dict.fromkeys(table["policy"][ran].tolist())):
        colour = figures.POLICY_COLOURS.get(policy, colours[number % len(colours)])
        rows = ran & (table["policy"] == policy)
        inside = rows & (table["within_power"] == 1) & (table["respects_minimum"] == 1) & \
            (table["sees_target"] == 1)
        ax.plot(energy[inside], table[value_name][inside], "o", ms=3.5, color=colour,
                label=figures.POLICY_LABELS.get(policy, policy))
        outside = rows & ~inside
        if outside.any():
            ax.plot(energy[outside], table[value_name][outside], "o", ms=3.5, color=colour,
                    markerfacecolor="none", alpha=0.6)
    front = (table["pareto"] == 1) & ran
    order = np.argsort(energy[front])
    ax.plot(energy[front][order], table[value_name][front][order], "-", color="black", lw=0.9,
            marker="s", ms=5, markerfacecolor="none",
            label="not dominated (Pareto)")
    best = (table["rank"] == 1) & ran & (table["within_power"] == 1)
    if best.any():
        ax.plot(energy[best], table[value_name][best], "*", ms=13, color="black",
                linestyle="none", label="recommended")
    if (ran & (table["within_power"] == 0)).any():
        ax.plot([], [], "o", ms=3.5, color="#777777", markerfacecolor="none",
                label="inadmissible (power cap, standoff or view)")
    elif (ran & ((table["respects_minimum"] == 0) | (table["sees_target"] == 0))).any():
        ax.plot([], [], "o", ms=3.5, color="#777777", markerfacecolor="none",
                label="inadmissible (standoff or view)")
    ax.set_xlabel("team electrical energy [kJ]")
    ax.set_ylabel(label)
    ax.set_title(f"information against energy ({value_name.split('_', 1)[0]} over the "
                 "uncertain cases), flyable candidates", fontsize=9)
    ax.grid(True, alpha=0.3)
    ax.legend(fontsize=7)
    return fig


def main(argv: list[str] | None = None) -> int:
    argv = sys.argv[1:] if argv is None else argv
    if len(argv) != 1:
        print("usage: python3 -m standoff.recommend_plot DIR", file=sys.stderr)
        return 2
    try:
        fig = plot_recommendation(argv[0])
        figures.save_figure(fig, argv[0], "recommendation")
        with open(Path(argv[0]) / "recommendation.csv", encoding="utf-8") as handle:
            has_power = "pareto" in handle.readline().strip().split(",")
        if has_power:
            figures.save_figure(plot_tradeoff(argv[0]), argv[0], "recommendation_tradeoff")
    except Exception as error:  # a figure that cannot be drawn: one line, the tables stand
        print(f"recommend_plot: cannot draw {argv[0]}/recommendation.png: "
              f"{type(error).__name__}: {error}", file=sys.stderr)
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())
