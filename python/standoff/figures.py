"""One matplotlib figure per paper artifact, drawn from standoff's tables.

Every figure function takes ``source`` -- a folder holding the CSVs, a :class:`~standoff.tables.
Table`, a dict of column name -> array, or a dict of artifact name -> table -- and returns a
:class:`matplotlib.figure.Figure` (Agg canvas, constrained layout; pyplot is never used, so no
global figure state is kept).  :func:`save_figure` writes ``DIR/<name>.png`` (150 dpi) and
``DIR/<name>.svg``.

Style: Okabe-Ito colour-blind-safe colours, and a line style as well as a colour for every
series, so the figures survive grey-scale printing; LaTeX mathtext symbols with units in
brackets; panel letters as in the paper's captions.
"""
from __future__ import annotations

import functools
import math
import os
from pathlib import Path
from typing import Any, Callable, Iterable, Sequence

# The Agg backend is used directly (FigureCanvasAgg on every figure), without pyplot: no display
# is needed, no global figure registry grows, and an importing program's backend is left alone.
import numpy as np  # noqa: E402
from matplotlib import rc_context  # noqa: E402
from matplotlib.backends.backend_agg import FigureCanvasAgg  # noqa: E402
from matplotlib.figure import Figure  # noqa: E402
from matplotlib.lines import Line2D  # noqa: E402
from matplotlib.ticker import FuncFormatter, LogLocator, MultipleLocator  # noqa: E402
from matplotlib.transforms import offset_copy  # noqa: E402

from .checks import log_crossing, table1_comparison  # noqa: E402
from .facts import (FIG9_RHO_THRESHOLD_M, FIG9_SETTLING_WINDOW_S, FIG9_SIGMA_HAT,  # noqa: E402
                    FIG10_ORBITS, FIG10_THREE_ORBITS_T_HAT, FIG11_SIGMA_SPLIT,
                    PHASE_RANGE_THRESHOLD, TABLE1_DECIMALS, TABLE1_QUANTITIES)
from .tables import (FIGURE_ARTIFACTS, MissingArtifactError, Table, as_table,  # noqa: E402
                     settling_parts)

__all__ = [
    "FIGURES",
    "OKABE_ITO",
    "POLICY_LABELS",
    "STYLE",
    "fig3", "table1", "fig5", "fig6", "fig7", "fig8", "fig9", "fig10", "fig11", "info",
    "render",
    "save_figure",
    "sweep_line", "sweep_heatmap",
]

# -- style --------------------------------------------------------------------------------------
#: Okabe & Ito (2008) colour-blind-safe palette.
OKABE_ITO = {
    "black": "#000000", "orange": "#E69F00", "sky": "#56B4E9", "green": "#009E73",
    "yellow": "#F0E442", "blue": "#0072B2", "vermillion": "#D55E00", "purple": "#CC79A7",
}
#: Ordered series (offsets, separations): colour and dash pattern change together.
SERIES_COLOURS = ("#000000", "#0072B2", "#009E73", "#E69F00", "#D55E00", "#CC79A7", "#56B4E9")
SERIES_DASHES = ("-", "--", "-.", ":", (0, (5, 1.5, 1, 1.5, 1, 1.5)), (0, (8, 2)), (0, (1, 1)))

POLICY_ORDER = ("gvf", "gvf_rad", "rad")
POLICY_LABELS = {
    "gvf": r"$\mu_{\mathrm{gvf}}$",
    "gvf_rad": r"$\mu_{\mathrm{gvf,rad}}$",
    "rad": r"$\mu_{\mathrm{rad}}$",
    "ideal": r"$\mu_{\mathrm{ideal}}$",
}
POLICY_LABELS["info"] = r"$\mu_{\mathrm{info}}$"
POLICY_COLOURS = {"gvf": OKABE_ITO["blue"], "gvf_rad": OKABE_ITO["orange"],
                  "rad": OKABE_ITO["green"], "ideal": OKABE_ITO["black"],
                  "info": OKABE_ITO["vermillion"]}

STYLE: dict[str, Any] = {
    "font.size": 9,
    "axes.titlesize": 9.5,
    "axes.labelsize": 9,
    "xtick.labelsize": 8,
    "ytick.labelsize": 8,
    "legend.fontsize": 8,
    "legend.title_fontsize": 8,
    "legend.frameon": True,
    "legend.framealpha": 0.9,
    "legend.edgecolor": "#cccccc",
    "lines.linewidth": 1.4,
    "axes.grid": True,
    "grid.color": "#d9d9d9",
    "grid.linewidth": 0.5,
    "axes.axisbelow": True,
    "axes.spines.top": False,
    "axes.spines.right": False,
    "axes.titlelocation": "left",
    "mathtext.fontset": "dejavusans",
    "savefig.dpi": 150,
    "svg.hashsalt": "standoff",  # reproducible SVG ids
    "image.cmap": "viridis",
}
DPI = 150
PAPER_WIDTH_IN = 7.2  # a two-column journal page


def _styled(function: Callable[..., Figure]) -> Callable[..., Figure]:
    @functools.wraps(function)
    def wrapper(*args, **kwargs):
        with rc_context(STYLE):
            return function(*args, **kwargs)
    return wrapper


def _new_figure(width: float, height: float) -> Figure:
    fig = Figure(figsize=(width, height), layout="constrained")
    FigureCanvasAgg(fig)
    fig.get_layout_engine().set(w_pad=0.04, h_pad=0.04, wspace=0.03, hspace=0.03)
    return fig


# -- labels -------------------------------------------------------------------------------------
def _sigma_label(sigma: float) -> str:
    if sigma > 0 and math.isfinite(sigma):
        exponent = math.log10(sigma)
        if abs(exponent - round(exponent)) < 1e-9:
            return rf"$\hat\sigma = 10^{{{int(round(exponent))}}}$"
    return rf"$\hat\sigma = {sigma:g}$"


def _pi_text(value: float, denominators: Sequence[int] = (1, 2, 3, 4, 6, 8, 12, 16)) -> str:
    """``value`` as a multiple of π in mathtext ('0', 'π/8', '3π/8', '2π'), else decimals."""
    if abs(value) < 1e-12:
        return "0"
    for d in denominators:
        n = value / math.pi * d
        if abs(n - round(n)) < 1e-6:
            n = int(round(n))
            sign = "-" if n < 0 else ""
            n = abs(n)
            top = r"\pi" if n == 1 else rf"{n}\pi"
            return f"${sign}{top}$" if d == 1 else rf"${sign}{top}/{d}$"
    return f"{value:.3g}"


def _pi_axis(axis, step: float) -> None:
    axis.set_major_locator(MultipleLocator(step))
    axis.set_major_formatter(FuncFormatter(lambda v, _pos: _pi_text(v)))


def _gamma_step(extent: float) -> float:
    if extent <= math.pi / 2 + 1e-9:
        return math.pi / 8
    if extent <= math.pi + 1e-9:
        return math.pi / 4
    return math.pi / 2


def _ordered(values: Iterable[str], order: Sequence[str]) -> list[str]:
    values = [str(v) for v in values]
    return [p for p in order if p in values] + [p for p in values if p not in order]


def _series(index: int) -> dict[str, Any]:
    return {"color": SERIES_COLOURS[index % len(SERIES_COLOURS)],
            "linestyle": SERIES_DASHES[index % len(SERIES_DASHES)]}


SERIES_MARKERS = ("o", "s", "^", "D", "v", "P", "X")


