"""The compiled module standoff._core: equal to the CLI, same errors, no needless copies."""
import csv
import math
import os
import pathlib
import subprocess
import tomllib

import numpy as np
import pytest

import standoff
from standoff import _core

REPO = pathlib.Path(__file__).resolve().parents[2]
EXAMPLES = REPO / "examples"


def cli_path() -> pathlib.Path:
    if "STANDOFF_CLI" in os.environ:
        return pathlib.Path(os.environ["STANDOFF_CLI"])
    # build/python/standoff/__init__.py -> build/standoff
    return pathlib.Path(standoff.__file__).resolve().parents[2] / "standoff"


def read_csv(path):
    with open(path, newline="") as handle:
        rows = list(csv.reader(handle))
    header, body = rows[0], rows[1:]
    return {name: np.array([float(row[i]) for row in body]) for i, name in enumerate(header)}


def fig3_dict(policy="gvf"):
    """The Fig. 3 scenario as a dict: examples/fig3_<policy>.toml read by Python's TOML parser
    (the example is a checked copy of the C++ paper module's scenario, tests/io)."""
    with open(EXAMPLES / f"fig3_{policy}.toml", "rb") as handle:
        return tomllib.load(handle)


@pytest.mark.parametrize("example", ["fig3_gvf.toml", "fig3_rad.toml"])
def test_simulate_equals_cli(tmp_path, example):
    scenario = _core.load_scenario(str(EXAMPLES / example))
    trajectory = _core.simulate(scenario)
    columns = trajectory.columns()
    result = subprocess.run([str(cli_path()), "simulate", str(EXAMPLES / example), "--out", str(tmp_path)],
                            capture_output=True, text=True)
    assert result.returncode == 0, result.stderr
    written = read_csv(tmp_path / "trajectory.csv")
    assert list(written) == list(columns)
    for name, values in written.items():
        # The CSV holds shortest round-trip decimals, so equality is exact.
        np.testing.assert_array_equal(columns[name], values, err_msg=name)
    history = _core.scenario_information(scenario, trajectory)
    info = _core.information_columns(history, 1.0, 20.0, 300.0)
    written_info = read_csv(tmp_path / "information.csv")
    for name, values in written_info.items():
        np.testing.assert_array_equal(info[name], values, err_msg=name)


def test_dict_and_toml_scenarios_agree():
    from_dict = _core.simulate(_core.Scenario.from_dict(fig3_dict("gvf")))
    from_file = _core.simulate(_core.load_scenario(str(EXAMPLES / "fig3_gvf.toml")))
    np.testing.assert_array_equal(from_dict.x_m, from_file.x_m)
    np.testing.assert_array_equal(from_dict.gamma_rad, from_file.gamma_rad)


def test_bad_file_raises_value_error_with_cli_message(tmp_path):
    bad = tmp_path / "bad.toml"
    text = (EXAMPLES / "fig3_gvf.toml").read_text().replace("standoff_m = 300", "standoff_m = -300")
    assert text != (EXAMPLES / "fig3_gvf.toml").read_text()
    bad.write_text(text)
    with pytest.raises(ValueError) as raised:
        _core.load_scenario(str(bad))
    result = subprocess.run([str(cli_path()), "simulate", str(bad), "--out", str(tmp_path / "o")],
                            capture_output=True, text=True)
    assert result.returncode == 2
    assert result.stderr.strip() == "standoff: " + str(raised.value)
    assert "policy.standoff_m" in str(raised.value)


def test_bad_dict_names_the_key():
    tree = fig3_dict()
    tree["policy"]["standoff_m"] = -1.0
    with pytest.raises(ValueError, match="policy.standoff_m"):
        _core.Scenario.from_dict(tree)
    tree = fig3_dict()
    tree["policy"]["nmae"] = "gvf"
    with pytest.raises(ValueError, match="nmae"):
        _core.Scenario.from_dict(tree)


def test_target_outrunning_aircraft_is_reported():
    tree = fig3_dict()
    tree["target"]["velocity_mps"] = [30.0, 0.0]
    with pytest.raises(ValueError, match="velocity_mps"):
        _core.simulate(_core.Scenario.from_dict(tree))


def test_trajectory_arrays_are_views_not_copies():
    trajectory = _core.simulate(_core.Scenario.from_dict(fig3_dict()))
    first, second = trajectory.x_m, trajectory.x_m
    assert first.shape == (451, 2)
    assert not first.flags.owndata  # a view of the C++ matrix
    assert np.shares_memory(first, second)


def test_closed_forms_vectorise():
    r_hat = np.linspace(0.0, 2.0, 7)
    gamma_hat = np.linspace(0.0, math.pi, 7)
    surface = _core.eta_hat_d(r_hat[:, None], gamma_hat[None, :], 0.1)
    assert surface.shape == (7, 7)
    for i, r in enumerate(r_hat):
        for j, g in enumerate(gamma_hat):
            assert surface[i, j] == _core.eta_hat_d(float(r), float(g), 0.1)
    assert _core.eta_hat_d(0.0, 0.0, 0.3) == pytest.approx(1.0, abs=1e-15)
    np.testing.assert_allclose(_core.j_r_min(np.array([1.0])), [0.5], rtol=1e-15)
    assert _core.phase_versus_range_threshold() == pytest.approx(math.sqrt(3.0), rel=1e-12)


