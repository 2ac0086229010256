"""standoff.attainment: verdicts and findings of "Is the bound attained?" on estimators.csv.

Synthetic tables (no compiled library): each verdict boundary is placed on purpose, and the
findings must quote the table's numbers, so that changing a number changes the text.
"""
import math

import numpy as np
import pytest

from standoff import attainment
from standoff.report import write_report
from standoff.tables import ARTIFACTS, Table


def _table(rows):
    columns = ARTIFACTS["estimators"].columns
    data = {c: [] for c in columns}
    defaults = dict(runs=1000, k=450, rmse_position_m=0.67, rmse_position_se_m=0.011,
                    crlb_position_m=0.67, position_ratio=1.0, position_ratio_se=0.016,
                    rmse_velocity_mps=0.05, crlb_velocity_mps=0.05, velocity_ratio=1.0,
                    anees=1.0, anees_lower_95=0.96, anees_upper_95=1.04,
                    epochs_anees_outside_band=12, runs_diverged_final=0, runs_ever_diverged=0,
                    position_ratio_k10=1.8, position_ratio_k50=1.2, settled_k=60,
                    epochs_scored=450)
    for row in rows:
        full = dict(defaults, **row)
        for c in columns:
            data[c].append(full[c])
    return Table({c: (np.array(v, dtype=str) if c in ("policy", "estimator", "init")
                      else np.array(v, dtype=float)) for c, v in data.items()},
                 name="estimators")


def test_verdict_boundaries_are_three_standard_errors_and_ten_percent():
    se = 0.01
    assert attainment.verdict(1.0 + 3 * se, se) == attainment.ATTAINED
    assert attainment.verdict(1.0 + 3.01 * se, se) == attainment.NEARLY
    assert attainment.verdict(1.10 + 3 * se, se) == attainment.NEARLY
    assert attainment.verdict(1.10 + 3.01 * se, se) == attainment.NOT_ATTAINED
    assert attainment.verdict(1.0 - 3.01 * se, se) == attainment.BELOW
    assert attainment.verdict(math.nan, se) == attainment.NOT_ATTAINED


def test_findings_quote_the_table():
    table = _table([
        dict(policy="gvf", sigma_hat=0.1, estimator="ekf", init="prior", position_ratio=46.7,
             position_ratio_se=1.5, runs_diverged_final=683, anees=1.1e5),
        dict(policy="gvf", sigma_hat=0.1, estimator="ekf", init="measurements",
             position_ratio_k10=2.5),
        dict(policy="gvf", sigma_hat=10.0, estimator="ekf", init="measurements",
             position_ratio_k10=1.3),
        dict(policy="gvf", sigma_hat=0.1, estimator="mle", init="measurements", runs=100,
             position_ratio=1.02, position_ratio_se=0.05),
    ])
    text = " ".join(attainment.findings({"estimators": table}))
    assert "683 of 1000 runs end diverged" in text and "r = 46.7" in text
    assert "up to 2.500 at k = 10 (μ_gvf, σ̂ = 0.1)" in text
    assert "σ̂ = 0.1: σ_R = r_min σ_θ/σ̂ = 52.4 m" in text
    assert "batch MLE attains the bound in 1 of 1" in text
    # The text follows the data: fewer diverged runs, another sentence.
    table["runs_diverged_final"] = np.where(table["init"] == "prior", 12.0,
                                            table["runs_diverged_final"])
    assert "12 of 1000 runs end diverged" in " ".join(attainment.findings({"estimators": table}))
    # Within 10 % at k = 10 everywhere: the text says so instead of an excess.
    table["position_ratio_k10"] = np.full(table.nrows, 1.02)
    table["position_ratio_k50"] = np.full(table.nrows, 1.01)
    assert "within 10 % of the bound already at k = 10 in every case" in " ".join(
        attainment.findings({"estimators": table}))


def test_report_has_the_section_with_a_verdict_per_row(tmp_path):
    table = _table([
        dict(policy="rad", sigma_hat=1.0, estimator="ekf", init="prior", position_ratio=3.0,
             position_ratio_se=0.2),
        dict(policy="rad", sigma_hat=1.0, estimator="ekf", init="measurements",
             anees=1.2),
    ])
    result = write_report(tmp_path, {"estimators": table})
    html = result["html"].read_text(encoding="utf-8")
    markdown = result["markdown"].read_text(encoding="utf-8")
    assert "Is the bound attained?" in html and "Is the bound attained?" in markdown
    assert [o.verdict for o in result["attainment"]] == [attainment.NOT_ATTAINED,
                                                         attainment.ATTAINED]
    assert "1.2 [0.960, 1.040] (outside)" in markdown  # inconsistent ANEES is marked
    assert "**not attained**" in markdown and "**attained**" in markdown
    checklist = (tmp_path / "checklist.csv").read_text(encoding="utf-8")
    assert "estimators.rad.1.ekf_prior" in checklist
    # Without the table the section says so instead of inventing rows.
    empty = write_report(tmp_path, {})
    assert "estimators.csv missing" in empty["markdown"].read_text(encoding="utf-8")
    assert empty["attainment"] == []


@pytest.mark.parametrize("column", ["position_ratio", "position_ratio_se"])
def test_a_missing_number_is_not_attained(column):
    table = _table([dict(policy="gvf", sigma_hat=1.0, estimator="ekf", init="measurements")])
    table[column] = np.array([math.nan])
    [outcome] = attainment.run_attainment_checks({"estimators": table})
    assert outcome.verdict == attainment.NOT_ATTAINED


def test_rows_that_fall_short_say_why_when_the_cause_is_known():
    """checklist.csv's `why`: the prior-initialised EKF's stated cause on its rows that fall
    short; attained rows, and other estimators (no single cause), leave it empty."""
    base = dict(policy="gvf", sigma_hat=1.0, position_ratio_se=0.016)
    table = _table([dict(base, estimator="ekf", init="prior", position_ratio=5.0),
                    dict(base, estimator="ekf", init="prior", position_ratio=1.08),
                    dict(base, estimator="ekf", init="prior", position_ratio=1.0),
                    dict(base, estimator="mle", init="measurements", position_ratio=5.0)])
    outcomes = attainment.run_attainment_checks({"estimators": table})
    assert [o.verdict for o in outcomes] == [attainment.NOT_ATTAINED, attainment.NEARLY,
                                             attainment.ATTAINED, attainment.NOT_ATTAINED]
    reason = attainment.WHY[("ekf", "prior")]
    assert [o.why for o in outcomes] == [reason, reason, "", ""]
    # the sentence states the cause the report's findings give for these rows
    findings = " ".join(attainment.findings({"estimators": table}))
    assert "linearise the measurements about a point ~1000 m from the truth" in findings
    assert "linearise the measurements about a point ~1000 m from the truth" in reason