def _marks(index: int, count: int, points: int) -> dict[str, Any]:
    """Sparse markers, staggered between the ``count`` series, so that coinciding lines stay
    distinguishable (e.g. several curves sitting on η̂ = 1)."""
    step = max(points // 8, 1)
    return {"marker": SERIES_MARKERS[index % len(SERIES_MARKERS)],
            "markevery": (int(index * step / max(count, 1)) % step, step),
            "markersize": 3.2, "markeredgewidth": 0.6}


def _note(ax, text: str) -> None:
    """A grey message in an empty panel (missing data)."""
    ax.text(0.5, 0.5, text, transform=ax.transAxes, ha="center", va="center", color="#666666",
            fontsize=8.5, wrap=True)
    ax.set_xticks([])
    ax.set_yticks([])
    ax.grid(False)


def _finite(*arrays: np.ndarray) -> np.ndarray:
    keep = np.ones(len(arrays[0]), dtype=bool)
    for a in arrays:
        keep &= np.isfinite(a)
    return keep


def _grid(table: Table, xname: str, yname: str, zname: str):
    """Reshape scattered rows into (X, Y, Z) 2-D arrays when they form a full grid; else
    ``None``."""
    xs, ys = table.unique(xname), table.unique(yname)
    if len(xs) * len(ys) != table.nrows or len(xs) < 2 or len(ys) < 2:
        return None
    ix = np.searchsorted(xs, table[xname])
    iy = np.searchsorted(ys, table[yname])
    Z = np.full((len(ys), len(xs)), np.nan)
    Z[iy, ix] = table[zname]
    X, Y = np.meshgrid(xs, ys)
    return X, Y, Z


def _edges(centres: np.ndarray) -> np.ndarray:
    centres = np.asarray(centres, dtype=float)
    if len(centres) == 1:
        return np.array([centres[0] - 0.5, centres[0] + 0.5])
    mid = (centres[1:] + centres[:-1]) / 2
    return np.concatenate([[2 * centres[0] - mid[0]], mid, [2 * centres[-1] - mid[-1]]])


# -- Fig. 3 -------------------------------------------------------------------------------------
_EVENTS = (  # (key, label, marker): snapshots of both aircraft at that instant
    ("min_gamma", r"at min $\gamma$", "v"),
    ("max_gamma", r"at max $\gamma$", "^"),
    ("max_r1", r"at max $r_1$", "s"),
    ("max_r2", r"at max $r_2$", "D"),
)


def _deviation_events(rows: Table) -> dict[str, int]:
    """Row index of each Table-1 extreme that actually varies (by > 0.5°, or by more than 1 %
    of the typical range)."""
    gamma = np.degrees(np.unwrap(rows["gamma_rad"]))
    events: dict[str, int] = {}
    if np.isfinite(gamma).any() and np.nanmax(gamma) - np.nanmin(gamma) > 0.5:
        events["min_gamma"] = int(np.nanargmin(gamma))
        events["max_gamma"] = int(np.nanargmax(gamma))
    # The max-r snapshots are drawn in every panel, even where the range hardly varies (μ_gvf's
    # sub-metre ripple): the legend promises them, and "max r = 300.4 m" is a statement too.
    for key, column in (("max_r1", "r1_m"), ("max_r2", "r2_m")):
        r = rows[column]
        if np.isfinite(r).any():
            events[key] = int(np.nanargmax(r))
    return events


@_styled
def fig3(source: Any) -> Figure:
    """Fig. 3: trajectories of both aircraft and the target under each policy, with snapshots
    (markers, joined to the target) at the points of maximum deviation of Table 1."""
    table = as_table(source, "fig3")
    policies = _ordered(table.unique("policy"), POLICY_ORDER)
    n = max(len(policies), 1)
    # Equal aspect: size each panel to the data so no blank bands appear between panels.
    xs = np.concatenate([table[c] for c in ("x1_m", "x2_m", "target_x_m")])
    ys = np.concatenate([table[c] for c in ("y1_m", "y2_m", "target_y_m")])
    xs, ys = xs[np.isfinite(xs)], ys[np.isfinite(ys)]
    span_x = float(np.ptp(xs)) if xs.size else 1.0
    span_y = float(np.ptp(ys)) if ys.size else 1.0
    panel_h = float(np.clip(6.4 * (span_y * 1.1) / max(span_x * 1.05, 1e-9), 0.9, 3.2))
    fig = _new_figure(PAPER_WIDTH_IN, 0.75 + n * (panel_h + 0.42))
    axes = np.atleast_1d(fig.subplots(n, 1, sharex=True, sharey=True))
    ua = (OKABE_ITO["blue"], OKABE_ITO["vermillion"])
    used_events: list[str] = []
    for index, (ax, policy) in enumerate(zip(axes, policies)):
        rows = table.where(policy=policy).sorted_by("k")
        ax.plot(rows["target_x_m"], rows["target_y_m"], color="#555555", linestyle="--",
                linewidth=1.0, zorder=2)
        for i, colour in enumerate(ua, start=1):
            ax.plot(rows[f"x{i}_m"], rows[f"y{i}_m"], color=colour, linewidth=0.9, zorder=3)
            ax.plot(rows[f"x{i}_m"][:1], rows[f"y{i}_m"][:1], marker="o", color=colour,
                    markerfacecolor="white", markersize=5, linestyle="none", zorder=5)
        events = _deviation_events(rows)
        for key, _label, marker in _EVENTS:
            if key not in events:
                continue
            if key not in used_events:
                used_events.append(key)
            j = events[key]
            tx, ty = rows["target_x_m"][j], rows["target_y_m"][j]
            for i, colour in enumerate(ua, start=1):
                x, y = rows[f"x{i}_m"][j], rows[f"y{i}_m"][j]
                ax.plot([tx, x], [ty, y], color="#777777", linewidth=0.6, zorder=4)
                ax.plot(x, y, marker=marker, color=colour, markeredgecolor="black",
                        markeredgewidth=0.6, markersize=6, linestyle="none", zorder=6)
            ax.plot(tx, ty, marker="x", color="black", markersize=5, linestyle="none", zorder=6)
        gamma = np.degrees(np.unwrap(rows["gamma_rad"]))
        summary = (rf"$\gamma \in [{np.nanmin(gamma):.1f}^\circ, {np.nanmax(gamma):.1f}^\circ]$, "
                   rf"max $r_1$ = {np.nanmax(rows['r1_m']):.1f} m, "
                   rf"max $r_2$ = {np.nanmax(rows['r2_m']):.1f} m")
        ax.set_title(f"{chr(ord('a') + index)})  {POLICY_LABELS.get(policy, policy)}", loc="left")
        ax.set_title(summary, loc="right", fontsize=8, color="#333333")
        ax.set_aspect("equal", adjustable="box")
        ax.set_ylabel(r"$y$ [m]")
    if not policies:
        _note(axes[0], "fig3.csv has no rows")
    axes[-1].set_xlabel(r"$x$ [m]")
    handles = [Line2D([], [], color=ua[0], label="UA 1"),
               Line2D([], [], color=ua[1], label="UA 2"),
               Line2D([], [], color="#555555", linestyle="--", label="target"),
               Line2D([], [], marker="o", color="#555555", markerfacecolor="white",
                      linestyle="none", label="start"),
               Line2D([], [], marker="x", color="black", markersize=5, linestyle="none",
                      label="target at a snapshot")]
    for key, label, marker in _EVENTS:
        if key in used_events:
            handles.append(Line2D([], [], marker=marker, color="white", markeredgecolor="black",
                                  markerfacecolor="#bbbbbb", linestyle="none", label=label))
    # Above the panel titles: anchored a fixed distance above the top axes.
    above = offset_copy(axes[0].transAxes, fig=fig, y=15, units="points")
    axes[0].legend(handles=handles, loc="lower center", bbox_to_anchor=(0.5, 1.0),
                   bbox_transform=above, ncol=(len(handles) + 1) // 2, borderaxespad=0.0,
                   frameon=False,
                   handlelength=1.6, columnspacing=1.2)
    return fig


# -- Table 1 as an image ------------------------------------------------------------------------
_VERDICT_TINT = {"reproduced": "#cde8d6", "calibrated": "#cfe3f3", "approximately": "#f7e5b0",
                 "not reproduced": "#f3c6b5"}


@_styled
def table1(source: Any) -> Figure:
    """Table 1 as an image: standoff's numbers beside the paper's, each standoff cell tinted by
    its own verdict (the tolerances of :mod:`standoff.checks`), and a verdict per row."""
    if isinstance(source, (str, os.PathLike)):
        tables = {}
        for name in ("table1", "fig3"):
            try:
                tables[name] = as_table(source, name)
            except MissingArtifactError:
                pass
    elif isinstance(source, dict) and any(k in ("table1", "fig3") for k in source):
        tables = {k: as_table(source, k) for k in ("table1", "fig3") if k in source}
    else:
        tables = {"table1": as_table(source, "table1")}
    rows = table1_comparison(tables)
    if not rows:
        raise MissingArtifactError("Table 1 needs table1.csv or fig3.csv")
    quantities = TABLE1_QUANTITIES
    header = ["Policy"]
    for _key, label, unit, _kind, _plain in quantities:
        header += [f"{label} [{unit}]\nstandoff", f"{label} [{unit}]\npaper"]
    header.append("verdict")
    cells, colours = [], []
    for row in rows:
        line = [POLICY_LABELS.get(row["policy"], row["policy"])]
        tint = ["white"]
        for key, _label, _unit, _kind, _plain in quantities:
            ours, paper, grade = row["standoff"][key], row["paper"][key], row["grades"][key]
            line += [_num(ours, 2), _num(paper, TABLE1_DECIMALS)]
            tint += [_VERDICT_TINT.get(grade, "white"), "#f4f4f4"]
        line.append(row["verdict"])
        tint.append(_VERDICT_TINT.get(row["verdict"], "white"))
        cells.append(line)
        colours.append(tint)
    fig = _new_figure(PAPER_WIDTH_IN, 0.75 + 0.3 * len(rows))
    ax = fig.add_subplot()
    ax.axis("off")
    widths = [0.09] + [0.092] * (2 * len(quantities)) + [0.17]
    tab = ax.table(cellText=cells, cellColours=colours, colLabels=header, colWidths=widths,
                   loc="center", cellLoc="center")
    tab.auto_set_font_size(False)
    tab.set_fontsize(7.5)
    tab.scale(1.0, 1.55)
    for (r, _c), cell in tab.get_celld().items():
        cell.set_edgecolor("#bbbbbb")
        cell.set_linewidth(0.5)
        if r == 0:
            cell.set_facecolor("#e8e8e8")
            cell.set_height(cell.get_height() * 1.6)
    source_note = rows[0].get("source", "table1.csv")
    ax.set_title("Table 1  Deviations from the optimal configuration (standoff vs paper; cells "
                 f"tinted by verdict; from {source_note})", loc="left", fontsize=8.5)
    return fig


def _num(value: float, digits: int) -> str:
    if value is None or not np.isfinite(value):
        return "—" if value is None or np.isnan(value) else ("∞" if value > 0 else "−∞")
    return f"{value:.{digits}f}"


# -- Fig. 5 -------------------------------------------------------------------------------------
@_styled
def fig5(source: Any) -> Figure:
    """Fig. 5: the surfaces η̂_D(r̂, γ̂) of Eq. 28, one panel per σ̂ (shared colour bar)."""
    table = as_table(source, "fig5")
    sigmas = table.unique("sigma_hat")
    n = max(len(sigmas), 1)
    # 3-D axes and constrained layout do not mix well: place the panels by hand.
    # Top row: the surfaces (the paper's view); bottom row: the same η̂_D as contour maps, which
    # read without the perspective's distortion (where the cost is flat, where it falls).
    fig = Figure(figsize=(PAPER_WIDTH_IN, 4.7))
    FigureCanvasAgg(fig)
    width = 0.87 / n
    mappable = None
    for index, sigma in enumerate(sigmas):
        ax = fig.add_axes([0.035 + index * width, 0.43, width, 0.62], projection="3d")
        rows = table.where(sigma_hat=sigma)
        grid = _grid(rows, "r_hat", "gamma_hat_rad", "eta_hat")
        common = dict(cmap="viridis", vmin=0.0, vmax=1.0, linewidth=0, antialiased=False,
                      rasterized=True)
        if grid is not None:
            X, Y, Z = grid
            mappable = ax.plot_surface(X, Y, np.clip(Z, 0, 1.05), rcount=60, ccount=60,
                                       **common)
        else:
            keep = _finite(rows["r_hat"], rows["gamma_hat_rad"], rows["eta_hat"])
            mappable = ax.plot_trisurf(rows["r_hat"][keep], rows["gamma_hat_rad"][keep],
                                       rows["eta_hat"][keep], **common)
        ax.set_zlim(0, 1)
        ax.view_init(elev=24, azim=-128)
        for axis in (ax.xaxis, ax.yaxis, ax.zaxis):
            axis.set_rotate_label(False)
        ax.set_xlabel(r"$\hat r$", labelpad=-6)
        ax.set_ylabel(r"$\hat\gamma$ [rad]", labelpad=0)
        if index == 0:  # the others would sit beside the previous panel; the colour bar says it
            ax.set_zlabel(r"$\hat\eta_D$", labelpad=-2)
        gmax = float(np.nanmax(rows["gamma_hat_rad"]))
        _pi_axis(ax.yaxis, math.pi / 2 if gmax > math.pi / 2 + 1e-9 else math.pi / 4)
        ax.xaxis.set_major_locator(MultipleLocator(1.0 if np.nanmax(rows["r_hat"]) > 1 else 0.5))
        ax.zaxis.set_major_locator(MultipleLocator(0.5))
        ax.tick_params(axis="both", which="major", pad=-3, labelsize=7.5)
        ax.tick_params(axis="z", pad=-1)
        ax.set_box_aspect((1, 1, 0.75), zoom=0.82)
        ax.text2D(0.04, 0.86, f"{chr(ord('a') + index)})  {_sigma_label(sigma)}",
                  transform=ax.transAxes, fontsize=STYLE["axes.titlesize"])
        for axis in (ax.xaxis, ax.yaxis, ax.zaxis):
            axis.pane.set_facecolor("#f7f7f7")
            axis._axinfo["grid"]["linewidth"] = 0.4
        flat = fig.add_axes([0.075 + index * width, 0.07, width - 0.065, 0.34])
        if grid is not None:
            X, Y, Z = grid
            flat.contourf(X, Y, np.clip(Z, 0, 1), levels=np.linspace(0, 1, 11), cmap="viridis",
                          vmin=0.0, vmax=1.0)
            lines = flat.contour(X, Y, np.clip(Z, 0, 1), levels=(0.25, 0.5, 0.75, 0.9),
                                 colors="white", linewidths=0.6)
            flat.clabel(lines, fontsize=6, fmt="%.2g")
        flat.set_xlabel(r"$\hat r$", labelpad=1)
        if index == 0:
            flat.set_ylabel(r"$\hat\gamma$ [rad]")
        _pi_axis(flat.yaxis, math.pi / 2 if gmax > math.pi / 2 + 1e-9 else math.pi / 4)
        flat.tick_params(labelsize=7.5)
        flat.grid(False)
        flat.set_title(f"{chr(ord('a') + index)}′)  contours", fontsize=8)
    if mappable is None:
        _note(fig.add_subplot(), "fig5.csv has no rows")
    else:
        cax = fig.add_axes([0.905, 0.2, 0.014, 0.6])
        fig.colorbar(mappable, cax=cax, label=r"$\hat\eta_D$")
    return fig


# -- Fig. 6 -------------------------------------------------------------------------------------
def _crossings(x: np.ndarray, f: np.ndarray, g: np.ndarray) -> list[float]:
    """x where f - g changes sign (linear interpolation), ignoring the common start where both
    equal 1 and stretches where they coincide."""
    d = f - g
    keep = np.isfinite(d)
    x, d = x[keep], d[keep]
    out = []
    for i in range(len(d) - 1):
        a, b = d[i], d[i + 1]
        if max(abs(a), abs(b)) < 1e-3:  # the curves merely touch (e.g. both ≈ 1 at an end)
            continue
        if (a < 0) != (b < 0):
            out.append(float(x[i] - a * (x[i + 1] - x[i]) / (b - a)))
    return out


@_styled
def fig6(source: Any) -> Figure:
    """Fig. 6: Ĵ_r (solid) and Ĵ_γ (dashed) vs their argument, one panel per σ̂; crossings
    marked."""
    table = as_table(source, "fig6")
    sigmas = table.unique("sigma_hat")
    n = max(len(sigmas), 1)
    fig = _new_figure(PAPER_WIDTH_IN, 2.6)
    axes = np.atleast_1d(fig.subplots(1, n, sharey=True))
    for index, (ax, sigma) in enumerate(zip(axes, sigmas)):
        rows = table.where(sigma_hat=sigma).sorted_by("x")
        x = rows["x"]
        ax.plot(x, rows["J_r"], color=OKABE_ITO["blue"], linestyle="-",
                label=r"$\hat J_r(\hat r)$")
        ax.plot(x, rows["J_gamma"], color=OKABE_ITO["vermillion"], linestyle="--",
                label=r"$\hat J_\gamma(\hat\gamma)$")
        for c in _crossings(x, rows["J_gamma"], rows["J_r"]):
            y = float(np.interp(c, x, rows["J_r"]))
            ax.plot(c, y, marker="o", color="black", markersize=4, linestyle="none", zorder=5)
            ax.annotate(f"{c:.2f}", (c, y), xytext=(5, 5), textcoords="offset points",
                        ha="left", va="bottom", fontsize=7.5)
        ax.set_title(f"{chr(ord('a') + index)})  {_sigma_label(sigma)}", loc="left")
        ax.set_xlabel(r"$\hat r$ (solid),  $\hat\gamma$ [rad] (dashed)")
        ax.set_xlim(float(np.nanmin(x)), float(np.nanmax(x)))
        ax.set_ylim(-0.03, 1.08)
    axes[0].set_ylabel(r"$\hat J$")
    if len(sigmas):  # in the middle panel, whose lower half is empty for any σ̂ near 1
        axes[len(axes) // 2].legend(loc="lower left")
    else:
        _note(axes[0], "fig6.csv has no rows")
    return fig


# -- Fig. 7 -------------------------------------------------------------------------------------
PAPER_THRESHOLD = PHASE_RANGE_THRESHOLD  # Sec. IV / Fig. 7: σ̂ ≤ 2 (standoff.facts)
_log_crossing = log_crossing  # the same crossing the sec4.threshold check reads


@_styled
def fig7(source: Any) -> Figure:
    """Fig. 7: min Ĵ_r and min Ĵ_γ vs σ̂ (log axis), with their crossing and the paper's
    threshold σ̂ = 2."""
    table = as_table(source, "fig7").sorted_by("sigma_hat")
    s = table["sigma_hat"]
    fig = _new_figure(5.0, 3.5)
    ax = fig.add_subplot()
    ax.semilogx(s, table["J_r_min"], color=OKABE_ITO["blue"], linestyle="-",
                label=r"min $\hat J_r = \hat\sigma^2/(\hat\sigma^2+1)$")
    ax.semilogx(s, table["J_gamma_min"], color=OKABE_ITO["vermillion"], linestyle="--",
                label=r"min $\hat J_\gamma = 4\hat\sigma^2/(\hat\sigma^2+1)^2$")
    crossing = _log_crossing(s, table["J_gamma_min"], table["J_r_min"])
    if crossing is not None:
        ax.axvline(crossing, color="black", linestyle=":", linewidth=1.0,
                   label=rf"curves cross: $\hat\sigma$ = {crossing:.3g}")
    ax.axvline(PAPER_THRESHOLD, color="#888888", linestyle="-.", linewidth=1.0,
               label=rf"paper: $\hat\sigma \leq {PAPER_THRESHOLD:g}$")
    ax.set_xlabel(r"$\hat\sigma$")
    ax.set_ylabel(r"minimum of $\hat J$")
    ax.set_ylim(-0.03, 1.08)
    if len(s):
        ax.set_xlim(float(np.nanmin(s[s > 0])), float(np.nanmax(s)))
    ax.legend(loc="upper center", bbox_to_anchor=(0.5, -0.16), ncol=2, fontsize=7.5,
              frameon=False)
    return fig


# -- Fig. 8 -------------------------------------------------------------------------------------
_SWEEPS = (("r_hat", "r_hat", r"$\hat r$"), ("gamma_hat", "gamma_hat_rad", r"$\hat\gamma$"))


def _offset_text(sweep: str, value: float) -> str:
    if sweep == "gamma_hat":
        return _pi_text(value)
    return f"{value:g}"


@_styled
def fig8(source: Any) -> Figure:
    """Fig. 8: η̂_k (Eq. 33) vs t̂ for offsets r̂ (row a, γ̂ = 0) and γ̂ (row b, r̂ = 0), one
    column per σ̂."""
    table = as_table(source, "fig8")
    sigmas = table.unique("sigma_hat")
    sweeps = [s for s in _SWEEPS if (table["sweep"] == s[0]).any()]
    nrows, ncols = max(len(sweeps), 1), max(len(sigmas), 1)
    fig = _new_figure(PAPER_WIDTH_IN, 0.6 + 2.0 * nrows)
    axes = np.atleast_2d(fig.subplots(nrows, ncols, sharex=True, sharey=True, squeeze=False))
    t_max = float(np.nanmax(table["t_hat"])) if table.nrows else 1.0
    for r, (sweep, column, symbol) in enumerate(sweeps):
        fixed = r"$\hat\gamma = 0$" if sweep == "r_hat" else r"$\hat r = 0$"
        for c, sigma in enumerate(sigmas):
            ax = axes[r, c]
            rows = table.where(sigma_hat=sigma, sweep=sweep)
            values = rows.unique(column)
            for i, value in enumerate(values):
                line = rows.where(**{column: value}).sorted_by("k")
                ax.plot(line["t_hat"], line["eta_hat"], label=_offset_text(sweep, value),
                        **_series(i), **_marks(i, len(values), line.nrows))
            ax.set_title(f"{chr(ord('a') + r)})  {_sigma_label(sigma)}", loc="left")
            if r == nrows - 1:
                ax.set_xlabel(r"$\hat t = k\,T_s\,v\,/\,r_{\mathrm{min}}$")
        axes[r, 0].set_ylabel(r"$\hat\eta_k$")
        handles, labels = axes[r, -1].get_legend_handles_labels()
        axes[r, -1].legend(handles, labels, title=f"{fixed}, {symbol} =", loc="center left",
                           bbox_to_anchor=(1.02, 0.5))
    for ax in axes.flat:
        ax.set_ylim(-0.03, 1.05)
        ax.set_xlim(0, t_max)
        _pi_axis(ax.xaxis, 2 * math.pi if t_max > 3 * math.pi else math.pi)
    if not sweeps:
        _note(axes[0, 0], "fig8.csv has no rows")
    return fig


# -- Fig. 9 -------------------------------------------------------------------------------------
SETTLING_THRESHOLD_M = FIG9_RHO_THRESHOLD_M  # Fig. 9: ρ_max < 2 m (standoff.facts)


def _optional(source: Any, name: str) -> Table | None:
    try:
        return as_table(source, name)
    except MissingArtifactError:
        return None


@_styled
def fig9(source: Any, settling: Any = None) -> Figure:
    """Fig. 9: a) ρ_max vs time for the offsets of Fig. 8 (σ̂ = 0.1, log axis); b) settling time
    to 2 m vs r̂ (γ̂ = 0) and vs γ̂ (r̂ = 0), the paper's two sweeps; c) settling time over the
    full r̂ × γ̂ grid (heat map, beyond the paper).  ``source`` holds fig9 and/or fig9_settling
    (a folder or a dict of artifact name -> table); ``settling`` may give the latter
    separately.  A missing table leaves its panels with a note; a fig9_settling.csv without
    the ``sweep`` column is all grid (panel b then shows the grid's γ̂ = 0 and r̂ = 0 lines)."""
    if isinstance(source, Table) and source.name == "fig9_settling":
        curves, settle = None, source
    elif isinstance(source, (str, os.PathLike)) or (
            isinstance(source, dict) and ("fig9" in source or "fig9_settling" in source)):
        curves, settle = _optional(source, "fig9"), _optional(source, "fig9_settling")
    else:
        curves, settle = as_table(source, "fig9"), None
    if settling is not None:
        settle = as_table(settling, "fig9_settling")
    if curves is None and settle is None:
        raise MissingArtifactError("Fig. 9 needs fig9.csv and/or fig9_settling.csv")
    fig = _new_figure(PAPER_WIDTH_IN, 6.4)
    # two sub-figures, so that the legend beside a) and the colour bar of c) get their own room
    top, bottom = fig.subfigures(2, 1, height_ratios=[1.0, 1.0])
    _fig9a(top.subplots(), curves)
    ax_b, ax_c = bottom.subplots(1, 2, gridspec_kw={"width_ratios": [1.0, 1.1]})
    parts = settling_parts(settle) if settle is not None and settle.nrows else None
    _fig9b(ax_b, parts)
    _fig9c(bottom, ax_c, parts)
    return fig


#: Luminance ramps of two colour-blind-distinguishable hues for the two sweeps of Fig. 9a.
_RAMPS = {"r_hat": ("#9ecae1", "#4a98c9", "#1764ab", "#08306b"),
          "gamma_hat": ("#fdae6b", "#f3701b", "#c54102", "#7f2704")}


def _ramp(sweep: str, i: int, n: int) -> str:
    ramp = _RAMPS[sweep]
    return ramp[min(int(round(i * (len(ramp) - 1) / max(n - 1, 1))), len(ramp) - 1)]


def _fig9a(ax, table: Table | None) -> None:
    ax.set_title(rf"a)  $\rho_{{\mathrm{{max}}}}$ vs time ($\hat\sigma$ = {FIG9_SIGMA_HAT:g})",
                 loc="left")
    if table is None or table.nrows == 0:
        _note(ax, "fig9.csv missing")
        return
    optimum_drawn = False
    for sweep, column, symbol in _SWEEPS:
        rows = table.where(sweep=sweep)
        other = "gamma_hat_rad" if column == "r_hat" else "r_hat"
        values = rows.unique(column)
        offsets = [v for v in values if abs(v) > 1e-12]
        for value in values:
            line = rows.where(**{column: value}).sorted_by("k")
            keep = _finite(line["t_s"], line["rho_max_m"]) & (line["rho_max_m"] > 0)
            if abs(value) < 1e-12 and np.all(np.abs(line[other]) < 1e-12):
                if optimum_drawn:
                    continue  # the optimum appears in both sweeps
                optimum_drawn = True
                label = r"$\hat r = \hat\gamma = 0$ (optimal)"
                style = {"color": "black", "linestyle": "-", "linewidth": 1.8, "zorder": 4}
            else:
                label = f"{symbol} = {_offset_text(sweep, value)}"
                style = {"color": _ramp(sweep, offsets.index(value), len(offsets)),
                         "linestyle": "-" if sweep == "r_hat" else "--"}
            ax.plot(line["t_s"][keep], line["rho_max_m"][keep], label=label, **style)
    ax.axhline(SETTLING_THRESHOLD_M, color="#666666", linestyle=":", linewidth=1.0)
    ax.annotate(f"{SETTLING_THRESHOLD_M:g} m", (1.0, SETTLING_THRESHOLD_M), xycoords=("axes fraction", "data"),
                xytext=(-2, 2), textcoords="offset points", ha="right", va="bottom",
                fontsize=7.5, color="#444444")
    ax.set_yscale("log")
    ax.yaxis.set_major_locator(LogLocator(base=10, subs=(1.0, 2.0, 5.0)))
    ax.yaxis.set_major_formatter(FuncFormatter(lambda v, _pos: f"{v:g}"))
    ax.set_ylabel(r"$\rho_{\mathrm{max}}$ [m]")
    times = table["t_s"][np.isfinite(table["t_s"]) & (table["t_s"] > 0)]
    if times.size and times.max() / times.min() > 50:
        # a long horizon: a log time axis shows the settling (seconds) and the tail (minutes)
        ax.set_xscale("log")
        ax.set_xlim(times.min(), times.max())
        ax.xaxis.set_major_formatter(FuncFormatter(lambda v, _pos: f"{v:g}"))
        ax.set_xlabel(r"$t$ [s] (log scale)")
    else:
        ax.set_xlim(0, float(times.max()) if times.size else 1.0)
        ax.set_xlabel(r"$t$ [s]")
    # beside the panel: inside, it would cover the steep early part of some curve
    ax.legend(loc="center left", bbox_to_anchor=(1.01, 0.5), ncol=1, fontsize=7,
              handlelength=2.2, frameon=False)


PAPER_SETTLING_S = FIG9_SETTLING_WINDOW_S  # the paper's Fig. 9b: settled within 5-25 s


def _settled_times(rows: Table) -> np.ndarray:
    return np.where(rows["settled"] > 0.5, rows["settling_time_s"], np.nan)


def _fig9b(ax, parts) -> None:
    ax.set_title(rf"b)  settling time to $\rho_{{\mathrm{{max}}}}$ < {SETTLING_THRESHOLD_M:g} m",
                 loc="left")
    if parts is None:
        _note(ax, "fig9_settling.csv missing")
        return
    r_rows, g_rows, _grid_rows, derived = parts
    if r_rows.nrows == 0 and g_rows.nrows == 0:
        _note(ax, "fig9_settling.csv has no sweep rows")
        return
    ax.axhspan(*PAPER_SETTLING_S, color="#bbbbbb", alpha=0.25, linewidth=0,
               label=f"paper: {PAPER_SETTLING_S[0]:g}–{PAPER_SETTLING_S[1]:g} s")
    highest = []
    lines = ((r_rows, "r_hat", r"vs $\hat r$ ($\hat\gamma$ = 0)", OKABE_ITO["blue"], "-", "o"),
             (g_rows, "gamma_hat_rad", r"vs $\hat\gamma$ [rad] ($\hat r$ = 0)",
              OKABE_ITO["vermillion"], "--", "s"))
    unsettled = []  # (offsets, colour) of the configurations that never settle
    for rows, column, label, colour, dash, marker in lines:
        if rows.nrows == 0:
            continue
        time = _settled_times(rows)
        ax.plot(rows[column], time, color=colour, linestyle=dash, marker=marker,
                markersize=3.5, label=label)
        highest.append(float(np.nanmax(time)) if np.isfinite(time).any() else 0.0)
        if not np.isfinite(time).all():
            unsettled.append((rows[column][~np.isfinite(time)], colour))
    top = max(max(highest, default=0.0), PAPER_SETTLING_S[1]) * 1.12
    for offsets, colour in unsettled:  # in a row along the top, in the colour of the sweep
        ax.plot(offsets, np.full(len(offsets), top), linestyle="none", marker="x",
                color=colour, markersize=5, clip_on=False)
    if unsettled:
        ax.plot([], [], linestyle="none", marker="x", color="#444444", markersize=5,
                label="not settled (at the top)")
    ax.set_ylim(0, top * 1.04)
    ax.set_xlim(left=0)
    ax.set_xlabel(r"offset: $\hat r$, or $\hat\gamma$ [rad]")
    ax.set_ylabel("settling time [s]")
    ax.legend(loc="lower right", fontsize=7, title="from the grid's axes" if derived else None)


def _fig9c(fig, ax, parts) -> None:
    ax.set_title(r"c)  $\hat r \times \hat\gamma$ grid (beyond the paper)", loc="left")
    if parts is None:
        _note(ax, "fig9_settling.csv missing")
        return
    table = parts[2]
    if table.nrows == 0:
        _note(ax, "fig9_settling.csv has no grid rows")
        return
    time = _settled_times(table)
    table = Table(dict(table, _time=time), name=table.name, meta=table.meta)
    grid = _grid(table, "r_hat", "gamma_hat_rad", "_time")
    unsettled = ~(table["settled"] > 0.5)
    finite = time[np.isfinite(time)]
    vmin = float(np.min(finite)) if finite.size else 0.0
    vmax = float(np.max(finite)) if finite.size else 1.0
    if vmax <= vmin:
        vmax = vmin + 1.0
    if grid is not None:
        X, Y, Z = grid
        mesh = ax.pcolormesh(_edges(X[0]), _edges(Y[:, 0]), np.ma.masked_invalid(Z),
                             cmap="cividis", vmin=vmin, vmax=vmax, shading="flat")
        levels = [v for v in (5, 10, 15, 20, 25, 30, 40, 50) if vmin < v < vmax]
        if levels and min(Z.shape) >= 2 and np.isfinite(Z).sum() >= 4:
            contours = ax.contour(X, Y, Z, levels=levels, colors="white", linewidths=0.7)
            ax.clabel(contours, fmt="%g s", fontsize=7, inline=True)
    else:
        mesh = ax.scatter(table["r_hat"], table["gamma_hat_rad"], c=time, cmap="cividis",
                          vmin=vmin, vmax=vmax, s=60, marker="s")
    if unsettled.any():
        ax.plot(table["r_hat"][unsettled], table["gamma_hat_rad"][unsettled], linestyle="none",
                marker="x", color=OKABE_ITO["vermillion"], markersize=6,
                label="not settled")
        # lower right (large r̂, γ̂ = 0): the corner least likely to hold an unsettled cell
        ax.legend(loc="lower right", fontsize=7)
    ax.grid(False)
    ax.set_xlabel(r"$\hat r$")
    ax.set_ylabel(r"$\hat\gamma$ [rad]")
    extent = float(np.nanmax(table["gamma_hat_rad"]) - np.nanmin(table["gamma_hat_rad"]))
    _pi_axis(ax.yaxis, _gamma_step(extent))
    fig.colorbar(mesh, ax=ax, label="settling time [s]", pad=0.02)


# -- Fig. 10 ------------------------------------------------------------------------------------
@_styled
def fig10(source: Any) -> Figure:
    """Fig. 10: η̂_k vs t̂ for the moving target; rows σ̂ (a, b, c), columns policies, one line
    per desired separation γ_des."""
    table = as_table(source, "fig10")
    sigmas = table.unique("sigma_hat")
    policies = _ordered(table.unique("policy"), POLICY_ORDER)
    nrows, ncols = max(len(sigmas), 1), max(len(policies), 1)
    fig = _new_figure(PAPER_WIDTH_IN, 0.5 + 1.85 * nrows)
    axes = fig.subplots(nrows, ncols, sharex=True, sharey=True, squeeze=False)
    separations = table.unique("separation_deg")
    t_max = float(np.nanmax(table["t_hat"])) if table.nrows else 1.0
    for r, sigma in enumerate(sigmas):
        for c, policy in enumerate(policies):
            ax = axes[r, c]
            rows = table.where(sigma_hat=sigma, policy=policy)
            for i, sep in enumerate(separations):
                line = rows.where(separation_deg=sep).sorted_by("k")
                if line.nrows:
                    ax.plot(line["t_hat"], line["eta_hat"],
                            label=rf"$\gamma_{{\mathrm{{des}}}}$ = {sep:g}°", **_series(i),
                            **_marks(i, len(separations), line.nrows))
            ax.axvline(FIG10_THREE_ORBITS_T_HAT, color="#999999", linestyle=":", linewidth=0.9)
            if r == 0:
                ax.set_title(POLICY_LABELS.get(policy, policy), loc="center")
            if r == nrows - 1:
                ax.set_xlabel(r"$\hat t$")
        axes[r, 0].set_ylabel(f"{chr(ord('a') + r)})  {_sigma_label(sigma)}\n" r"$\hat\eta_k$")
    for ax in axes.flat:
        ax.set_ylim(-0.03, 1.05)
        ax.set_xlim(0, t_max)
        _pi_axis(ax.xaxis, 2 * math.pi if t_max > 3 * math.pi else math.pi)
    if len(sigmas) and len(policies):
        handles, labels = axes[0, 0].get_legend_handles_labels()
        handles.append(Line2D([], [], color="#999999", linestyle=":", linewidth=0.9))
        labels.append(rf"$\hat t = {2 * FIG10_ORBITS}\pi$ ({FIG10_ORBITS} orbits)")
        axes[min(1, nrows - 1), -1].legend(handles, labels, loc="center left",
                                           bbox_to_anchor=(1.03, 0.5))
    else:
        _note(axes[0, 0], "fig10.csv has no rows")
    return fig


# -- Fig. 11 ------------------------------------------------------------------------------------
@_styled
def fig11(source: Any) -> Figure:
    """Fig. 11: a) η̂_450 vs σ̂ (semilog x), b) 1 − η̂_450 (log-log); colour = policy, line style
    = desired separation."""
    table = as_table(source, "fig11")
    policies = _ordered(table.unique("policy"), POLICY_ORDER)
    separations = table.unique("separation_deg")[::-1]  # 90° first (solid)
    dashes = ("-", "--", "-.", ":")
    fig = _new_figure(PAPER_WIDTH_IN, 3.6)
    grid = fig.add_gridspec(2, 2, height_ratios=[30, 1])
    ax_a, ax_b = fig.add_subplot(grid[0, 0]), fig.add_subplot(grid[0, 1])
    ax_legend = fig.add_subplot(grid[1, :])  # holds the legend under both panels
    ax_legend.axis("off")
    hidden = 0
    for p_index, policy in enumerate(policies):
        for j, sep in enumerate(separations):
            line = table.where(policy=policy, separation_deg=sep).sorted_by("sigma_hat")
            if not line.nrows:
                continue
            style = dict(color=POLICY_COLOURS.get(policy, "black"),
                         linestyle=dashes[j % len(dashes)],
                         **_marks(p_index, len(policies), line.nrows))
            style["marker"] = ("o", "s", "^", "D")[p_index % 4]
            if j:  # hollow markers for the second separation
                style["markerfacecolor"] = "white"
            label = rf"{POLICY_LABELS.get(policy, policy)}, $\gamma_{{\mathrm{{des}}}}$ = {sep:g}°"
            s, eta = line["sigma_hat"], line["eta_hat"]
            keep = _finite(s, eta) & (s > 0)
            ax_a.plot(s[keep], eta[keep], label=label, **style)
            error = 1.0 - eta
            positive = keep & (error > 0)
            hidden += int(np.count_nonzero(keep & ~positive))
            # gaps (nan), not straight lines, where 1 − η̂ ≤ 0 cannot be shown on a log axis
            ax_b.plot(s[keep], np.where(positive, error, np.nan)[keep], label=label, **style)
    for ax in (ax_a, ax_b):
        ax.set_xscale("log")
        ax.axvline(FIG11_SIGMA_SPLIT, color="#999999", linestyle=":", linewidth=0.9)
        ax.set_xlabel(r"$\hat\sigma$")
    ax_b.set_yscale("log")
    ax_a.set_ylabel(r"$\hat\eta_{450}$")
    ax_b.set_ylabel(r"$1 - \hat\eta_{450}$")
    ax_a.set_ylim(top=1.02)
    ax_a.set_title("a)  final information cost", loc="left")
    ax_b.set_title("b)  information error (log)", loc="left")
    # 1 − η̂ ≤ 0 has no place on a log axis, and just before η̂ crosses 1 the error plunges
    # towards 0: both are the closed loop dipping inside r_min, not an error that vanishes. Say
    # so under the panel (where no curve is covered) and keep the axis above 1e-4.
    finite_errors = [ln.get_ydata() for ln in ax_b.get_lines()]
    values = np.concatenate([np.asarray(v, dtype=float) for v in finite_errors]) \
        if finite_errors else np.array([])
    values = values[np.isfinite(values) & (values > 0)]
    if values.size:
        ax_b.set_ylim(bottom=max(1e-4, float(values.min()) * 0.8))
    if hidden:
        ax_b.set_xlabel(r"$\hat\sigma$" + f"\n{hidden} point(s) with " + r"$\hat\eta \geq 1$"
                        + " omitted; a curve plunging down\nmarks " + r"$\hat\eta$"
                        + " crossing 1 (the loop dips inside " + r"$r_{\min}$" + "),\nnot a "
                        "vanishing error", fontsize=7.5)
    if table.nrows:  # below both panels, where it cannot cover a curve
        handles, labels = ax_a.get_legend_handles_labels()  # column-major: one column a policy
        ax_legend.legend(handles, labels, loc="upper center", bbox_to_anchor=(0.5, 1.0),
                         ncol=max(len(policies), 1),
                         fontsize=7.5, handlelength=2.4, frameon=False)
    else:
        _note(ax_a, "fig11.csv has no rows")
    return fig


def info(source: Any) -> Figure:
    """μ_info against the best μ_gvf / μ_gvf_rad separation: η̂_450 vs σ̂ per scenario (a–c) and
    the margin info − best (d)."""
    if isinstance(source, dict) and "info_dominance" in source:
        source = source["info_dominance"]
    table = as_table(source, "info_dominance")
    scenarios = [s for s in ("table1", "fast_target", "crosswind") if s in table.unique("scenario")]
    titles = {"table1": "Table 1 scenario", "fast_target": "fast target (15 m/s)",
              "crosswind": "10 m/s crosswind"}
    fig = _new_figure(PAPER_WIDTH_IN, 5.4)
    grid = fig.add_gridspec(2, 2)
    axes = [fig.add_subplot(grid[i // 2, i % 2]) for i in range(4)]
    letters = "abc"
    for index, scenario in enumerate(scenarios[:3]):
        ax = axes[index]
        rows = table.where(scenario=scenario).sorted_by("sigma_hat")
        s = rows["sigma_hat"]
        for j, (column, policy) in enumerate((("eta_hat_best_gvf", "gvf"),
                                              ("eta_hat_best_gvf_rad", "gvf_rad"),
                                              ("eta_hat_info", "info"))):
            label = (POLICY_LABELS[policy] + (" (best $\\gamma_{\\mathrm{des}}$)"
                                               if policy != "info" else ""))
            ax.plot(s, rows[column], color=POLICY_COLOURS[policy],
                    linestyle=("--", "-.", "-")[j], marker=("s", "^", "o")[j], markersize=3,
                    markevery=max(rows.nrows // 10, 1), label=label)
        ax.set_xscale("log")
        ax.set_xlabel(r"$\hat\sigma$")
        ax.set_ylabel(r"$\hat\eta_{450}$")
        ax.set_title(f"{letters[index]})  {titles.get(scenario, scenario)}", loc="left")
        if index == 0:
            ax.legend(loc="lower right")
    ax = axes[3]
    for j, scenario in enumerate(scenarios):
        rows = table.where(scenario=scenario).sorted_by("sigma_hat")
        ax.plot(rows["sigma_hat"], rows["info_margin"], color=SERIES_COLOURS[j + 1],
                linestyle=SERIES_DASHES[j], label=titles.get(scenario, scenario))
    ax.axhline(0.0, color="#555555", linewidth=0.9)
    ax.set_xscale("log")
    ax.set_xlabel(r"$\hat\sigma$")
    ax.set_ylabel(r"$\hat\eta^{\mathrm{info}}_{450} - \hat\eta^{\mathrm{best}}_{450}$")
    ax.set_title("d)  margin: info − best", loc="left")
    if scenarios:
        ax.legend(loc="upper right", fontsize=7)
    else:
        _note(axes[0], "info_dominance.csv has no rows")
    return fig


# -- registry, saving ---------------------------------------------------------------------------
_FUNCTIONS: dict[str, Callable[..., Figure]] = {
    "fig3": fig3, "table1": table1, "fig5": fig5, "fig6": fig6, "fig7": fig7, "fig8": fig8,
    "fig9": fig9, "fig10": fig10, "fig11": fig11, "info": info,
}
#: figure name -> (function, the artifacts it draws; any one present is enough), in the order
#: of :data:`standoff.tables.FIGURE_ARTIFACTS`.
FIGURES: dict[str, tuple[Callable[..., Figure], tuple[str, ...]]] = {
    name: (_FUNCTIONS[name], sources) for name, sources in FIGURE_ARTIFACTS.items()}


def save_figure(fig: Figure, directory: str | os.PathLike, name: str,
                formats: Sequence[str] = ("png", "svg"), dpi: int = DPI) -> list[Path]:
    """Write ``DIR/<name>.png`` and ``DIR/<name>.svg`` (each to a temporary name first, then
    renamed, so a reader never sees half a file). Returns the paths written."""
    directory = Path(directory)
    directory.mkdir(parents=True, exist_ok=True)
    written = []
    with rc_context(STYLE):
        for fmt in formats:
            path = directory / f"{name}.{fmt}"
            temporary = directory / f".{name}.{fmt}.tmp-{os.getpid()}"
            metadata = {"Date": None} if fmt == "svg" else None
            try:
                fig.savefig(temporary, format=fmt, dpi=dpi, metadata=metadata,
                            facecolor="white")
                os.replace(temporary, path)
            finally:
                if temporary.exists():
                    temporary.unlink()
            written.append(path)
    return written


def render(name: str, source: Any, directory: str | os.PathLike | None = None) -> Figure:
    """Build figure ``name`` from ``source``; if ``directory`` is given also save it there."""
    if name not in FIGURES:
        raise KeyError(f"unknown figure '{name}' (known: {', '.join(FIGURES)})")
    fig = FIGURES[name][0](source)
    if directory is not None:
        save_figure(fig, directory, name)
    return fig


# -- sweeps (standoff sweep / standoff.sweep) -----------------------------------------------------

def _sweep_columns(results) -> dict[str, np.ndarray]:
    """Columns of a sweep table: a results.csv path or folder, a dict of columns, a DataFrame."""
    if isinstance(results, (str, os.PathLike)):
        path = Path(results)
        if path.is_dir():
            path = path / "results.csv"
        data = np.genfromtxt(path, delimiter=",", names=True, dtype=None, encoding="utf-8",
                             deletechars="", autostrip=True)
        return {name: np.atleast_1d(data[name]) for name in data.dtype.names}
    if hasattr(results, "to_dict") and hasattr(results, "columns"):  # pandas
        return {name: np.asarray(results[name]) for name in results.columns}
    return {name: np.asarray(values) for name, values in results.items()}


def _ok_rows(columns: dict[str, np.ndarray], metric: str, axes: Sequence[str]) -> np.ndarray:
    for name in (metric, *axes):
        if name not in columns:
            raise KeyError(f"{name!r} is not a column of the sweep; columns: "
                           f"{', '.join(columns)}")
    return np.asarray(columns["status"]).astype(str) == "ok" if "status" in columns else \
        np.ones(len(columns[metric]), dtype=bool)


def _is_number(values: np.ndarray) -> bool:
    return np.issubdtype(np.asarray(values).dtype, np.number)


def sweep_line(results, metric: str, axis: str, by: str | None = None,
               log_x: bool | None = None, log_y: bool = False) -> Figure:
    """``metric`` against ``axis``, one line per value of ``by`` (e.g. "policy.name"). Any other
    swept key must be fixed in ``results`` (select its rows first); otherwise a ValueError says
    that ``axis`` repeats. ``results``: a sweep folder or its results.csv, or standoff.sweep()'s
    output (dict of columns or DataFrame). Failed cases are left out."""
    columns = _sweep_columns(results)
    rows = _ok_rows(columns, metric, [axis] + ([by] if by else []))
    groups = [None] if by is None else list(dict.fromkeys(np.asarray(columns[by])[rows].tolist()))
    x_all = np.asarray(columns[axis])[rows]
    if log_x is None:
        log_x = _is_number(x_all) and np.all(x_all > 0) and x_all.max() / x_all.min() >= 100
    with rc_context(STYLE):
        fig = _new_figure(5.5, 3.6)
        ax = fig.add_subplot(1, 1, 1)
        for number, group in enumerate(groups):
            mask = rows.copy()
            if by is not None:
                mask &= np.asarray(columns[by]) == group
            x = np.asarray(columns[axis])[mask]
            y = np.asarray(columns[metric], dtype=float)[mask]
            if len(np.unique(x)) != len(x):
                raise ValueError(f"{axis!r} repeats within {by or 'the table'} = {group!r}: "
                                 "another axis still varies; select one value of it first")
            order = np.argsort(x) if _is_number(x) else np.arange(len(x))
            label = None if group is None else POLICY_LABELS.get(str(group), str(group))
            ax.plot(x[order], y[order], color=SERIES_COLOURS[number % len(SERIES_COLOURS)],
                    linestyle=SERIES_DASHES[number % len(SERIES_DASHES)], marker="o",
                    markersize=2.5, label=label)
        if log_x:
            ax.set_xscale("log")
        if log_y:
            ax.set_yscale("log")
        ax.set_xlabel(axis)
        ax.set_ylabel(metric)
        ax.grid(True, alpha=0.3)
        if by is not None:
            ax.legend(title=by, fontsize=8)
    return fig


def sweep_heatmap(results, metric: str, x: str, y: str, log_x: bool | None = None,
                  log_y: bool | None = None) -> Figure:
    """``metric`` over the (x, y) grid of two numeric axes as a heat map (other axes fixed)."""
    columns = _sweep_columns(results)
    rows = _ok_rows(columns, metric, [x, y])
    xs = np.asarray(columns[x], dtype=float)
    ys = np.asarray(columns[y], dtype=float)
    values = np.asarray(columns[metric], dtype=float)
    x_values = np.unique(xs)
    y_values = np.unique(ys)
    grid = np.full((len(y_values), len(x_values)), np.nan)
    seen = np.zeros_like(grid, dtype=bool)
    for xv, yv, value, ok in zip(xs, ys, values, rows):
        i, j = np.searchsorted(y_values, yv), np.searchsorted(x_values, xv)
        if seen[i, j]:
            raise ValueError(f"({x}, {y}) = ({xv}, {yv}) repeats: another axis still varies; "
                             "select one value of it first")
        seen[i, j] = True
        grid[i, j] = value if ok else np.nan
    def edges(centres: np.ndarray, log: bool) -> np.ndarray:
        c = np.log10(centres) if log else centres
        if len(c) == 1:
            e = np.array([c[0] - 0.5, c[0] + 0.5])
        else:
            mid = (c[1:] + c[:-1]) / 2
            e = np.concatenate([[2 * c[0] - mid[0]], mid, [2 * c[-1] - mid[-1]]])
        return 10 ** e if log else e
    auto = lambda v: bool(np.all(v > 0) and v.max() / v.min() >= 100)  # noqa: E731
    log_x = auto(x_values) if log_x is None else log_x
    log_y = auto(y_values) if log_y is None else log_y
    with rc_context(STYLE):
        fig = _new_figure(5.5, 4.0)
        ax = fig.add_subplot(1, 1, 1)
        mesh = ax.pcolormesh(edges(x_values, log_x), edges(y_values, log_y),
                             np.ma.masked_invalid(grid), cmap="viridis", shading="flat")
        fig.colorbar(mesh, ax=ax, label=metric)
        if log_x:
            ax.set_xscale("log")
        if log_y:
            ax.set_yscale("log")
        ax.set_xlabel(x)
        ax.set_ylabel(y)
    return fig
