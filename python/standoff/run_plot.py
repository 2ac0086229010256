"""The plot of one run: what ``standoff simulate --plot`` and ``standoff plot RUN_DIR`` draw.

One figure, five panels:

(a) ground tracks of the aircraft, the target's path, the standoff circle about the target's
    start, and the position CRLB as 1-sigma error ellipses centred on the target at a few
    epochs, magnified by a stated factor (the bound is metres, the tracks hundreds of metres);
(b) the horizontal range of each aircraft against the standoff r_des;
(c) the phase separation gamma against gamma_des (two aircraft);
(d) eta_hat = det J / det J_ideal;
(e) rho_max, the largest 1-sigma position error (log scale);
(f) with run.json's ``summary.flight_cost`` (docs/flight-cost.md): the cost of flying, each
    aircraft's electrical power against time when it has a power model (its mean and energy in
    the legend), else its airspeed with the turn and speed effort in the legend.

Everything is drawn from the columns of ``trajectory.csv`` and ``information.csv`` (the ellipses
from ``p_xx_m2``, ``p_xy_m2``, ``p_yy_m2``), so a simulate folder renders without the compiled
library::

    from standoff import run_plot
    fig = run_plot.plot_run_directory("out/gvf")                        # a simulate folder
    fig = run_plot.plot_run(trajectory, history, scenario)              # standoff objects
    run_plot.save_run_plot("out/gvf")                                   # run.png + run.svg
"""
from __future__ import annotations

import math
import os
from pathlib import Path
from typing import Any, Mapping, Sequence

import numpy as np
from matplotlib.figure import Figure
from matplotlib.patches import Circle, Ellipse
from matplotlib.ticker import FuncFormatter, LogLocator

from .figures import OKABE_ITO, SERIES_COLOURS, _new_figure, _styled, save_figure
from .tables import read_csv, read_run_json

__all__ = ["RUN_PLOT_NAME", "electrical_power_w", "ellipse_epochs", "ellipse_scale",
           "is_run_directory", "plot_run", "plot_run_columns", "plot_run_directory",
           "save_run_plot"]

#: The file stem the run plot is saved under (run.png, run.svg).
RUN_PLOT_NAME = "run"
_RUN_FILES = ("run.json", "trajectory.csv", "information.csv")
_TARGET = OKABE_ITO["vermillion"]


def is_run_directory(directory: str | os.PathLike) -> bool:
    """True when ``directory`` holds the tables of ``standoff simulate`` (not ``--summary-only``)."""
    directory = Path(directory)
    return all((directory / name).is_file() for name in _RUN_FILES)


def ellipse_epochs(count: int, epochs: int = 4) -> list[int]:
    """Row indices of ``information.csv`` (0-based) at which ellipses are drawn: ``epochs``
    indices spread geometrically from 5 % of the run to its end, so both the early, large bound
    and the settled one show."""
    if count <= 0:
        return []
    first = max(0, int(round(0.05 * count)) - 1)
    picks = np.unique(np.round(np.geomspace(first + 1, count, num=min(epochs, count))) - 1)
    return [int(p) for p in picks]


def _nice(value: float) -> float:
    """The largest of 1, 2, 5 x 10^n not above ``value`` (>= 1)."""
    if not (value > 1.0) or not math.isfinite(value):
        return 1.0
    exponent = math.floor(math.log10(value))
    for mantissa in (5.0, 2.0, 1.0):
        candidate = mantissa * 10.0 ** exponent
        if candidate <= value:
            return candidate
    return 10.0 ** exponent


def ellipse_scale(largest_semi_axis_m: float, extent_m: float) -> float:
    """Magnification of the ellipses: a round number (1, 2, 5 x 10^n, at least 1) that makes the
    largest 1-sigma semi-axis about 8 % of the track's extent."""
    if not (largest_semi_axis_m > 0.0 and math.isfinite(largest_semi_axis_m)):
        return 1.0
    return _nice(0.08 * extent_m / largest_semi_axis_m)


def _ellipse(pxx: float, pxy: float, pyy: float):
    """(semi-axis major, semi-axis minor, angle in degrees) of the 1-sigma ellipse."""
    values, vectors = np.linalg.eigh(np.array([[pxx, pxy], [pxy, pyy]]))
    values = np.clip(values, 0.0, None)
    angle = math.degrees(math.atan2(vectors[1, 1], vectors[0, 1]))
    return math.sqrt(values[1]), math.sqrt(values[0]), angle