def test_basis_matches_direct_recursion():
    # Reference: the information basis must equal the direct recursion (second derivation).
    scenario = _core.load_scenario(str(EXAMPLES / "fig3_gvf.toml"))
    trajectory = _core.simulate(scenario)
    geometry = trajectory.sensing_geometry()
    options = _core.InformationOptions(_core.TargetModel.constant_velocity, 1.0)
    basis = _core.InformationBasis(geometry, options)
    sigma_hat = np.array([0.01, 1.0, 100.0])
    eta = basis.eta_hat(basis.epochs, sigma_hat, 300.0, math.radians(1.0))
    for s, value in zip(sigma_hat, eta):
        sensor = _core.SensorModel.from_sigma_hat(float(s), 300.0, math.radians(1.0))
        history = _core.information_history(geometry, sensor, options, 300.0)
        assert value == pytest.approx(history.eta_hat[-1], rel=1e-9)


def test_criteria_of_singular_matrix_are_flagged():
    criteria = _core.evaluate_criteria(np.array([[1.0, 0.0], [0.0, 0.0]]))
    assert criteria.singular
    assert criteria.det == 0.0
    assert math.isinf(criteria.rho_max_m)
    with pytest.raises(ValueError):
        _core.position_covariance_bound(np.zeros((2, 2)))


def test_paper_artifact_tables():
    tables = _core.compute_artifact("fig7", curve_points=11)
    fig7 = tables["fig7"]
    assert list(fig7) == ["sigma_hat", "J_r_min", "J_gamma_min"]
    np.testing.assert_allclose(fig7["J_r_min"], _core.j_r_min(fig7["sigma_hat"]), rtol=1e-15)
    with pytest.raises(ValueError, match="fig99"):
        _core.compute_artifact("fig99")
    assert "fig11" in _core.artifact_catalog()


def test_help_is_worth_reading():
    assert "sigma_hat" in _core.__doc__
    assert "m/s" in _core.AircraftLimits.__doc__
    assert "Eq. 28" in _core.eta_hat_d.__doc__


def test_measurement_channels_come_from_the_registry():
    # The registry's channels in the order of h; measure() evaluates exactly these.
    channels = standoff.measurement_channels()
    assert [c["name"] for c in channels] == ["range", "bearing", "elevation", "range_rate"]
    assert [c["sigma_key"] for c in channels] == ["range_sigma_m", "bearing_sigma_deg",
                                                  "elevation_sigma_deg", "range_rate_sigma_mps"]
    assert [c["angular"] for c in channels] == [False, True, False, False]
    assert [c["uses_velocity"] for c in channels] == [False, False, False, True]
    pose = standoff.SensingPose(range_m=300.0, bearing_rad=0.4, height_m=400.0,
                                relative_velocity_mps=[10.0, -5.0])
    value = standoff.measure(pose)
    # Closed form: s = 500 (3-4-5), theta, atan2(400, 300), and the range rate d.w/s with
    # d = 300 [cos 0.4, sin 0.4] (horizontal) and w = [10, -5].
    assert value[0] == pytest.approx(500.0, rel=1e-15)
    assert value[1] == pytest.approx(0.4, abs=1e-15)
    assert value[2] == pytest.approx(math.atan2(400.0, 300.0), abs=1e-15)
    rate = 300.0 * (10.0 * math.cos(0.4) - 5.0 * math.sin(0.4)) / 500.0
    assert value[3] == pytest.approx(rate, rel=1e-14)
    jacobian = standoff.measurement_jacobian(pose)
    assert jacobian.shape == (4, 4)
    # d(range rate)/d(target velocity) = -d/s; the position channels ignore the velocity.
    assert jacobian[3, 2] == pytest.approx(-300.0 * math.cos(0.4) / 500.0, rel=1e-14)
    assert not jacobian[:3, 2:].any()


@pytest.mark.parametrize("type_name, python_error", [
    ("InputError", ValueError), ("InfeasibleError", ValueError),
    ("NotYetError", NotImplementedError), ("IoError", OSError),
    ("UnavailableError", RuntimeError), ("InternalError", RuntimeError)])
def test_each_error_kind_raises_its_python_exception(type_name, python_error):
    """error.hpp's table: the translator raises each kind's exception with the message as is."""
    with pytest.raises(python_error) as raised:
        _core._raise_error(type_name, f"a {type_name} message")
    assert str(raised.value) == f"a {type_name} message"
    if python_error is RuntimeError:  # not the ValueError of bad input
        assert not isinstance(raised.value, ValueError)

