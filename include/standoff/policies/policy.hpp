#pragma once
// Orbit-coordination policies (Sec. II): μ_gvf, μ_rad, μ_gvf_rad, μ_ideal, and any registered
// later, chosen by name (policies/registry.hpp).
//
// A policy is a small stateful plug-in behind the interface below, made by make_policy(). Each
// step k the simulation asks it for the commands u_k of every aircraft (held over [k, k+1]),
// integrates them exactly (propagate()), and then lets the policy "place" aircraft at k+1 — the
// closed-loop transition of Eq. 5 realised by direct specification, which μ_rad and μ_ideal use
// and which ignores the aircraft's limits by design. Adding a policy: one new source file that
// defines the class and its PolicyDefinition, and one line in registry.cpp's list.
#include <Eigen/Core>
#include <cmath>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>
#include <span>
#include <string>
#include <string_view>

#include "standoff/kinematics.hpp"
#include "standoff/sensing/sensor_model.hpp"
#include "standoff/terrain/elevation.hpp"

namespace standoff {

class InformationFilter;

// A belief of the target's state at step k: what an estimator in the loop knows after the
// measurements of row k (knowledge = "estimate" of the info policy). The policies module sits
// below estimation/ (docs/design.md), so the loop's owner (the Monte Carlo driver, or
// simulate_estimated() of estimation/) runs the estimator and hands the policy this plain value
// through PolicyContext::estimate (Simulation::set_target_estimate()).
struct TargetEstimate {
  Eigen::Vector2d position_m{0.0, 0.0};    // the estimate's mean
  Eigen::Vector2d velocity_mps{0.0, 0.0};  // 0 for the static model
  // The inverse of the estimate's covariance, d×d (d = 2 static, 4 constant velocity; the order
  // of InformationFilter: x, y, ẋ, ẏ). Zero when the estimator has no estimate yet.
  Eigen::MatrixXd information;
};

// The [policy] section: the keys every policy has, and the policy's own keys.
struct PolicyParameters {
  std::string name = "gvf";            // a registered policy: gvf, rad, gvf_rad, ideal, ...
  double standoff_m = 300.0;           // r_des (= r_min of Sec. III) > 0, a horizontal distance
  double separation_rad = M_PI / 2.0;  // γ_des (ignored by a policy that finds its own, info)
  // The policy's own keys, as a scenario file names them (e.g. {"phase_gain": 0.02}); a key
  // left out takes the policy's default. Each policy declares, validates and documents its keys
  // (PolicyDefinition); resolve_policy_options() returns them with every default filled in.
  nlohmann::json options = nlohmann::json::object();
  // The range no aircraft may come inside (m, horizontal); unset: standoff_m itself. A run whose
  // closest range is below it "came inside the standoff" (comes_inside_standoff below): simulate
  // warns, recommend ranks it inadmissible, the run plot marks it. `standoff recommend` writes it
  // when the standoff it recommends is larger than the user's minimum.
  std::optional<double> minimum_standoff_m;
  double minimum_range_m() const { return minimum_standoff_m.value_or(standoff_m); }
};

// The one definition of "came inside the minimum standoff", shared by simulate's warning,
// recommend's admissibility and the run plot: the closest horizontal range is below the minimum,
// by any amount (a turn-limited orbit that dips 0.3 m inside a 400 m minimum came inside).
inline bool comes_inside_standoff(double closest_range_m, double minimum_standoff_m) {
  return closest_range_m < minimum_standoff_m;
}

// Everything a policy may know at step k besides the aircraft states (perfect information of
// the target, as in the paper), plus the sensor and the team's current information.
struct PolicyContext {
  int step = 0;         // k
  double step_s = 1.0;  // T_s
  Eigen::Vector2d target_position_m{0.0, 0.0};
  Eigen::Vector2d target_velocity_mps{0.0, 0.0};
  Eigen::Vector2d wind_velocity_mps{0.0, 0.0};
  std::span<const AircraftSpec> aircraft;  // limits, nominal speed and altitude of each aircraft
  const SensorModel* sensor = nullptr;     // the scenario's sensor (always set by simulate())
  double target_altitude_m = 0.0;
  // The scenario's elevation grid ([terrain]) or nullptr, and whether the target's height is the
  // ground's (target.on_ground): for a policy that predicts what the sensor will see (info).
  const ElevationGrid* terrain = nullptr;
  bool target_on_ground = false;
  // J_k of the measurements up to row k (the filter's state before row k+1 is sensed). Set by
  // simulate() only for a policy whose definition says depends_on_sensor; nullptr otherwise.
  const InformationFilter* information = nullptr;
  // The estimate of the loop's estimator at row k, for a policy that plans_on_estimate(); set by
  // Simulation::set_target_estimate(), nullptr otherwise. The true target above stays the truth.
  const TargetEstimate* estimate = nullptr;

  // v_m = v_t − v_w (Eq. 3): the target's velocity relative to the air mass.
  Eigen::Vector2d target_air_velocity_mps() const {
    return target_velocity_mps - wind_velocity_mps;
  }
};

class Policy {
 public:
  virtual ~Policy() = default;
  Policy(const Policy&) = delete;
  Policy& operator=(const Policy&) = delete;
  Policy(Policy&&) = delete;
  Policy& operator=(Policy&&) = delete;

  // The name make_policy() knows it by ("gvf", ...).
  virtual std::string_view name() const = 0;

  // True when the policy plans on an estimate of the target rather than on its true state
  // (info with knowledge = "estimate"): the loop then waits for Simulation::set_target_estimate()
  // at every row before it asks for commands. Default: false (the paper's perfect information).
  virtual bool plans_on_estimate() const { return false; }

  // Commands of every aircraft for step k, from the states at k (one per aircraft, in order).
  // Throws InfeasibleError when the policy has no solution (e.g. |v_m| ≥ commanded speed).
  virtual void command(const PolicyContext& context, std::span<const AircraftState> states,
                       std::span<AircraftCommand> commands) = 0;

  // Called with the states at step k — the initial states for k = 0, otherwise the states
  // propagated from k−1 — before command(). The policy may overwrite states ("place" the
  // aircraft, ignoring their limits) and must then set placed[i] = true for each one it moved.
  // Default: places nothing.
  virtual void place(const PolicyContext& context, std::span<AircraftState> states,
                     std::span<bool> placed);

 protected:
  Policy() = default;
};

}  // namespace standoff