def _count(columns: Mapping[str, Any]) -> int:
    n = 0
    while f"x{n + 1}_m" in columns:
        n += 1
    return n


#: Standard gravity, m/s^2 (the C++ library's standard_gravity_mps2).
_G = 9.80665


def electrical_power_w(speed_mps, turn_rate_radps, step_s: float,
                       power: Mapping[str, float]) -> np.ndarray:
    """Electrical power of each flown step k = 0..K-1 of one aircraft (rows 0..K of its
    ``speed{i}_mps`` and ``turn_rate{i}_radps``; the last row is not flown), from its
    ``[[aircraft]] power`` table: the drag polar in the coordinated turn,
    n = sqrt(1 + (V w / g)^2), plus the kinetic energy of a rise in airspeed spread over its step
    (no regeneration), divided by the propulsive efficiency (docs/flight-cost.md). A second
    implementation of standoff/flight_cost.hpp: the mean of this is run.json's mean_power_w."""
    u = np.asarray(speed_mps, dtype=float)[:-1]
    w = np.asarray(turn_rate_radps, dtype=float)[:-1]
    rho, area = float(power["air_density_kgpm3"]), float(power["wing_area_m2"])
    weight = float(power["mass_kg"]) * _G
    n2 = 1.0 + (u * w / _G) ** 2
    parasitic = 0.5 * rho * u ** 3 * area * float(power["cd0"])
    induced = 2.0 * n2 * weight ** 2 / (rho * u * area * math.pi *
                                        float(power["oswald_efficiency"]) *
                                        float(power["aspect_ratio"]))
    rise = np.zeros_like(u)
    rise[1:] = np.maximum(0.0, 0.5 * float(power["mass_kg"]) * (u[1:] ** 2 - u[:-1] ** 2))
    return (parasitic + induced + rise / step_s) / float(power["propulsive_efficiency"])


def came_inside(closest_range_m: float, minimum_standoff_m: float) -> bool:
    """True when a closest range is below the minimum standoff, by any amount: the one
    definition of standoff's C++ ``comes_inside_standoff`` (simulate's warning, recommend)."""
    return closest_range_m < minimum_standoff_m


