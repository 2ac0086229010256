// μ_ideal (Sec. II, Eq. 13): the configuration [r_des, …, r_des] with aircraft i at polar angle
// θ_1 + (i−1) γ_des, rotating rigidly about the (moving) target at ω = u_nom,1 / r_des, θ_1
// starting at aircraft 1's initial polar angle. Realised by direct specification: every row,
// including row 0, is placed. Any team size N ≥ 1.
//
// Recorded state and commands are those of the required motion: the air velocity
// a = ω r_des e_θ + v_m, so heading = direction of a, speed = |a| (not limited), turn rate
// = (a × ȧ)/|a|² with ȧ = −ω² r_des e_r.
#include <cmath>

#include "policy_helpers.hpp"
#include "standoff/policies/registry.hpp"

namespace standoff {
namespace {

double angular_rate_radps(const PolicyContext& step, const PolicyParameters& parameters) {
  return step.aircraft.front().nominal_speed_mps / parameters.standoff_m;  // ω = u_nom / r_des
}

// Air velocity of the rigid motion, a = ω r_des e_θ + v_m (ṗ = a − v_m = ω r_des e_θ).
Eigen::Vector2d required_air_velocity(double theta_rad, double rate_radps, double standoff_m,
                                      const Eigen::Vector2d& target_air_velocity_mps) {
  return rate_radps * standoff_m * Eigen::Vector2d(-std::sin(theta_rad), std::cos(theta_rad)) +
         target_air_velocity_mps;
}

class IdealPolicy final : public Policy {
 public:
  explicit IdealPolicy(const PolicySetup& setup) : parameters_(setup.parameters) {}
  std::string_view name() const override { return "ideal"; }

  void place(const PolicyContext& step, std::span<AircraftState> states,
             std::span<bool> placed) override {
    if (step.step == 0) {
      const Eigen::Vector2d relative = states.front().position_m - step.target_position_m;
      initial_theta_rad_ = std::atan2(relative.y(), relative.x());
    }
    const double rate_radps = angular_rate_radps(step, parameters_);
    // Eq. 13: θ_1(k) = θ_1(0) + k T_s ω, θ_i = θ_1 + (i−1) γ_des, r_i = r_des.
    const double lead_theta_rad = initial_theta_rad_ + step.step * step.step_s * rate_radps;
    const Eigen::Vector2d drift = step.target_air_velocity_mps();
    for (std::size_t i = 0; i < states.size(); ++i) {
      const double theta_rad =
          wrap_angle_rad(lead_theta_rad + static_cast<double>(i) * parameters_.separation_rad);
      states[i].position_m =
          step.target_position_m +
          parameters_.standoff_m * Eigen::Vector2d(std::cos(theta_rad), std::sin(theta_rad));
      const Eigen::Vector2d air =
          required_air_velocity(theta_rad, rate_radps, parameters_.standoff_m, drift);
      states[i].heading_rad = std::atan2(air.y(), air.x());
      placed[i] = true;
    }
  }

  void command(const PolicyContext& step, std::span<const AircraftState> states,
               std::span<AircraftCommand> commands) override {
    const double rate_radps = angular_rate_radps(step, parameters_);
    const Eigen::Vector2d drift = step.target_air_velocity_mps();
    for (std::size_t i = 0; i < states.size(); ++i) {
      const Eigen::Vector2d relative = states[i].position_m - step.target_position_m;
      const double theta_rad = std::atan2(relative.y(), relative.x());
      const Eigen::Vector2d air =
          required_air_velocity(theta_rad, rate_radps, parameters_.standoff_m, drift);
      // ȧ = −ω² r_des e_r; ψ̇ = (a × ȧ)/|a|².
      const Eigen::Vector2d air_rate = -rate_radps * rate_radps * parameters_.standoff_m *
                                       Eigen::Vector2d(std::cos(theta_rad), std::sin(theta_rad));
      const double speed_sq = air.squaredNorm();
      commands[i].speed_mps = std::sqrt(speed_sq);
      commands[i].turn_rate_radps =
          speed_sq > 0.0 ? (air.x() * air_rate.y() - air.y() * air_rate.x()) / speed_sq : 0.0;
    }
  }

 private:
  PolicyParameters parameters_;
  double initial_theta_rad_ = 0.0;  // θ_1 at k = 0
};

}  // namespace

PolicyDefinition ideal_policy_definition() {
  PolicyDefinition definition;
  definition.name = "ideal";
  definition.summary =
      "mu_ideal: the rigid configuration [r_des, ..., r_des] at phase steps gamma_des, rotating "
      "at u_nom/r_des (Eq. 13); places aircraft, ignores limits; the reference of eta_hat";
  definition.places_aircraft = true;
  definition.flies_vector_field = false;
  definition.validate = [](const PolicySetup& setup) {
    policies_detail::require_any_aircraft(setup.aircraft_count, "ideal");
  };
  definition.make = [](const PolicySetup& setup) -> std::unique_ptr<Policy> {
    return std::make_unique<IdealPolicy>(setup);
  };
  return definition;
}

}  // namespace standoff
