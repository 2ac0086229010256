"""The figure of ``standoff recommend``: the criterion against gamma_des for each policy.

``python3 -m standoff.recommend_plot DIR`` reads ``DIR/recommendation.csv`` and writes
``DIR/recommendation.png`` and ``.svg``: one line per policy at the recommended standoff (the
standoff of rank 1), flyable policies solid, references (rad, ideal: they place aircraft)
dashed, the recommendation marked. NumPy and matplotlib only.
"""
from __future__ import annotations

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
    data = np.genfromtxt(path, delimiter=",", names=True, dtype=None, encoding="utf-8",
                         deletechars="", autostrip=True, invalid_raise=False)
    return {name: np.atleast_1d(data[name]) for name in data.dtype.names}


def plot_recommendation(directory: str | Path):
    """The figure (matplotlib Figure) of DIR/recommendation.csv."""
    directory = Path(directory)
    table = _read(directory / "recommendation.csv")
    value_name = [n for n in table if n.startswith(("worst_", "mean_"))][0]
    label, _ = next((v for k, v in _LABELS.items() if k in value_name), (value_name, True))
    aggregate = value_name.split("_", 1)[0]
    standoff = float(table["standoff_m"][0])
    fig = figures._new_figure(6.0, 3.8)
    ax = fig.add_subplot(1, 1, 1)
    policies = list(dict.fromkeys(table["policy"].tolist()))
    colours = list(figures.SERIES_COLOURS)
    for number, policy in enumerate(policies):
        rows = (table["policy"] == policy) & (table["standoff_m"] == standoff) & \
               (table["status"] == "ok")
        if not rows.any():
            continue
        order = np.argsort(table["separation_deg"][rows])
        flyable = str(table["flyable"][rows][0]) == "yes"
        ax.plot(table["separation_deg"][rows][order], table[value_name][rows][order],
                color=figures.POLICY_COLOURS.get(policy, colours[number % len(colours)]),
                linestyle="-" if flyable else "--",
                marker="o", markersize=3,
                label=figures.POLICY_LABELS.get(policy, policy)
                + ("" if flyable else " (reference, not flyable)"))
    best = table["rank"] == 1
    ax.plot(table["separation_deg"][best], table[value_name][best], marker="*", markersize=14,
            color="black", linestyle="none", label="recommended")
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
    fig = plot_recommendation(argv[0])
    figures.save_figure(fig, argv[0], "recommendation")
    return 0


if __name__ == "__main__":
    sys.exit(main())
