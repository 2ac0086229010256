"""The cost of flying (docs/flight-cost.md) in Python: the run plot's power series is a second
implementation of the C++ flight cost (its mean is run.json's mean_power_w), panel (f) is drawn
only when run.json has a flight cost, and the trade-off figure's Pareto rule matches the C++
ranking's."""
from __future__ import annotations

import csv
import json
import pathlib
import subprocess

import numpy as np
import pytest

import standoff
from standoff import recommend_plot, run_plot
from standoff.tables import read_csv

REPO = pathlib.Path(__file__).resolve().parents[2]
CLI = pathlib.Path(standoff.__file__).resolve().parents[2] / "standoff"
needs_cli = pytest.mark.skipif(not CLI.exists(), reason="standoff CLI not built beside the module")

AEROSONDE = {"mass_kg": 13.5, "wing_area_m2": 0.55, "cd0": 0.0437, "oswald_efficiency": 0.9,
             "aspect_ratio": 15.24, "air_density_kgpm3": 1.2682, "propulsive_efficiency": 0.5}


def test_level_flight_power_is_the_hand_formula():
    # 20 m/s straight and level: parasitic ½ρV³S·cd0 plus induced 2W²/(ρVSπe·AR), over η.
    speed = np.full(11, 20.0)
    watts = run_plot.electrical_power_w(speed, np.zeros(11), 1.0, AEROSONDE)
    weight = 13.5 * 9.80665
    hand = (0.5 * 1.2682 * 20.0 ** 3 * 0.55 * 0.0437 +
            2 * weight ** 2 / (1.2682 * 20.0 * 0.55 * np.pi * 0.9 * 15.24)) / 0.5
    assert watts.shape == (10,)  # the last row is not flown
    np.testing.assert_allclose(watts, hand, rtol=1e-14)
    # A rise of the airspeed adds its kinetic energy over the step; a fall adds nothing.
    speed[5:] = 22.0
    speed[8:] = 20.0
    rise = run_plot.electrical_power_w(speed, np.zeros(11), 2.0, AEROSONDE)
    level_22 = run_plot.electrical_power_w(np.full(2, 22.0), np.zeros(2), 2.0, AEROSONDE)[0]
    assert rise[5] == pytest.approx(level_22 + 0.5 * 13.5 * (22 ** 2 - 20 ** 2) / 2.0 / 0.5,
                                    rel=1e-14)
    assert rise[8] == pytest.approx(hand, rel=1e-14)


@needs_cli
def test_the_run_plot_power_matches_run_json_and_panel_f_shows(tmp_path):
    out = tmp_path / "run"
    completed = subprocess.run([str(CLI), "simulate", str(REPO / "examples" / "fig3_gvf_power.toml"),
                                "--out", str(out)], capture_output=True, text=True, timeout=300)
    assert completed.returncode == 0, completed.stderr
    run = json.loads((out / "run.json").read_text())
    trajectory = read_csv(out / "trajectory.csv")
    for i, cost in enumerate(run["summary"]["flight_cost"]):
        watts = run_plot.electrical_power_w(trajectory[f"speed{i + 1}_mps"],
                                            trajectory[f"turn_rate{i + 1}_radps"], 1.0,
                                            run["scenario"]["aircraft"][i]["power"])
        # Two implementations, the same sums in another order: round-off only.
        assert np.mean(watts) == pytest.approx(cost["mean_power_w"], rel=1e-12)
        assert np.max(watts) == pytest.approx(cost["max_power_w"], rel=1e-12)
    fig = run_plot.plot_run_directory(out)
    titles = [ax.get_title(loc="left") for ax in fig.axes]  # the style titles left
    assert any(title.startswith("(f) cost of flying: electrical power") for title in titles)
    legend = " ".join(t.get_text() for ax in fig.axes if ax.get_legend()
                      for t in ax.get_legend().get_texts())
    assert f"mean {run['summary']['flight_cost'][0]['mean_power_w']:.4g} W" in legend


def test_without_a_flight_cost_the_run_plot_keeps_its_five_panels():
    t = np.arange(5.0)
    traj = {"k": t, "t_s": t, "x1_m": 300 + t, "y1_m": t, "r1_m": 300 + t,
            "speed1_mps": np.full(5, 20.0), "turn_rate1_radps": np.zeros(5),
            "target_x_m": np.zeros(5), "target_y_m": np.zeros(5)}
    info = {"k": t[1:], "t_s": t[1:], "eta_hat": np.ones(4), "rho_max_m": np.ones(4)}
    plain = run_plot.plot_run_columns(traj, info, standoff_m=300.0)
    assert len(plain.axes) == 5
    cost = [{"turn_effort_rad2ps": 0.0, "speed_effort_mps": 0.0}]
    with_cost = run_plot.plot_run_columns(traj, info, standoff_m=300.0, flight_cost=cost)
    assert len(with_cost.axes) == 6
    assert with_cost.axes[-1].get_title(loc="left") == "(f) cost of flying: airspeed (no power model)"


