"""A user's own scenario from Python: settings read/write validated as from a file, warnings,
the on-orbit start and the meteorological wind, and the run plot for every example."""
from __future__ import annotations

import json
import math
import os
import pathlib
import subprocess
import sys
import warnings

import numpy as np
import pytest

import standoff

pytestmark = pytest.mark.skipif(not standoff.HAVE_CORE, reason="standoff._core not built")

REPO = pathlib.Path(__file__).resolve().parents[2]
# Scenario files; sweep specs (sweep_*.toml, docs/sweeps.md) are another kind of file.
EXAMPLES = sorted(p for p in (REPO / "examples").glob("*.toml") if not p.name.startswith("sweep_"))


def fig3_dict(**policy):
    return {
        "time": {"step_s": 1.0, "steps": 60},
        "target": {"position_m": [0.0, 0.0], "velocity_mps": [10.0, 0.0]},
        "aircraft": [{"start": {"on_orbit": True, "polar_angle_deg": 0}},
                     {"start": {"on_orbit": True, "polar_angle_deg": 90}}],
        "policy": {"name": "gvf", "standoff_m": 300.0, "separation_deg": 90.0, **policy},
    }


# -- settings read and write ------------------------------------------------------------------
def test_target_wind_sensor_estimation_read_write():
    scenario = standoff.Scenario.from_dict(fig3_dict())
    assert scenario.target["velocity_mps"] == [10.0, 0.0]
    scenario.target = {"velocity_mps": [5.0, 0.0]}          # updates one key
    assert scenario.target["velocity_mps"] == [5.0, 0.0]
    assert scenario.target["position_m"] == [0.0, 0.0]      # the others stay
    scenario.wind = {"speed_mps": 4.0, "from_deg": 270.0}   # a west wind blows east
    assert scenario.wind == {"velocity_mps": [4.0, 0.0]}
    scenario.sensor_settings = {"range_sigma_m": 30.0, "bearing_sigma_rad": 0.02}
    assert scenario.sensor_settings["range_sigma_m"] == 30.0
    assert scenario.sensor.bearing_sigma_rad == pytest.approx(0.02, rel=1e-15)
    scenario.estimation = {"prior_position_sigma_m": 500.0}
    assert scenario.estimation["prior_position_sigma_m"] == 500.0
    options = scenario.information_options()               # from the scenario, not by hand
    assert options.prior_covariance[0, 0] == pytest.approx(500.0 ** 2, rel=1e-15)


@pytest.mark.parametrize("section, value, message", [
    ("target", {"velocity_mps": [30.0, 0.0]}, "target.velocity_mps"),
    ("target", {"velocity_mps": [22.0, 0.0]}, "aircraft[1].nominal_speed_mps = 20"),
    ("wind", {"speed_mps": 5.0}, "wind.from_deg: required key is missing"),
    ("sensor_settings", {"range_sigma_m": -1.0}, "sensor.range_sigma_m = -1"),
    ("estimation", {"target_model": "statc"}, 'did you mean "static"'),
])
def test_settings_are_validated_as_from_a_file(section, value, message):
    scenario = standoff.Scenario.from_dict(fig3_dict())
    before = scenario.to_dict()
    with pytest.raises(ValueError, match=message.replace("[", r"\[").replace("]", r"\]")):
        setattr(scenario, section, value)
    assert scenario.to_dict() == before                     # unchanged after a refused write


def test_sensor_object_assignment_is_validated():
    scenario = standoff.Scenario.from_dict(fig3_dict())
    sensor = scenario.sensor
    sensor.range_sigma_m = float("inf")
    sensor.bearing_sigma_rad = float("inf")
    with pytest.raises(ValueError, match="sensor.range_sigma_m"):
        scenario.sensor = sensor


# -- warnings and refusals ----------------------------------------------------------------------
def test_radians_in_the_degree_key_warns():
    with pytest.warns(UserWarning, match=r"policy.separation_deg = 1.5708: .*separation_rad"):
        standoff.Scenario.from_dict(fig3_dict(separation_deg=1.5708))


def test_no_warning_for_the_paper_set_up():
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        scenario = standoff.Scenario.from_dict(fig3_dict())
    assert scenario.warnings() == []


@pytest.mark.parametrize("change, message", [
    ({"turn_rate_limit_radps": 11.5}, "looks like deg/s"),
    ({"heading_rad": 60.0, "position_m": [300.0, 0.0]}, "looks like degrees"),
])
def test_unit_slips_are_refused(change, message):
    tree = fig3_dict()
    tree["aircraft"][0] = {"position_m": [300.0, 0.0], "heading_rad": 1.05, **change}
    with pytest.raises(ValueError, match=message):
        standoff.Scenario.from_dict(tree)


def test_tightest_orbit_bound():
    assert standoff.tightest_orbit_radius_m(15.0, 0.0, 0.25) == pytest.approx(60.0, rel=1e-15)
    tree = fig3_dict()
    tree["policy"]["standoff_m"] = 150.0                   # Fig. 3 needs >= 208.3 m
    with pytest.raises(ValueError, match=r"policy.standoff_m = 150: below the tightest circle"):
        standoff.Scenario.from_dict(tree)


