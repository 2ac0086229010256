#pragma once
// Closed-loop simulation of a team of aircraft orbiting a target under a coordination policy
// (Sec. II, Eqs. 1–13). The trajectory does not depend on the sensor (docs/design.md, fact 1).
#include <Eigen/Core>
#include <string>
#include <vector>

#include "standoff/information/fisher.hpp"
#include "standoff/kinematics.hpp"
#include "standoff/policies/policy.hpp"
#include "standoff/sensing/range_bearing.hpp"

namespace standoff {

struct TimeOptions {
  double step_s = 1.0;  // T_s
  int steps = 450;      // trajectory rows k = 0..steps
};

struct TargetOptions {
  Eigen::Vector2d position_m{0.0, 0.0};
  Eigen::Vector2d velocity_mps{10.0, 0.0};  // zero for a static target
};

struct EstimationOptions {
  TargetModel target_model = TargetModel::constant_velocity;
  // Unset: the model's default prior (none for static; Eq. 36 for constant velocity).
  std::optional<double> prior_position_sigma_m;
  std::optional<double> prior_velocity_sigma_mps;
  // Process noise (beyond the paper, which uses a deterministic target; Sec. VI points to the
  // posterior CRLB). Unset or 0: none. Constant velocity: discrete white-noise acceleration of
  // standard deviation σ_a held over each step, Q = σ_a² Γ Γᵀ with Γ = [T²/2 I₂; T I₂].
  // Static: a position random walk of σ_p per step, Q = σ_p² I₂.
  std::optional<double> process_noise_acceleration_sigma_mps2;  // constant_velocity only
  std::optional<double> process_noise_position_sigma_m;         // static only
  InformationOptions information_options(double step_s) const;
};

// Everything a run needs; what a scenario file describes. Plain struct with defaults.
struct Scenario {
  TimeOptions time;
  TargetOptions target;
  Eigen::Vector2d wind_velocity_mps{0.0, 0.0};
  std::vector<AircraftSpec> aircraft;  // initial state and limits of each aircraft
  PolicyParameters policy;
  RangeBearingSensor sensor;
  EstimationOptions estimation;

  // Throws InputError naming the field ("aircraft[2].speed_limits_mps", "policy.standoff_m", ...).
  void validate() const;
};

// One row per step k = 0..steps. Commands in row k are those applied over [k, k+1]; the last
// row holds what the policy would command next (not applied).
struct Trajectory {
  double step_s = 1.0;
  Eigen::VectorXd time_s;                                             // k T_s
  Eigen::MatrixXd x_m, y_m, heading_rad, speed_mps, turn_rate_radps;  // rows k, cols aircraft
  Eigen::Matrix<bool, Eigen::Dynamic, Eigen::Dynamic> placed;         // placed by the policy
  Eigen::VectorXd target_x_m, target_y_m;
  Eigen::MatrixXd range_m, theta_rad;  // polar position of each aircraft seen from the target
  Eigen::VectorXd gamma_rad;  // wrap(θ₂ − θ₁) in (−π, π]; empty unless 2 aircraft

  int rows() const { return static_cast<int>(time_s.size()); }
  int aircraft() const { return static_cast<int>(x_m.cols()); }
  // Sensing geometry of epochs k = 1..steps (row 0, the initial state, is not sensed).
  SensingGeometry sensing_geometry() const;
};

// Runs the scenario. Throws InputError for an invalid scenario and InfeasibleError (naming the
// step, the speeds and the scenario keys) when the policy has no solution, e.g. a target with
// wind as fast as the aircraft's commanded speed.
Trajectory simulate(const Scenario& scenario);

}  // namespace standoff
