"""standoff.monte_carlo: the Monte Carlo study from Python, equal to the CLI's montecarlo.csv."""
import csv
import math
import pathlib
import subprocess

import numpy as np
import pytest

import standoff

pytestmark = pytest.mark.skipif(not standoff.HAVE_CORE, reason="standoff._core not built")

REPO = pathlib.Path(__file__).resolve().parents[2]
FIG3 = REPO / "examples" / "fig3_gvf.toml"
COLUMNS = ["k", "t_s", "rmse_position_m", "crlb_position_m", "rmse_velocity_mps",
           "crlb_velocity_mps", "anees", "anees_lower_95", "anees_upper_95", "runs_diverged"]


def short_fig3(steps=40):
    scenario = standoff.load_scenario(str(FIG3))
    scenario.steps = steps
    return scenario


def test_columns_are_numpy_arrays_per_epoch():
    result = standoff.monte_carlo(short_fig3(), runs=200, seed=3, estimator="ekf",
                                  init="measurements", threads=2)
    for name in COLUMNS:
        assert isinstance(result[name], np.ndarray) and result[name].shape == (40,), name
    np.testing.assert_array_equal(result["k"], np.arange(1, 41))
    assert np.all(result["runs_estimated"] == 200)
    # The bound does not depend on the runs; the band brackets 1 for 200 runs of a 4-state.
    assert np.all(result["anees_lower_95"] < 1.0) and np.all(result["anees_upper_95"] > 1.0)
    # RMSE is positive and the well-initialised EKF ends near the bound (200 runs: se ~ 4 %).
    ratio = result["rmse_position_m"][-1] / result["crlb_position_m"][-1]
    se = result["rmse_position_se_m"][-1] / result["crlb_position_m"][-1]
    assert abs(ratio - 1.0) < 4 * se, (ratio, se)


def test_thread_count_does_not_change_any_bit():
    scenario = short_fig3(30)
    one = standoff.monte_carlo(scenario, runs=150, seed=8, estimator="ukf", threads=1)
    two = standoff.monte_carlo(scenario, runs=150, seed=8, estimator="ukf", threads=2)
    for name in one:
        np.testing.assert_array_equal(one[name], two[name], err_msg=name)


def test_matches_the_cli(tmp_path):
    cli = pathlib.Path(standoff.__file__).resolve().parents[2] / "standoff"
    if not cli.exists():
        pytest.skip("standoff CLI not built beside the module")
    completed = subprocess.run([str(cli), "montecarlo", str(FIG3), "--runs", "20", "--seed", "4",
                                "--estimator", "ekf", "--out", str(tmp_path)],
                               capture_output=True, text=True)
    assert completed.returncode == 0, completed.stderr
    with open(tmp_path / "montecarlo.csv", newline="") as handle:
        rows = list(csv.reader(handle))
    header = rows[0]
    assert header[:len(COLUMNS)] == COLUMNS
    python = standoff.monte_carlo(standoff.load_scenario(str(FIG3)), runs=20, seed=4)
    for i, name in enumerate(header):
        values = np.array([float(row[i]) for row in rows[1:]])
        np.testing.assert_array_equal(values, python[name], err_msg=name)


def test_bad_input_raises_value_error_with_the_message():
    scenario = short_fig3(5)
    with pytest.raises(ValueError, match=r"^runs = 0: must be an integer >= 1"):
        standoff.monte_carlo(scenario, runs=0, seed=1)
    with pytest.raises(ValueError, match=r"^seed = -1: "):
        standoff.monte_carlo(scenario, runs=1, seed=-1)
    with pytest.raises(ValueError, match=r"^estimator = kalman: must be ekf, ukf, mle, pf, ekf_augmented or ekf_schmidt"):
        standoff.monte_carlo(scenario, runs=1, seed=1, estimator="kalman")
    noisy = standoff.load_scenario(str(REPO / "examples" / "process_noise_gvf.toml"))
    noisy.steps = 5
    with pytest.raises(ValueError, match=r"estimator = mle: needs a deterministic target"):
        standoff.monte_carlo(noisy, runs=1, seed=1, estimator="mle")


def test_particle_filter_takes_its_particle_count():
    scenario = short_fig3(10)
    few = standoff.monte_carlo(scenario, runs=4, seed=2, estimator="pf", particles=200)
    again = standoff.monte_carlo(scenario, runs=4, seed=2, estimator="pf", particles=200)
    more = standoff.monte_carlo(scenario, runs=4, seed=2, estimator="pf", particles=400)
    assert np.all(np.isfinite(few["rmse_position_m"]))
    np.testing.assert_array_equal(few["rmse_position_m"], again["rmse_position_m"])
    assert not np.array_equal(few["rmse_position_m"], more["rmse_position_m"])
    with pytest.raises(ValueError, match=r"^particles = 0: must be an integer in \[1, 10000000\]"):
        standoff.monte_carlo(scenario, runs=1, seed=1, estimator="pf", particles=0)
    with pytest.raises(ValueError, match=r"^particles = 50: applies to estimator='pf' only"):
        standoff.monte_carlo(scenario, runs=1, seed=1, estimator="ekf", particles=50)