def test_on_orbit_start_matches_the_field_heading():
    scenario = standoff.Scenario.from_dict(fig3_dict())
    position, heading = scenario.on_orbit_start(1, 0.0)
    np.testing.assert_allclose(position, [300.0, 0.0], atol=1e-12)
    assert heading == pytest.approx(math.pi / 3, abs=1e-12)  # Table 1's 1.05 rad
    assert scenario.aircraft[1].heading_rad == pytest.approx(math.pi, abs=1e-12)


# -- the run plot ---------------------------------------------------------------------------------
@pytest.mark.parametrize("example", EXAMPLES, ids=[p.stem for p in EXAMPLES])
def test_run_plot_renders_for_every_example(example, tmp_path):
    from standoff import run_plot
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", UserWarning)
        scenario = standoff.load_scenario(str(example))
    trajectory = standoff.simulate(scenario)
    history = standoff.scenario_information(scenario, trajectory)
    fig = run_plot.plot_run(trajectory, history, scenario)
    from standoff.figures import save_figure
    paths = save_figure(fig, tmp_path, "run", formats=("png",))
    assert paths[0].read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    assert paths[0].stat().st_size > 20_000                  # five panels, not an empty canvas
    axes = fig.get_axes()
    assert len(axes) == 5
    title = axes[0].get_title(loc="left")
    assert "magnified ×" in title or "no finite CRLB" in title


def test_position_covariance_matches_rho_max():
    scenario = standoff.load_scenario(str(REPO / "examples" / "fig3_gvf.toml"))
    trajectory = standoff.simulate(scenario)
    history = standoff.scenario_information(scenario, trajectory)
    p = history.position_covariance_m2
    assert p.shape == (history.epochs, 3)
    largest = np.array([np.linalg.eigvalsh([[a, b], [b, c]])[-1] for a, b, c in p])
    np.testing.assert_allclose(np.sqrt(largest), history.rho_max_m, rtol=1e-9)
    np.testing.assert_allclose(p[:, 0] + p[:, 2], history.a_position_m2, rtol=1e-9)


def test_ellipse_scale_is_round_and_stated():
    from standoff import run_plot
    assert run_plot.ellipse_scale(2.0, 1000.0) == 20.0       # 8 % of 1000 m / 2 m = 40 -> 20
    assert run_plot.ellipse_scale(500.0, 1000.0) == 1.0     # never shrunk
    # epochs k = 22, 60, 165, 450: geometric from 5 % of the run (22.5 rounds to 22) to its end
    assert run_plot.ellipse_epochs(450) == [21, 59, 164, 449]


def _cli() -> pathlib.Path:
    if "STANDOFF_CLI" in os.environ:
        return pathlib.Path(os.environ["STANDOFF_CLI"])
    return pathlib.Path(standoff.__file__).resolve().parents[2] / "standoff"


def _env():
    env = dict(os.environ)
    env["PYTHONPATH"] = str(pathlib.Path(standoff.__file__).resolve().parents[1])
    env["MPLBACKEND"] = "Agg"
    return env


@pytest.mark.skipif(not _cli().exists(), reason="the standoff CLI is not built")
def test_simulate_plot_and_render_a_simulate_folder(tmp_path):
    out = tmp_path / "run"
    result = subprocess.run([str(_cli()), "simulate", str(REPO / "examples" / "fig3_gvf.toml"),
                             "--out", str(out), "--plot"], capture_output=True, text=True,
                            env=_env(), timeout=300)
    assert result.returncode == 0, result.stderr
    assert (out / "run.png").read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    assert (out / "run.svg").stat().st_size > 10_000
    header = (out / "information.csv").read_text().splitlines()[0].split(",")
    assert header[-3:] == ["p_xx_m2", "p_xy_m2", "p_yy_m2"]
    run = json.loads((out / "run.json").read_text())
    # Table 1's turn-limited loop dips a fraction of a metre inside r_des: inside by any amount
    # is inside (the definition recommend ranks by), and that is the only kind of warning.
    assert run["warnings"] and all("inside the minimum standoff 300 m" in w
                                   for w in run["warnings"])
    # python3 -m standoff.render on a simulate folder draws the run plot, not a paper report.
    (out / "run.png").unlink()
    rendered = subprocess.run([sys.executable, "-m", "standoff.render", str(out)],
                              capture_output=True, text=True, env=_env(), timeout=300)
    assert rendered.returncode == 0, rendered.stderr
    assert (out / "run.png").exists()
    assert not (out / "report.html").exists()
    # standoff plot RUN_DIR does the same; a folder that is not a run is refused.
    plotted = subprocess.run([str(_cli()), "plot", str(out)], capture_output=True, text=True,
                             env=_env(), timeout=300)
    assert plotted.returncode == 0, plotted.stderr
    refused = subprocess.run([str(_cli()), "plot", str(tmp_path)], capture_output=True,
                             text=True, env=_env(), timeout=60)
    assert refused.returncode == 2
    assert "has no run.json" in refused.stderr
