"""standoff.sweep() and the sweep figures of standoff.figures (docs/sweeps.md)."""
from __future__ import annotations

import math
from pathlib import Path

import numpy as np
import pytest

import standoff

pytestmark = pytest.mark.skipif(not standoff.HAVE_CORE, reason="standoff._core is not built")

EXAMPLES = Path(__file__).resolve().parents[2] / "examples"


def spec(**extra):
    tree = {
        "base": str(EXAMPLES / "fig3_gvf.toml"),
        "metrics": ["final_eta_hat", "final_rho_max_m", "min_range_m"],
        "axis": [{"key": "policy.name", "values": ["gvf", "gvf_rad"]},
                 {"key": "sensor.sigma_hat", "logspace": [0.1, 10, 3]},
                 {"key": "time.steps", "values": [100]}],
    }
    tree.update(extra)
    return tree


def test_sweep_returns_columns_matching_single_runs():
    table = standoff.sweep(spec())
    columns = table if isinstance(table, dict) else {c: table[c].to_numpy() for c in table.columns}
    assert list(columns)[:5] == ["case", "status", "policy.name", "sensor.sigma_hat", "time.steps"]
    assert len(columns["case"]) == 6
    assert (columns["status"] == "ok").all()
    assert columns["policy.name"].tolist() == ["gvf"] * 3 + ["gvf_rad"] * 3
    # Reference: the same case run through standoff.simulate + scenario_information.
    scenario = standoff.load_scenario(str(EXAMPLES / "fig3_gvf.toml"))
    tree = scenario.to_dict()
    tree["time"]["steps"] = 100
    tree["sensor"]["range_sigma_m"] = 300 * math.radians(1.0) / 10.0  # sigma_hat = 10
    single = standoff.Scenario.from_dict(tree)
    history = standoff.scenario_information(single, standoff.simulate(single))
    # The sweep's σ_R is r_min σ_θ / σ̂ computed in C++: equal to ~1 ulp, so 1e-12 relative.
    assert columns["final_eta_hat"][2] == pytest.approx(history.eta_hat[-1], rel=1e-12)
    assert columns["final_rho_max_m"][2] == pytest.approx(history.rho_max_m[-1], rel=1e-12)
    assert np.isfinite(columns["min_range2_m"]).all()


def test_sweep_accepts_toml_text_and_records_invalid_cases():
    text = (f'base = "{EXAMPLES / "fig3_gvf.toml"}"\nmetrics = ["final_eta_hat"]\n'
            '[[axis]]\nkey = "policy.standoff_m"\nvalues = [300, -1]\n')
    table = standoff.sweep(text, threads=2)
    status = np.asarray(table["status"]).astype(str)
    assert status.tolist() == ["ok", "invalid"]
    assert "policy.standoff_m = -1" in str(np.asarray(table["error"])[1])
    assert math.isnan(float(np.asarray(table["final_eta_hat"])[1]))


def test_bad_spec_raises_value_error_naming_the_key():
    with pytest.raises(ValueError, match=r"metrics\[1\] = \"final_eta\": unknown metric"):
        standoff.sweep(spec(metrics=["final_eta"]))


def test_sweep_figures_line_and_heat_map():
    from standoff import figures

    table = standoff.sweep(spec())
    fig = figures.sweep_line(table, "final_eta_hat", "sensor.sigma_hat", by="policy.name")
    ax = fig.axes[0]
    assert len(ax.lines) == 2 and ax.get_xscale() == "log" and ax.get_ylabel() == "final_eta_hat"
    heat = standoff.sweep(spec(axis=[{"key": "policy.separation_deg", "linspace": [0, 180, 4]},
                                     {"key": "sensor.sigma_hat", "logspace": [0.01, 100, 3]},
                                     {"key": "time.steps", "values": [60]}]))
    fig = figures.sweep_heatmap(heat, "final_eta_hat", "policy.separation_deg", "sensor.sigma_hat")
    mesh = fig.axes[0].collections[0]
    assert mesh.get_array().shape == (3 * 4,) or mesh.get_array().shape == (3, 4)
    # A second axis still varying is refused, not silently mixed.
    with pytest.raises(ValueError, match="repeats"):
        figures.sweep_line(heat, "final_eta_hat", "sensor.sigma_hat")
