#pragma once
// Orbit-coordination policies (Sec. II): μ_gvf, μ_rad, μ_gvf_rad, μ_ideal, chosen by name.
//
// A policy is a small stateful plug-in behind the interface below, made by make_policy(). Each
// step k the simulation asks it for the commands u_k of every aircraft (held over [k, k+1]),
// integrates them exactly (propagate()), and then lets the policy "place" aircraft at k+1 — the
// closed-loop transition of Eq. 5 realised by direct specification, which μ_rad and μ_ideal use
// and which ignores the aircraft's limits by design. Adding a policy: one new class and one row
// in make_policy(); nothing else changes.
#include <Eigen/Core>
#include <cmath>
#include <memory>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "standoff/kinematics.hpp"

namespace standoff {

struct PolicyParameters {
  std::string name = "gvf";            // "gvf" | "rad" | "gvf_rad" | "ideal"
  double standoff_m = 300.0;           // r_des (= r_min of Sec. III) > 0
  double separation_rad = M_PI / 2.0;  // γ_des
  double heading_gain_per_s = 1.0;     // k_a of Eq. 8 (docs/design.md)
  double phase_gain = 0.01275;         // k_p of Eq. 9 (docs/design.md calibration)
};

// Everything a policy may know at step k besides the aircraft states (perfect information).
struct PolicyStep {
  int step = 0;         // k
  double step_s = 1.0;  // T_s
  Eigen::Vector2d target_position_m{0.0, 0.0};
  Eigen::Vector2d target_velocity_mps{0.0, 0.0};
  Eigen::Vector2d wind_velocity_mps{0.0, 0.0};
  std::span<const AircraftSpec> aircraft;  // limits and nominal speed of each aircraft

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

  // Throws InputError (field "aircraft") when the policy is not defined for a team of this size.
  virtual void check_team_size(int aircraft_count) const = 0;

  // Commands of every aircraft for step k, from the states at k (one per aircraft, in order).
  // Throws InfeasibleError when the policy has no solution (e.g. |v_m| ≥ commanded speed).
  virtual void command(const PolicyStep& step, std::span<const AircraftState> states,
                       std::span<AircraftCommand> commands) = 0;

  // Called with the states at step k — the initial states for k = 0, otherwise the states
  // propagated from k−1 — before command(). The policy may overwrite states ("place" the
  // aircraft, ignoring their limits) and must then set placed[i] = true for each one it moved.
  // Default: places nothing.
  virtual void place(const PolicyStep& step, std::span<AircraftState> states,
                     std::span<bool> placed);

  // Whether place() may move aircraft at all (μ_rad, μ_ideal).
  virtual bool places_aircraft() const { return false; }

 protected:
  Policy() = default;
};

// The policy named parameters.name with those parameters. Throws
// InputError("policy.name", name, "one of gvf, rad, gvf_rad, ideal") for an unknown name, and
// InputError naming the policy.* field for parameters out of their domain.
std::unique_ptr<Policy> make_policy(const PolicyParameters& parameters);

// The names make_policy() accepts, in the order of the paper (gvf, rad, gvf_rad, ideal).
std::span<const std::string_view> available_policies();

}  // namespace standoff
