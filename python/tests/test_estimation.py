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
    with pytest.raises(ValueError, match=r"^estimator = kalman: must be ekf, ukf or mle"):
        standoff.monte_carlo(scenario, runs=1, seed=1, estimator="kalman")
    noisy = standoff.load_scenario(str(REPO / "examples" / "process_noise_gvf.toml"))
    noisy.steps = 5
    with pytest.raises(ValueError, match=r"estimator = mle: needs a deterministic target"):
        standoff.monte_carlo(noisy, runs=1, seed=1, estimator="mle")
