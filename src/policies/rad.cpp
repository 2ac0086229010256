// μ_rad (Sec. II, Eqs. 10–11), two aircraft: holds the phase, gives up the range. Each step k
// the transverse speeds v_θ,des of the field (r_des, u_nom) are taken at both aircraft's actual
// positions; the slower aircraft flies the field at u_nom (Eqs. 7–8), the faster one is
// *placed* at k+1 on the radius r_des v_θ,max / v_θ,min (Eq. 11), at the slower aircraft's
// new polar angle plus the angular offset of step k (so γ stays constant), with the field's
// heading there. Placement ignores the speed and turn-rate limits by design; every placed row
// is marked. The command recorded for the placed aircraft is the field command it would have
// flown (its state is then overwritten).
#include <algorithm>
#include <cmath>

#include "policy_helpers.hpp"
#include "standoff/guidance/vector_field.hpp"
#include "standoff/policies/registry.hpp"

namespace standoff {
namespace {

class RadPolicy final : public Policy {
 public:
  explicit RadPolicy(const PolicySetup& setup)
      : parameters_(setup.parameters),
        heading_gain_per_s_(setup.options.at("heading_gain_per_s").get<double>()) {}
  std::string_view name() const override { return "rad"; }

  void command(const PolicyContext& step, std::span<const AircraftState> states,
               std::span<AircraftCommand> commands) override {
    // Eqs. 10–11 at step k, applied at k+1 by place().
    const policies_detail::TransverseRanking ranking =
        policies_detail::rank_transverse_speeds(step, states, parameters_.standoff_m, name());
    double range_m[2], theta_rad[2];
    policies_detail::polar_positions(step, states, range_m, theta_rad);
    placement_.placed = ranking.faster;
    placement_.reference = ranking.slower;
    placement_.radius_m = ranking.radius_m;
    placement_.offset_rad = wrap_angle_rad(theta_rad[ranking.faster] - theta_rad[ranking.slower]);
    pending_ = true;
    // Both fly the field (r_des) at u_nom; the faster one's resulting state is overwritten.
    for (int i = 0; i < 2; ++i) {
      const AircraftSpec& spec = step.aircraft[i];
      const double speed =
          std::clamp(spec.nominal_speed_mps, spec.limits.min_speed_mps, spec.limits.max_speed_mps);
      commands[i] =
          policies_detail::field_command_or_throw(step, i, states[i], speed, parameters_.standoff_m,
                                                  heading_gain_per_s_, name())
              .command;
    }
  }

  void place(const PolicyContext& step, std::span<AircraftState> states,
             std::span<bool> placed) override {
    if (!pending_) return;  // k = 0: nothing computed yet
    pending_ = false;
    const AircraftState& reference = states[placement_.reference];
    const Eigen::Vector2d relative = reference.position_m - step.target_position_m;
    const double theta_rad = std::atan2(relative.y(), relative.x()) + placement_.offset_rad;
    AircraftState& moved = states[placement_.placed];
    moved.position_m =
        step.target_position_m +
        placement_.radius_m * Eigen::Vector2d(std::cos(theta_rad), std::sin(theta_rad));
    // Heading: the field's (r_des, u_nom) heading at the new position.
    const AircraftSpec& spec = step.aircraft[placement_.placed];
    const double speed =
        std::clamp(spec.nominal_speed_mps, spec.limits.min_speed_mps, spec.limits.max_speed_mps);
    const std::optional<FieldGuidance> field =
        evaluate_field(moved.position_m - step.target_position_m, step.target_air_velocity_mps(),
                       speed, parameters_.standoff_m);
    if (!field) policies_detail::throw_outrun(step, placement_.placed, speed, name());
    moved.heading_rad = field->heading_rad;
    placed[placement_.placed] = true;
  }

 private:
  struct Placement {
    int placed = 0;     // i_max (0-based)
    int reference = 1;  // i_min
    double radius_m = 0.0;
    double offset_rad = 0.0;  // θ_imax − θ_imin at step k
  };
  PolicyParameters parameters_;
  double heading_gain_per_s_;
  bool pending_ = false;
  Placement placement_;
};

}  // namespace

PolicyDefinition rad_policy_definition() {
  PolicyDefinition definition;
  definition.name = "rad";
  definition.summary =
      "mu_rad: two aircraft; the slower flies the vector field, the faster is placed on the "
      "Eq. 11 radius so the phase holds (Eqs. 10-11); places aircraft, not flyable";
  definition.keys = {policies_detail::heading_gain_key()};
  definition.places_aircraft = true;
  definition.validate = [](const PolicySetup& setup) {
    policies_detail::require_two_aircraft(setup.aircraft_count, "rad");
    policies_detail::check_heading_gain(setup);
  };
  definition.make = [](const PolicySetup& setup) -> std::unique_ptr<Policy> {
    return std::make_unique<RadPolicy>(setup);
  };
  return definition;
}

}  // namespace standoff