# -- the Monte Carlo plot ---------------------------------------------------------------------
def _cli_env():
    import os
    env = dict(os.environ)
    env["PYTHONPATH"] = str(pathlib.Path(standoff.__file__).resolve().parents[1])
    env["MPLBACKEND"] = "Agg"
    return env


def test_plot_draws_errors_against_the_bound_and_the_anees_band():
    from standoff import montecarlo_plot
    result = standoff.monte_carlo(short_fig3(60), runs=60, seed=2, estimator="ekf",
                                  init="measurements")
    fig = montecarlo_plot.plot_montecarlo(result, title="test", runs=60)
    position, velocity, ratio, anees = fig.axes[:4]
    # Errors span decades: log axes, and the curves drawn are the columns themselves.
    assert position.get_yscale() == "log" and velocity.get_yscale() == "log"
    drawn = {line.get_label(): line.get_ydata() for line in position.get_lines()}
    np.testing.assert_array_equal(drawn["RMSE over the runs"], result["rmse_position_m"])
    np.testing.assert_array_equal(drawn[r"$\sqrt{\mathrm{CRLB}}$"], result["crlb_position_m"])
    assert "[m]" in position.get_ylabel() and "[m/s]" in velocity.get_ylabel()
    inside = int(np.sum((result["anees"] >= result["anees_lower_95"]) &
                        (result["anees"] <= result["anees_upper_95"])))
    assert anees.get_legend().get_title().get_text() == f"inside the band at {inside} of 60 epochs"
    ratio_line = next(line for line in ratio.get_lines() if line.get_label() == "position")
    np.testing.assert_allclose(ratio_line.get_ydata(),
                               result["rmse_position_m"] / result["crlb_position_m"])
    broken = dict(result)
    del broken["anees_upper_95"]
    with pytest.raises(ValueError, match="missing anees_upper_95"):
        montecarlo_plot.plot_montecarlo(broken)


@pytest.mark.skipif(not (pathlib.Path(standoff.__file__).resolve().parents[2] / "standoff")
                    .exists(), reason="standoff CLI not built beside the module")
def test_montecarlo_plot_flag_and_standoff_plot_on_a_montecarlo_folder(tmp_path):
    cli = pathlib.Path(standoff.__file__).resolve().parents[2] / "standoff"
    out = tmp_path / "mc"
    completed = subprocess.run([str(cli), "montecarlo", str(FIG3), "--runs", "20", "--seed", "4",
                                "--out", str(out), "--plot"], capture_output=True, text=True,
                               env=_cli_env(), timeout=300)
    assert completed.returncode == 0, completed.stderr
    assert (out / "montecarlo.png").read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    assert (out / "montecarlo.svg").stat().st_size > 10_000
    # A new study without --plot removes the old figure (it would show the old study).
    again = subprocess.run([str(cli), "montecarlo", str(FIG3), "--runs", "10", "--seed", "5",
                            "--out", str(out)], capture_output=True, text=True, env=_cli_env(),
                           timeout=300)
    assert again.returncode == 0, again.stderr
    assert not (out / "montecarlo.png").exists()
    plotted = subprocess.run([str(cli), "plot", str(out)], capture_output=True, text=True,
                             env=_cli_env(), timeout=300)
    assert plotted.returncode == 0, plotted.stderr
    assert (out / "montecarlo.png").exists() and not (out / "report.html").exists()


def test_an_estimator_that_ignores_biases_and_navigation_errors_warns():
    budget = standoff.load_scenario(str(REPO / "examples" / "camera_pair_budget.toml"))
    budget.steps = 20
    with pytest.warns(RuntimeWarning, match="ignores the scenario's sensor biases"):
        standoff.monte_carlo(budget, runs=4, seed=1, estimator="ekf", init="measurements")
    names = {e["name"]: e for e in standoff.estimators()}
    assert names["ekf_augmented"]["estimates_nuisance"]
    assert not names["ekf"]["estimates_nuisance"]
    import warnings

    with warnings.catch_warnings():
        warnings.simplefilter("error")
        result = standoff.monte_carlo(budget, runs=4, seed=1, estimator="ekf_augmented",
                                      init="measurements")
    assert np.isfinite(result["rmse_position_m"][-1])