@_styled
def plot_run_columns(trajectory: Mapping[str, Any], information: Mapping[str, Any], *,
                     standoff_m: float, separation_deg: float | None = None,
                     title: str | None = None, epochs: int = 4,
                     minimum_standoff_m: float | None = None,
                     flight_cost: Sequence[Mapping[str, Any]] | None = None,
                     power_models: Sequence[Mapping[str, float] | None] | None = None) -> Figure:
    """The run plot from the columns of trajectory.csv and information.csv (dicts of arrays).

    ``minimum_standoff_m`` (default ``standoff_m``) is the range no aircraft may come inside
    (``policy.minimum_standoff_m``); panel (b) marks an aircraft whose closest range is below it,
    by any amount -- the definition ``standoff simulate`` warns by and ``standoff recommend``
    ranks by (``came_inside``). ``flight_cost`` (run.json's ``summary.flight_cost``) adds
    panel (f); ``power_models`` (each aircraft's ``power`` table or None) draws its power."""
    traj = {k: np.asarray(v) for k, v in trajectory.items()}
    info = {k: np.asarray(v) for k, v in information.items()}
    aircraft = _count(traj)
    if aircraft == 0:
        raise ValueError("trajectory: no x1_m column (not the columns of trajectory.csv)")
    t = traj["t_s"]
    xs = np.concatenate([traj[f"x{i + 1}_m"] for i in range(aircraft)] + [traj["target_x_m"]])
    ys = np.concatenate([traj[f"y{i + 1}_m"] for i in range(aircraft)] + [traj["target_y_m"]])
    wide = float(np.ptp(xs)) > 1.8 * max(float(np.ptp(ys)), 1e-9)
    cost = list(flight_cost) if flight_cost else []
    ax_cost = None
    if wide:  # a long track (a moving target): the map across the top, the criteria below
        fig = _new_figure(11.0, 9.0 if cost else 7.2)
        grid = fig.add_gridspec(4 if cost else 3, 2)
        ax_map = fig.add_subplot(grid[0, :])
        ax_range = fig.add_subplot(grid[1, 0])
        ax_gamma = fig.add_subplot(grid[1, 1], sharex=ax_range)
        ax_eta = fig.add_subplot(grid[2, 0], sharex=ax_range)
        ax_rho = fig.add_subplot(grid[2, 1], sharex=ax_range)
        unlabelled = (ax_range, ax_gamma)
        if cost:
            ax_cost = fig.add_subplot(grid[3, :], sharex=ax_range)
            unlabelled = (ax_range, ax_gamma, ax_eta, ax_rho)
    else:
        fig = _new_figure(11.0, 8.0 if cost else 6.6)
        grid = fig.add_gridspec(5 if cost else 4, 2, width_ratios=(1.25, 1.0))
        ax_map = fig.add_subplot(grid[:, 0])
        ax_range = fig.add_subplot(grid[0, 1])
        ax_gamma = fig.add_subplot(grid[1, 1], sharex=ax_range)
        ax_eta = fig.add_subplot(grid[2, 1], sharex=ax_range)
        ax_rho = fig.add_subplot(grid[3, 1], sharex=ax_range)
        unlabelled = (ax_range, ax_gamma, ax_eta)
        if cost:
            ax_cost = fig.add_subplot(grid[4, 1], sharex=ax_range)
            unlabelled = (ax_range, ax_gamma, ax_eta, ax_rho)

    # (a) tracks, target, standoff circle, ellipses
    colours = [SERIES_COLOURS[(i + 1) % len(SERIES_COLOURS)] for i in range(aircraft)]
    for i in range(aircraft):
        x, y = traj[f"x{i + 1}_m"], traj[f"y{i + 1}_m"]
        ax_map.plot(x, y, color=colours[i], lw=1.0, label=f"aircraft {i + 1}")
        ax_map.plot(x[0], y[0], "o", color=colours[i], ms=5)
        # With [terrain]: where the ground hid the target from this aircraft (occluded{i}).
        column = f"occluded{i + 1}"
        if column in traj:
            hidden = np.asarray(traj[column], dtype=float) > 0.5
            if hidden.any():
                ax_map.plot(np.asarray(x)[hidden], np.asarray(y)[hidden], ".", color="#555555",
                            ms=2.5, zorder=3,
                            label="target behind the terrain" if i == 0 or not any(
                                np.asarray(traj[f"occluded{j + 1}"], dtype=float).max() > 0.5
                                for j in range(i)) else None)
    tx, ty = traj["target_x_m"], traj["target_y_m"]
    ax_map.plot(tx, ty, color=_TARGET, lw=2.0, label="target path")
    ax_map.plot(tx[0], ty[0], "x", color=_TARGET, ms=8, mew=2, label="target at t = 0")
    ax_map.add_patch(Circle((tx[0], ty[0]), standoff_m, fill=False, ls="--", lw=0.8,
                            color="#777777", label=f"standoff {standoff_m:g} m at t = 0"))
    extent = float(max(np.ptp(xs), np.ptp(ys), 2.0 * standoff_m))
    scale = 1.0
    picks: list[int] = []
    if all(c in info for c in ("p_xx_m2", "p_xy_m2", "p_yy_m2")):
        finite = np.isfinite(info["p_xx_m2"]) & np.isfinite(info["p_yy_m2"])
        picks = [p for p in ellipse_epochs(len(info["k"]), epochs) if finite[p]]
        if picks:
            largest = max(_ellipse(info["p_xx_m2"][p], info["p_xy_m2"][p],
                                   info["p_yy_m2"][p])[0] for p in picks)
            scale = ellipse_scale(largest, extent)
        for n, p in enumerate(picks):
            k = int(info["k"][p])
            major, minor, angle = _ellipse(info["p_xx_m2"][p], info["p_xy_m2"][p],
                                           info["p_yy_m2"][p])
            row = min(k, len(tx) - 1)
            shade = 0.35 + 0.65 * (n + 1) / len(picks)
            ax_map.add_patch(Ellipse((tx[row], ty[row]), 2 * scale * major, 2 * scale * minor,
                                     angle=angle, fill=False, lw=1.3, color="black",
                                     alpha=shade,
                                     label=(f"CRLB 1σ ellipse ×{scale:g} (t = "
                                            + ", ".join(f"{info['t_s'][q]:g}" for q in picks)
                                            + " s)") if n == 0 else None))
    ax_map.set_aspect("equal", adjustable="box" if wide else "datalim")
    ax_map.set_xlabel("x [m]")
    ax_map.set_ylabel("y [m]")
    ax_map.set_title("(a) ground tracks" + (f" — ellipses magnified ×{scale:g}" if picks else
                                            " — no finite CRLB to draw"))
    ax_map.legend(loc="upper left", fontsize=7, bbox_to_anchor=(1.0, 1.0) if wide else None)

    # (b) range against the standoff; with trajectory.csv's measured{i}, the fraction of epochs
    # k >= 1 each aircraft had the target in view (run.json's measured_fraction) in the legend,
    # and the rows out of view greyed, so that a sensor that loses the target shows here
    blind = []
    for i in range(aircraft):
        label = f"$r_{i + 1}$"
        column = f"measured{i + 1}"
        if column in traj and len(t) > 1:
            seen = np.asarray(traj[column], dtype=float)[1:] > 0.5
            fraction = float(np.mean(seen))
            label += f", in view {100.0 * fraction:.3g} %"
            if fraction < 1.0:
                blind.append(f"{i + 1}: {100.0 * fraction:.3g} %")
                hidden = np.concatenate(([False], ~seen))
                ax_range.plot(t[hidden], np.asarray(traj[f"r{i + 1}_m"])[hidden], ".",
                              color="#AAAAAA", ms=2.0, zorder=3)
        ax_range.plot(t, traj[f"r{i + 1}_m"], color=colours[i], lw=1.0, label=label)
    ax_range.axhline(standoff_m, color="#777777", ls="--", lw=0.8, label="$r_{des}$")
    minimum = standoff_m if minimum_standoff_m is None else float(minimum_standoff_m)
    if minimum != standoff_m:
        ax_range.axhline(minimum, color="#B00000", ls=":", lw=0.9, label="minimum standoff")
    inside = []
    for i in range(aircraft):
        r = np.asarray(traj[f"r{i + 1}_m"], dtype=float)
        closest = int(np.argmin(r))
        if came_inside(float(r[closest]), minimum):
            inside.append(f"{i + 1}: {minimum - r[closest]:.3g} m")
            ax_range.plot(t[closest], r[closest], "v", color="#B00000", ms=6)
    ax_range.set_ylabel("range [m]")
    ax_range.set_title("(b) horizontal range of each aircraft"
                       + (f" — inside the minimum {minimum:g} m (aircraft " + ", ".join(inside)
                          + ")" if inside else "")
                       + (" — target in view only (aircraft " + ", ".join(blind)
                          + " of the epochs; grey: out of view)" if blind else ""))
    ax_range.legend(loc="upper right", fontsize=7, ncol=aircraft + 1)

    # (c) gamma
    if "gamma_rad" in traj:
        ax_gamma.plot(t, np.degrees(traj["gamma_rad"]), color="black", lw=1.0, label="γ")
        if separation_deg is not None:
            ax_gamma.axhline(separation_deg, color="#777777", ls="--", lw=0.8,
                             label="$γ_{des}$")
        ax_gamma.legend(loc="upper right", fontsize=7)
    else:
        ax_gamma.text(0.5, 0.5, "γ is defined for two aircraft", transform=ax_gamma.transAxes,
                      ha="center", va="center", color="#555555")
    ax_gamma.set_ylabel("γ [deg]")
    ax_gamma.set_title("(c) phase separation γ = θ₂ − θ₁")

    # (d) eta_hat, (e) rho_max
    ax_eta.plot(info["t_s"], info["eta_hat"], color=OKABE_ITO["blue"], lw=1.2)
    ax_eta.set_ylabel("η̂")
    ax_eta.set_title("(d) η̂ = det J / det J_ideal")
    rho = np.where(np.isfinite(info["rho_max_m"]), info["rho_max_m"], np.nan)
    ax_rho.plot(info["t_s"], rho, color=OKABE_ITO["green"], lw=1.2)
    if np.any(rho > 0):
        ax_rho.set_yscale("log")
        ax_rho.yaxis.set_major_locator(LogLocator(subs=(1.0, 2.0, 5.0)))
        ax_rho.yaxis.set_major_formatter(FuncFormatter(lambda v, _pos: f"{v:g}"))
        ax_rho.yaxis.set_minor_formatter(FuncFormatter(lambda _v, _pos: ""))
    ax_rho.set_ylabel("ρ_max [m]")
    ax_rho.set_xlabel("t [s]" if ax_cost is None else "")
    if wide and ax_cost is None:
        ax_eta.set_xlabel("t [s]")
    ax_rho.set_title("(e) ρ_max: largest 1σ position error bound")

    # (f) the cost of flying: electrical power with a power model, else the airspeed
    if ax_cost is not None:
        step = float(t[1] - t[0]) if len(t) > 1 else 1.0
        models = list(power_models) if power_models else [None] * aircraft
        powered = any(m for m in models)
        for i in range(min(aircraft, len(cost))):
            entry = cost[i]
            speed, turn = traj[f"speed{i + 1}_mps"], traj[f"turn_rate{i + 1}_radps"]
            effort = (f"∫ω²dt {entry['turn_effort_rad2ps']:.3g} rad²/s, "
                      f"∫|du/dt|dt {entry['speed_effort_mps']:.3g} m/s")
            if i < len(models) and models[i] and "mean_power_w" in entry:
                watts = electrical_power_w(speed, turn, step, models[i])
                ax_cost.plot(t[:-1], watts, color=colours[i], lw=0.8, drawstyle="steps-post",
                             label=(f"aircraft {i + 1}: mean {entry['mean_power_w']:.4g} W, "
                                    f"{entry['energy_j'] / 1e3:.4g} kJ; {effort}"))
            else:
                axis = ax_cost.twinx() if powered else ax_cost
                axis.plot(t[:-1], np.asarray(speed)[:-1], color=colours[i], lw=0.8,
                          ls=":" if powered else "-", drawstyle="steps-post",
                          label=f"aircraft {i + 1} airspeed (no power model); {effort}")
                if powered:
                    axis.set_ylabel("u [m/s]")
        ax_cost.set_ylabel("P [W]" if powered else "u [m/s]")
        ax_cost.set_xlabel("t [s]")
        ax_cost.set_title("(f) cost of flying: electrical power of each aircraft"
                          if powered else "(f) cost of flying: airspeed (no power model)")
        ax_cost.legend(loc="upper right", fontsize=6)
    for ax in unlabelled:
        ax.tick_params(labelbottom=False)
    if title:
        fig.suptitle(title, x=0.01, ha="left", fontsize=10)
    return fig


