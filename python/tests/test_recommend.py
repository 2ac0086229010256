"""standoff.recommend() (the CLI's arguments, in memory) and the recommend figure."""
from __future__ import annotations

import csv
from pathlib import Path

import numpy as np
import pytest

import standoff
from standoff import recommend_plot

EXAMPLES = Path(__file__).resolve().parents[2] / "examples"
core = pytest.mark.skipif(not standoff.HAVE_CORE, reason="standoff._core is not built")


def _columns(table):
    return table if isinstance(table, dict) else {c: table[c].to_numpy() for c in table.columns}


@core
def test_recommend_ranks_like_the_cli_and_its_scenario_flies_the_number():
    result = standoff.recommend(EXAMPLES / "camera_pair.toml", horizon_s=60,
                                separations_deg=[60, 90], standoff_factors=[1, 1.0125],
                                threads=2)
    assert result["answer"].startswith("Fly ")
    columns = _columns(result["table"])
    assert columns["rank"][0] == 1
    assert (columns["policy"] == "info").sum() == 2  # once per standoff
    best = result["record"]["recommended"]
    # Reference: the recommended scenario flown by simulate + scenario_information.
    scenario = standoff.Scenario.from_dict(result["recommended_scenario"])
    trajectory = standoff.simulate(scenario)
    history = standoff.scenario_information(scenario, trajectory)
    assert history.rho_max_m[-1] == best["value"]
    assert "within 2 %" in result["flatness"] or "No other candidate" in result["flatness"]


@core
def test_recommend_refuses_what_the_cli_refuses():
    with pytest.raises(ValueError, match="target.speed_mps"):
        standoff.recommend(EXAMPLES / "camera_pair.toml", vary=["target.velocity_mps=0:5"])
    with pytest.raises(ValueError, match="--tolerance"):
        standoff.recommend(EXAMPLES / "camera_pair.toml", tolerance=2.0)


def _write(path: Path, rows):
    names = ["rank", "policy", "separation_deg", "standoff_m", "flyable", "status",
             "worst_final_rho_max_m", "closest_range_m", "respects_minimum", "within_tolerance",
             "error"]
    with open(path / "recommendation.csv", "w", newline="", encoding="utf-8") as handle:
        writer = csv.writer(handle)
        writer.writerow(names)
        writer.writerows(rows)


def test_a_table_where_nothing_ran_gives_a_figure_not_a_traceback(tmp_path):
    # Error messages hold commas (quoted in the CSV): once misread into an IndexError.
    _write(tmp_path, [[1, "gvf", 90, 400, "yes", "failed", "nan", "nan", 0, 0,
                       "target.velocity_mps = 0: must be an array of 2 numbers, [x, y]"],
                      [2, "info", "nan", 400, "yes", "failed", "nan", "nan", 0, 0, "x, y"]])
    assert recommend_plot.main([str(tmp_path)]) == 0
    assert (tmp_path / "recommendation.png").exists()


def test_info_without_gamma_des_is_a_line_and_a_broken_folder_is_one_line(tmp_path, capsys):
    _write(tmp_path, [[1, "info", "nan", 405, "yes", "ok", 0.37, 404.6, 1, 1, ""],
                      [2, "gvf", 45, 405, "yes", "ok", 0.372, 404.8, 1, 1, ""],
                      [3, "gvf", 90, 405, "yes", "ok", 0.38, 404.8, 1, 0, ""]])
    fig = recommend_plot.plot_recommendation(tmp_path)
    assert any(np.allclose(line.get_ydata(), 0.37) for line in fig.axes[0].get_lines())
    assert recommend_plot.main([str(tmp_path / "missing")]) == 1
    error = capsys.readouterr().err
    assert error.count("\n") == 1 and "Traceback" not in error


def test_the_run_plot_marks_a_range_just_inside_the_minimum():
    from standoff import run_plot
    t = np.arange(5.0)
    trajectory = {"k": t, "t_s": t, "x1_m": 400 + t, "y1_m": t, "r1_m": np.array(
        [400.0, 400.2, 399.7, 400.1, 400.0]), "target_x_m": 0 * t, "target_y_m": 0 * t}
    information = {"k": t[1:], "t_s": t[1:], "eta_hat": np.ones(4), "rho_max_m": np.ones(4)}
    fig = run_plot.plot_run_columns(trajectory, information, standoff_m=405.0,
                                    minimum_standoff_m=400.0)
    titles = [ax.get_title(loc="left") for ax in fig.axes]
    assert any("inside the minimum 400 m (aircraft 1: 0.3 m)" in title for title in titles)
    fig = run_plot.plot_run_columns(trajectory, information, standoff_m=399.0)
    assert not any("inside the minimum" in ax.get_title(loc="left") for ax in fig.axes)
    assert run_plot.came_inside(399.7, 400.0) and not run_plot.came_inside(400.0, 400.0)


def test_the_run_plot_says_how_much_of_the_time_each_aircraft_had_the_target_in_view():
    # trajectory.csv's measured{i}: aircraft 1 sees the target at 2 of the 4 epochs k >= 1
    # (row 0 is never sensed and does not count), aircraft 2 at all of them.
    from standoff import run_plot
    t = np.arange(5.0)
    trajectory = {"k": t, "t_s": t, "x1_m": 400 + t, "y1_m": t, "r1_m": 400 + 0 * t,
                  "x2_m": -400 - t, "y2_m": t, "r2_m": 400 + 0 * t,
                  "target_x_m": 0 * t, "target_y_m": 0 * t,
                  "measured1": np.array([0, 1, 0, 0, 1]), "measured2": np.array([0, 1, 1, 1, 1])}
    information = {"k": t[1:], "t_s": t[1:], "eta_hat": np.ones(4), "rho_max_m": np.ones(4)}
    fig = run_plot.plot_run_columns(trajectory, information, standoff_m=400.0)
    labels = [text.get_text() for ax in fig.axes if ax.get_legend() is not None
              for text in ax.get_legend().get_texts()]
    assert "$r_1$, in view 50 %" in labels and "$r_2$, in view 100 %" in labels
    titles = [ax.get_title(loc="left") for ax in fig.axes]
    assert any("target in view only (aircraft 1: 50 % of the epochs" in title for title in titles)
    trajectory["measured1"] = np.ones(5)
    fig = run_plot.plot_run_columns(trajectory, information, standoff_m=400.0)
    assert not any("in view only" in ax.get_title(loc="left") for ax in fig.axes)


@core
def test_a_blind_camera_pair_is_never_recommended_and_the_fraction_is_checked(tmp_path):
    # examples/camera_pair.toml with its max range below the slant range (600 m up, 400 m out):
    # no aircraft ever has the target in view.
    text = (EXAMPLES / "camera_pair.toml").read_text()
    assert "max_range_m = 1500" in text
    blind = tmp_path / "blind.toml"
    blind.write_text(text.replace("max_range_m = 1500", "max_range_m = 400"))
    grid = dict(horizon_s=60, policies=["gvf"], separations_deg=[90], standoff_factors=[1.0125])
    result = standoff.recommend(blind, **grid)
    assert result["recommended_scenario"] is None
    assert result["answer"].startswith("No candidate sees the target")
    assert list(_columns(result["table"])["sees_target"]) == [0]
    seeing = standoff.recommend(EXAMPLES / "camera_pair.toml", **grid)
    assert seeing["recommended_scenario"] is not None
    assert list(_columns(seeing["table"])["min_measured_fraction"]) == [1.0]
    with pytest.raises(ValueError, match=r"--min-measured-fraction = 1\.5: must be a fraction"):
        standoff.recommend(blind, min_measured_fraction=1.5, **grid)
