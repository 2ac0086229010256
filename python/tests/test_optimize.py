"""The open-loop optimum from Python (docs/optimum.md): standoff.optimize() on a short Table 1
run, against the library's own information of the trajectory it returns, and its errors."""
from __future__ import annotations

import pathlib

import numpy as np
import pytest

import standoff

ROOT = pathlib.Path(__file__).resolve().parents[2]
EXAMPLE = ROOT / "examples" / "fig3_gvf.toml"

needs_nlopt = pytest.mark.skipif(not standoff.optimizer_available(), reason="built without NLopt")


@needs_nlopt
def test_the_optimum_is_no_worse_than_its_starts_and_keeps_the_standoff():
    scenario = standoff.load_scenario(str(EXAMPLE))
    scenario.steps = 80
    result = standoff.optimize(scenario, starts=["gvf", "gvf_rad"])
    assert result.criterion == "log_det"
    assert result.stop_reason in ("SUCCESS", "FTOL_REACHED", "XTOL_REACHED")
    trajectory = result.trajectory
    assert trajectory.rows == 81
    # No aircraft inside the 300 m standoff at any epoch (1 mm tolerance).
    assert np.min(np.asarray(trajectory.range_m)[1:]) >= 300.0 - 1e-3
    # The value reported is the library's log det J_K of the trajectory returned.
    history = standoff.scenario_information(scenario, trajectory)
    assert result.criterion_value == pytest.approx(history.log_det[-1], rel=1e-9)
    for start in result.starts:
        if start.start_violation_m <= 1e-3:
            assert result.criterion_value >= start.start_criterion
    assert result.speed_mps.shape == (result.blocks, 2)
    assert result.gradient_relative_error < 1e-4


def test_bad_criterion_is_a_value_error():
    scenario = standoff.load_scenario(str(EXAMPLE))
    with pytest.raises(ValueError, match="criterion"):
        standoff.optimize(scenario, criterion="logdet")


@needs_nlopt
def test_no_convergence_is_a_runtime_error_with_the_reason():
    scenario = standoff.load_scenario(str(EXAMPLE))
    scenario.steps = 40
    with pytest.raises(RuntimeError, match="MAXEVAL_REACHED"):
        standoff.optimize(scenario, starts=["gvf_rad"], max_evaluations=2)
