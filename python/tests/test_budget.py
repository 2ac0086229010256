"""The error budget from Python: the hybrid bound through the bindings (information_history
with a NuisanceModel against the scenario's own path) and the budget plot of a `standoff
budget` folder, drawn from its tables alone."""
from __future__ import annotations

import math
import os
import pathlib
import subprocess
import sys

import numpy as np
import pytest

import standoff

ROOT = pathlib.Path(__file__).resolve().parents[2]
EXAMPLE = ROOT / "examples" / "camera_pair_budget.toml"
CLI = pathlib.Path(standoff.__file__).resolve().parents[2] / "standoff"


def _cli_env():
    env = dict(os.environ)
    env["PYTHONPATH"] = str(pathlib.Path(standoff.__file__).resolve().parents[1])
    return env


def test_the_scenario_carries_its_nuisance_model_and_the_history_its_hybrid_bound():
    scenario = standoff.load_scenario(str(EXAMPLE))
    trajectory = standoff.simulate(scenario)
    history = standoff.scenario_information(scenario, trajectory)
    assert history.hybrid
    # The example's navigation error dominates: the hybrid ρ_max is several times the noise-only.
    assert history.rho_max_m[-1] > 4.0 * history.rho_max_noise_only_m[-1]
    # The same bound through the bindings' own pieces: a NuisanceModel built by hand.
    nuisance = standoff.NuisanceModel()
    sigmas = [0.0] * len(nuisance.bias_sigma)
    sigmas[1] = sigmas[2] = math.radians(0.5)
    nuisance.bias_sigma = sigmas
    nuisance.navigation = [standoff.NavigationError(3.0, 5.0), standoff.NavigationError(3.0, 5.0)]
    again = standoff.information_history(trajectory.sensing_geometry(), scenario.sensor,
                                         scenario.information_options(),
                                         scenario.to_dict()["policy"]["standoff_m"], nuisance)
    np.testing.assert_array_equal(again.rho_max_m, history.rho_max_m)
    # Without a nuisance model the bound is the noise-only one.
    plain = standoff.information_history(trajectory.sensing_geometry(), scenario.sensor,
                                         scenario.information_options(), 405.0)
    assert not plain.hybrid
    np.testing.assert_array_equal(plain.rho_max_m, history.rho_max_noise_only_m)
    with pytest.raises(ValueError, match="bias_sigma"):
        nuisance.bias_sigma = [0.1]


@pytest.mark.skipif(not CLI.exists(), reason="standoff CLI not built beside the module")
def test_budget_plot_and_standoff_plot_on_a_budget_folder(tmp_path):
    out = tmp_path / "budget"
    completed = subprocess.run([str(CLI), "budget", str(EXAMPLE), "--out", str(out), "--plot"],
                               capture_output=True, text=True, env=_cli_env(), timeout=300)
    assert completed.returncode == 0, completed.stderr
    assert (out / "budget.png").read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    assert (out / "budget.svg").stat().st_size > 5_000
    from standoff import budget_plot
    assert budget_plot.is_budget_directory(out)
    fig = budget_plot.plot_budget_directory(out)
    ax = fig.axes[0]
    labels = [tick.get_text() for tick in ax.get_yticklabels()]
    assert labels[0] == "measurement noise only" and labels[-1] == "all error sources together"
    (out / "budget.png").unlink()
    plotted = subprocess.run([str(CLI), "plot", str(out)], capture_output=True, text=True,
                             env=_cli_env(), timeout=300)
    assert plotted.returncode == 0, plotted.stderr
    assert (out / "budget.png").exists() and not (out / "report.html").exists()