def test_pareto_front_by_its_definition():
    values = np.array([1.0, 2.0, 0.5, 1.0, 3.0])   # rho_max: lower is better
    energy = np.array([10.0, 5.0, 20.0, 12.0, 5.0])
    front = recommend_plot.pareto_front(values, energy, lower_is_better=True)
    # 4 (3.0 m, 5 kJ) is dominated by 1 (2.0 m, 5 kJ); 3 by 0; the others are not.
    assert front.tolist() == [True, True, True, False, False]
    # Higher is better (eta_hat): the order of the values reverses.
    assert recommend_plot.pareto_front(-values, energy, lower_is_better=False).tolist() == \
        front.tolist()


def _write_table(path: pathlib.Path):
    names = ["rank", "policy", "separation_deg", "standoff_m", "flyable", "status",
             "worst_final_rho_max_m", "closest_range_m", "respects_minimum",
             "min_measured_fraction", "sees_target", "within_tolerance", "worst_energy_j",
             "max_mean_power_w", "within_power", "pareto", "error"]
    rows = [
        [1, "gvf", 90, 400, "yes", "ok", 2.0, 401, 1, 1, 1, 1, 250e3, 430, 1, 1, ""],
        [2, "info", "nan", 400, "yes", "ok", 2.1, 401, 1, 1, 1, 0, 240e3, 420, 1, 1, ""],
        [3, "gvf", 60, 400, "yes", "ok", 2.5, 401, 1, 1, 1, 0, 260e3, 440, 1, 0, ""],
        [4, "gvf_rad", 90, 420, "yes", "ok", 1.5, 421, 1, 1, 1, 0, 300e3, 520, 0, 0, ""],
        [5, "rad", 90, 400, "no (places aircraft)", "ok", 1.0, 400, 1, 1, 1, 0, 200e3, 400, 1,
         0, ""],
    ]
    with open(path, "w", newline="", encoding="utf-8") as handle:
        writer = csv.writer(handle)
        writer.writerow(names)
        writer.writerows(rows)


def test_tradeoff_figure_draws_the_front_and_main_writes_it(tmp_path):
    _write_table(tmp_path / "recommendation.csv")
    fig = recommend_plot.plot_tradeoff(tmp_path)
    ax = fig.axes[0]
    assert ax.get_xlabel() == "team electrical energy [kJ]"
    front = [line for line in ax.get_lines() if line.get_label() == "not dominated (Pareto)"][0]
    np.testing.assert_allclose(front.get_xdata(), [240.0, 250.0])  # by energy; rad not flyable
    assert recommend_plot.main([str(tmp_path)]) == 0
    assert (tmp_path / "recommendation_tradeoff.png").stat().st_size > 1000
    assert (tmp_path / "recommendation.png").stat().st_size > 1000


core = pytest.mark.skipif(not standoff.HAVE_CORE, reason="standoff._core is not built")


@core
def test_recommend_from_python_takes_the_cap_and_returns_the_tradeoff():
    example = REPO / "examples" / "recommend_survey_pair_power.toml"
    grid = dict(horizon_s=60, separations_deg=[60, 90], standoff_factors=[1, 1.05],
                policies=["gvf", "gvf_rad"], threads=2)
    result = standoff.recommend(example, **grid)
    assert result["tradeoff"].startswith("Trade-off, final_rho_max_m against the team's energy")
    table = result["table"]
    columns = table if isinstance(table, dict) else {c: table[c].to_numpy() for c in table.columns}
    assert {"worst_energy_j", "max_mean_power_w", "within_power", "pareto"} <= set(columns)
    # The front of the Python rule is the C++ one, among the admissible candidates.
    admissible = (columns["flyable"] == "yes") & (columns["status"] == "ok") & \
        (columns["respects_minimum"] == 1) & (columns["sees_target"] == 1)
    front = recommend_plot.pareto_front(columns["worst_final_rho_max_m"][admissible],
                                        columns["worst_energy_j"][admissible], True)
    assert front.tolist() == (columns["pareto"][admissible] == 1).tolist()
    with pytest.raises(ValueError, match="below what level flight needs"):
        standoff.recommend(example, max_mean_power_w=100.0, **grid)
    with pytest.raises(ValueError, match="needs a power model on every aircraft"):
        standoff.recommend(REPO / "examples" / "recommend_survey_pair.toml",
                           max_mean_power_w=500.0, **grid)
