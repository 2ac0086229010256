#include "standoff/kinematics.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace standoff {

double wrap_angle_rad(double angle_rad) {
  constexpr double pi = std::numbers::pi;
  if (angle_rad > -pi && angle_rad <= pi) return angle_rad;
  // remainder() maps to [−π, π]; move the −π end to +π so the range is (−π, π].
  const double wrapped = std::remainder(angle_rad, 2.0 * pi);
  return wrapped <= -pi ? wrapped + 2.0 * pi : wrapped;
}

double sinc(double x) {
  // |x| < 1e-3: 1 − x²/6 + x⁴/120 has truncation error x⁶/5040 < 2e-22, far below round-off.
  if (std::abs(x) < 1e-3) {
    const double x2 = x * x;
    return 1.0 - x2 / 6.0 * (1.0 - x2 / 20.0);
  }
  return std::sin(x) / x;
}

AircraftState propagate(const AircraftState& state, const AircraftCommand& command,
                        const Eigen::Vector2d& wind_velocity_mps, double step_s) {
  // Eqs. 1–4 integrated exactly under a zero-order hold on (u₁, u₂).
  const double half_turn_rad = 0.5 * command.turn_rate_radps * step_s;
  const double mid_heading_rad = state.heading_rad + half_turn_rad;
  const double chord_m = command.speed_mps * step_s * sinc(half_turn_rad);
  AircraftState next;
  next.position_m =
      state.position_m +
      chord_m * Eigen::Vector2d(std::cos(mid_heading_rad), std::sin(mid_heading_rad)) +
      wind_velocity_mps * step_s;
  next.heading_rad = wrap_angle_rad(state.heading_rad + 2.0 * half_turn_rad);
  return next;
}

AircraftCommand saturate(const AircraftCommand& command, const AircraftLimits& limits) {
  return {std::clamp(command.speed_mps, limits.min_speed_mps, limits.max_speed_mps),
          std::clamp(command.turn_rate_radps, -limits.turn_rate_limit_radps,
                     limits.turn_rate_limit_radps)};
}

Eigen::Vector2d ground_velocity(double heading_rad, double speed_mps,
                                const Eigen::Vector2d& wind_velocity_mps) {
  return speed_mps * Eigen::Vector2d(std::cos(heading_rad), std::sin(heading_rad)) +
         wind_velocity_mps;
}

}  // namespace standoff
