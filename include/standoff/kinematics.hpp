#pragma once
// Aircraft kinematics of Sec. II (Eqs. 1–4): a unicycle with commanded airspeed u₁ and turn
// rate u₂, flying in a constant wind, integrated exactly under a zero-order hold.
#include <Eigen/Core>

namespace standoff {

struct AircraftLimits {
  double min_speed_mps = 15.0;          // v_min > 0
  double max_speed_mps = 25.0;          // v_max ≥ v_min
  double turn_rate_limit_radps = 0.2;   // ω_max > 0: |u₂| ≤ ω_max
};

// Initial state and limits of one aircraft, as a scenario file gives them.
struct AircraftSpec {
  Eigen::Vector2d position_m{0.0, 0.0};
  double heading_rad = 0.0;  // ψ, counter-clockwise from +x
  AircraftLimits limits;
  double nominal_speed_mps = 20.0;  // u_nom of Eq. 9
};

struct AircraftState {
  Eigen::Vector2d position_m{0.0, 0.0};
  double heading_rad = 0.0;
};

struct AircraftCommand {
  double speed_mps = 0.0;        // u₁, airspeed
  double turn_rate_radps = 0.0;  // u₂
};

}  // namespace standoff
