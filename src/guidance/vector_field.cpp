#include "standoff/guidance/vector_field.hpp"

#include <algorithm>
#include <cassert>
#include <cmath>

namespace standoff {
namespace {

// Counter-clockwise perpendicular J v, J = [[0, −1], [1, 0]].
Eigen::Vector2d perpendicular(const Eigen::Vector2d& vector) { return {-vector.y(), vector.x()}; }

// e_r of the relative position; +x at the target itself (direction undefined there).
Eigen::Vector2d radial_unit(const Eigen::Vector2d& relative_position_m) {
  const double range_m = relative_position_m.norm();
  if (range_m > 0.0) return relative_position_m / range_m;
  return {1.0, 0.0};
}

}  // namespace

Eigen::Vector2d field_direction(const Eigen::Vector2d& relative_position_m, double standoff_m) {
  // Eq. 7: d = [−(r² − r_des²) e_r + 2 r r_des e_θ] / (r² + r_des²).
  assert(standoff_m > 0.0);
  const double range_m = relative_position_m.norm();
  const Eigen::Vector2d radial = radial_unit(relative_position_m);
  const double range_sq = range_m * range_m;
  const double standoff_sq = standoff_m * standoff_m;
  const double denominator = range_sq + standoff_sq;
  return (-(range_sq - standoff_sq) / denominator) * radial +
         (2.0 * range_m * standoff_m / denominator) * perpendicular(radial);
}

std::optional<double> field_scale(const Eigen::Vector2d& direction,
                                  const Eigen::Vector2d& target_air_velocity_mps,
                                  double speed_mps) {
  // Eq. 7: α² + 2α (d·v_m) + |v_m|² − u² = 0, positive root (|d| = 1).
  const double along = direction.dot(target_air_velocity_mps);
  const double excess = speed_mps * speed_mps - target_air_velocity_mps.squaredNorm();
  if (!(excess > 0.0)) return std::nullopt;  // |v_m| ≥ u (or NaN input): no positive root
  const double root = std::sqrt(along * along + excess);
  // α = −along + root; for along > 0 use the conjugate form to avoid cancellation.
  return along > 0.0 ? excess / (along + root) : root - along;
}

std::optional<FieldGuidance> evaluate_field(const Eigen::Vector2d& relative_position_m,
                                            const Eigen::Vector2d& target_air_velocity_mps,
                                            double speed_mps, double standoff_m) {
  FieldGuidance field;
  field.direction = field_direction(relative_position_m, standoff_m);
  const std::optional<double> scale =
      field_scale(field.direction, target_air_velocity_mps, speed_mps);
  if (!scale) return std::nullopt;
  field.scale_mps = *scale;
  field.desired_relative_velocity_mps = field.scale_mps * field.direction;
  const Eigen::Vector2d radial = radial_unit(relative_position_m);
  field.radial_speed_mps = field.desired_relative_velocity_mps.dot(radial);
  field.transverse_speed_mps = field.desired_relative_velocity_mps.dot(perpendicular(radial));
  // Eq. 8: the air velocity that realises α d relative to the target is α d + v_m.
  const Eigen::Vector2d air_velocity =
      field.desired_relative_velocity_mps + target_air_velocity_mps;
  field.heading_rad = std::atan2(air_velocity.y(), air_velocity.x());
  return field;
}

double field_heading_rate(const FieldGuidance& field, const Eigen::Vector2d& relative_position_m,
                          double heading_rad, double speed_mps,
                          const Eigen::Vector2d& target_air_velocity_mps, double standoff_m) {
  // Closed form derived in vector_field.hpp: ψ̇_des = α φ̇ / (α + d·v_m).
  const double range_m = relative_position_m.norm();
  if (!(range_m > 0.0)) return 0.0;  // exactly over the target: θ̇ undefined, ask for no turn
  const Eigen::Vector2d radial = relative_position_m / range_m;
  const Eigen::Vector2d relative_velocity =
      speed_mps * Eigen::Vector2d(std::cos(heading_rad), std::sin(heading_rad)) -
      target_air_velocity_mps;  // ṗ = u e_ψ − v_m (Eq. 3)
  const double range_rate_mps = radial.dot(relative_velocity);
  const double polar_rate_radps = perpendicular(radial).dot(relative_velocity) / range_m;
  const double direction_rate_radps =
      polar_rate_radps +
      2.0 * standoff_m * range_rate_mps / (range_m * range_m + standoff_m * standoff_m);
  // α + d·v_m = √((d·v_m)² + u² − |v_m|²) > 0 whenever α exists.
  const double root = field.scale_mps + field.direction.dot(target_air_velocity_mps);
  // In exact arithmetic root > 0; when |v_m| is within rounding of u, or d·v_m ≪ 0 cancels α,
  // it can round to 0 or below (found by fuzz/: an assertion here). Then ask for no
  // feed-forward turn: the heading law of Eq. 8 still steers onto ψ_des.
  if (!(root > 0.0)) return 0.0;
  return field.scale_mps * direction_rate_radps / root;
}

double heading_command(double heading_rad, double desired_heading_rad,
                       double desired_heading_rate_radps, double heading_gain_per_s,
                       double turn_rate_limit_radps) {
  // Eq. 8 with the heading error wrapped to (−π, π].
  const double error_rad = wrap_angle_rad(heading_rad - desired_heading_rad);
  return std::clamp(desired_heading_rate_radps - heading_gain_per_s * error_rad,
                    -turn_rate_limit_radps, turn_rate_limit_radps);
}

std::optional<FieldCommand> field_command(const AircraftState& state,
                                          const Eigen::Vector2d& target_position_m,
                                          const Eigen::Vector2d& target_air_velocity_mps,
                                          double speed_mps, double standoff_m,
                                          double heading_gain_per_s, const AircraftLimits& limits) {
  const Eigen::Vector2d relative_position_m = state.position_m - target_position_m;
  std::optional<FieldGuidance> field =
      evaluate_field(relative_position_m, target_air_velocity_mps, speed_mps, standoff_m);
  if (!field) return std::nullopt;
  FieldCommand result;
  result.field = *field;
  result.desired_heading_rate_radps =
      field_heading_rate(*field, relative_position_m, state.heading_rad, speed_mps,
                         target_air_velocity_mps, standoff_m);
  result.command.speed_mps = speed_mps;
  result.command.turn_rate_radps =
      heading_command(state.heading_rad, field->heading_rad, result.desired_heading_rate_radps,
                      heading_gain_per_s, limits.turn_rate_limit_radps);
  return result;
}

void phase_keeping_speeds(std::span<const double> theta_rad, std::span<const double> range_m,
                          std::span<const double> commanded_standoff_m, double standoff_m,
                          std::span<const double> nominal_speed_mps, double separation_rad,
                          double phase_gain, std::span<double> speed_mps) {
  const std::size_t count = theta_rad.size();
  assert(range_m.size() == count && commanded_standoff_m.size() == count &&
         nominal_speed_mps.size() == count && speed_mps.size() == count);
  // e_i = wrap(θ_{i+1} − θ_i − γ_des) for the pair (i, i+1).
  auto pair_error = [&](std::size_t lead) {
    return wrap_angle_rad(theta_rad[lead + 1] - theta_rad[lead] - separation_rad);
  };
  for (std::size_t i = 0; i < count; ++i) {
    const double ahead = i + 1 < count ? pair_error(i) : 0.0;
    const double behind = i > 0 ? pair_error(i - 1) : 0.0;
    const double commanded = commanded_standoff_m[i];
    const double range = std::max(range_m[i], 1e-9 * commanded);
    // Eq. 9: u_i = u_nom + k_p (r_{k,i,des}² / r_i²) r_des (e_i − e_{i−1}).
    const double ratio = (commanded / range) * (commanded / range);
    speed_mps[i] = nominal_speed_mps[i] + phase_gain * ratio * standoff_m * (ahead - behind);
  }
}

}  // namespace standoff
