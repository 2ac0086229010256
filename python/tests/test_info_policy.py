"""The info policy from Python: a scenario file and a dict run it in both modes, the standoff
holds, and the "estimate" mode flies one realisation fixed by its seed."""
import pathlib

import pytest

import standoff

REPO = pathlib.Path(__file__).resolve().parents[2]


def _dict(**policy):
    return {"time": {"steps": 60, "step_s": 1.0},
            "target": {"position_m": [0, 0], "velocity_mps": [10, 0]},
            "aircraft": [{"position_m": [300, 0], "heading_rad": 1.05},
                         {"position_m": [0, 300], "heading_rad": 3.14}],
            "policy": {"name": "info", "standoff_m": 300, "separation_deg": 90,
                       "horizon_steps": 10, **policy},
            "sensor": {"range_sigma_m": 52.35, "bearing_sigma_deg": 1.0}}


def test_info_runs_from_the_example_file():
    scenario = standoff.load_scenario(str(REPO / "examples" / "fig3_info.toml"))
    trajectory = standoff.simulate(scenario)
    history = standoff.scenario_information(scenario, trajectory)
    # The hard constraint (exact rollout, no slack) and the example's documented eta_hat_450.
    assert trajectory.range_m.min() >= 299.0
    assert history.eta_hat[-1] == pytest.approx(1.0147, abs=5e-4)


def test_info_runs_from_a_dict_and_is_deterministic():
    first = standoff.simulate(standoff.Scenario.from_dict(_dict()))
    second = standoff.simulate(standoff.Scenario.from_dict(_dict()))
    assert (first.x_m == second.x_m).all() and (first.y_m == second.y_m).all()
    assert first.range_m.min() >= 299.0


def test_bad_info_options_are_refused():
    with pytest.raises(ValueError, match="policy.horizon_steps"):
        standoff.simulate(standoff.Scenario.from_dict(_dict(horizon_steps=0)))
    with pytest.raises(ValueError, match="policy.estimate_margin_sigmas"):
        standoff.simulate(standoff.Scenario.from_dict(_dict(estimate_margin_sigmas=-1.0)))
    with pytest.raises(ValueError, match="seed"):
        standoff.simulate(standoff.Scenario.from_dict(_dict(knowledge="estimate")), seed=-1)
    with pytest.raises(ValueError, match="estimator"):
        standoff.simulate(standoff.Scenario.from_dict(_dict(knowledge="estimate")),
                          estimator="kalman")
    # The streamed run has no estimator in the loop.
    with pytest.raises(ValueError, match="policy.knowledge"):
        standoff.simulate_summary(standoff.Scenario.from_dict(_dict(knowledge="estimate")))


def test_estimate_mode_from_a_dict_is_fixed_by_its_seed():
    scenario = standoff.Scenario.from_dict(_dict(knowledge="estimate"))
    first = standoff.simulate(scenario, seed=3)
    again = standoff.simulate(scenario, seed=3)
    other = standoff.simulate(scenario, seed=4)
    assert (first.x_m == again.x_m).all() and (first.y_m == again.y_m).all()
    # Another seed, other measurement noise, another closed loop (metres apart at sigma_hat 0.1).
    assert abs(first.x_m - other.x_m).max() > 1.0
    # The recorded target is the truth (10 m/s east), whatever the estimate.
    assert first.target_x_m[-1] == pytest.approx(600.0, abs=1e-9)


def test_estimate_example_file_runs():
    scenario = standoff.load_scenario(str(REPO / "examples" / "fig3_info_estimate.toml"))
    assert scenario.to_dict()["policy"]["knowledge"] == "estimate"
    trajectory = standoff.simulate(scenario)        # seed 1, the EKF from its first fixes
    assert trajectory.rows == 451
    # The same realisation as the CLI's default --seed 1.
    assert (standoff.simulate(scenario, seed=1).x_m == trajectory.x_m).all()