def plot_run(trajectory: Any, history: Any, scenario: Any, *, title: str | None = None,
             epochs: int = 4) -> Figure:
    """The run plot from standoff objects: a ``Trajectory`` (``standoff.simulate``), its
    ``InformationHistory`` (``standoff.scenario_information``) and the ``Scenario``."""
    import standoff  # the compiled module, re-exported by the package
    resolved = scenario.to_dict()
    policy = resolved["policy"]
    columns = trajectory.columns(scenario.sensor.limits)
    information = standoff.information_columns(history, scenario.step_s,
                                               scenario.aircraft[0].nominal_speed_mps,
                                               policy["standoff_m"])
    return plot_run_columns(columns, information, standoff_m=policy["standoff_m"],
                            separation_deg=policy["separation_deg"],
                            title=title or f"policy {policy['name']}", epochs=epochs,
                            minimum_standoff_m=policy.get("minimum_standoff_m"))


def plot_run_directory(directory: str | os.PathLike, *, epochs: int = 4) -> Figure:
    """The run plot of a folder written by ``standoff simulate``."""
    directory = Path(directory)
    run = read_run_json(directory, _RUN_FILES, "simulate")
    policy = run["scenario"]["policy"]
    trajectory = read_csv(directory / "trajectory.csv")
    information = read_csv(directory / "information.csv")
    source = run.get("scenario_file") or directory.name
    title = f"{Path(str(source)).name}: policy {policy['name']}"
    summary = run.get("summary") or {}
    return plot_run_columns(trajectory, information, standoff_m=float(policy["standoff_m"]),
                            separation_deg=float(policy["separation_deg"]), title=title,
                            epochs=epochs,
                            minimum_standoff_m=policy.get("minimum_standoff_m"),
                            flight_cost=summary.get("flight_cost"),
                            power_models=[a.get("power") for a in
                                          run["scenario"].get("aircraft", [])])


def save_run_plot(directory: str | os.PathLike,
                  formats: Sequence[str] = ("png", "svg")) -> list[Path]:
    """Draw the run plot of a simulate folder and write DIR/run.png and DIR/run.svg."""
    fig = plot_run_directory(directory)
    return save_figure(fig, directory, RUN_PLOT_NAME, formats=formats)
