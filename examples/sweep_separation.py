"""Sweep the desired phase separation gamma_des over [0, 90] deg for mu_gvf and mu_rad and plot
the final information eta_hat_450 at three sensor ratios sigma_hat.

The set-up is that of Sec. V.B: both aircraft start on the 300 m circle at theta_1 = 0 and
theta_2 = gamma_des with the vector field's heading, written with the scenario's on-orbit start
(``"start": {"on_orbit": True, "polar_angle_deg": ...}``) instead of an atan2 by hand. At
gamma_des = 0 both start at one point, as in the paper; standoff warns about that (a
UserWarning) and runs it.

Run after the build (see README):
    PYTHONPATH=build/python /usr/bin/python3 examples/sweep_separation.py --out out/sweep.png

Each (policy, gamma_des) trajectory is simulated once; the information basis then evaluates
every sigma_hat at the cost of a 4x4 determinant (docs/design.md, fact 2).
"""
import argparse
import math
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

import standoff  # noqa: E402  (the public package only)

STANDOFF_M = 300.0
BEARING_SIGMA_RAD = math.radians(1.0)
SIGMA_HATS = np.array([0.01, 1.0, 100.0])


def scenario(policy: str, separation_deg: float) -> "standoff.Scenario":
    """Both aircraft on the 300 m circle at theta_1 = 0, theta_2 = gamma_des (Sec. V.B)."""
    aircraft = [{"start": {"on_orbit": True, "polar_angle_deg": theta_deg}}
                for theta_deg in (0.0, separation_deg)]
    return standoff.Scenario.from_dict({
        "time": {"step_s": 1.0, "steps": 450},
        "target": {"position_m": [0.0, 0.0], "velocity_mps": [10.0, 0.0]},
        "aircraft": aircraft,
        "policy": {"name": policy, "standoff_m": STANDOFF_M, "separation_deg": separation_deg},
        "estimation": {"target_model": "constant_velocity"},
    })


def sweep(separations_deg):
    results = {}
    for policy in ("gvf", "rad"):
        eta = np.empty((len(separations_deg), len(SIGMA_HATS)))
        for i, separation in enumerate(separations_deg):
            case = scenario(policy, float(separation))
            trajectory = standoff.simulate(case)
            # The scenario's own information options (its estimation model at its step).
            basis = standoff.InformationBasis(trajectory.sensing_geometry(),
                                              case.information_options())
            eta[i] = basis.eta_hat(basis.epochs, SIGMA_HATS, STANDOFF_M, BEARING_SIGMA_RAD)
            print(f"{policy:>4} gamma_des = {separation:5.1f} deg: eta_hat_450 = "
                  + ", ".join(f"{v:.4f}" for v in eta[i]), file=sys.stderr)
        results[policy] = eta
    return results


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--out", default="sweep_separation.png", help="figure file (PNG or SVG)")
    parser.add_argument("--points", type=int, default=19, help="gamma_des samples in [0, 90] deg")
    args = parser.parse_args()
    if args.points < 2:
        print("sweep_separation: --points must be >= 2", file=sys.stderr)
        return 2
    separations = np.linspace(0.0, 90.0, args.points)
    results = sweep(separations)
    figure, axes = plt.subplots(1, len(SIGMA_HATS), figsize=(10, 3.4), sharey=True, constrained_layout=True)
    for j, (axis, sigma_hat) in enumerate(zip(axes, SIGMA_HATS)):
        for policy, style in (("gvf", "-o"), ("rad", "--s")):
            axis.plot(separations, results[policy][:, j], style, markersize=3, label=rf"$\mu_{{\rm {policy}}}$")
        axis.set_title(rf"$\hat\sigma = {sigma_hat:g}$")
        axis.set_xlabel(r"$\gamma_{des}$ [deg]")
        axis.grid(alpha=0.3)
    axes[0].set_ylabel(r"$\hat\eta_{450}$")
    axes[0].legend()
    figure.savefig(args.out, dpi=150)
    print(f"wrote {args.out} (standoff {standoff.__version__})", file=sys.stderr)
    return 0


if __name__ == "__main__":
    sys.exit(main())
