// μ_gvf_rad (Sec. II, Eq. 12), two aircraft: the radius of Eq. 11 (field with r_des and u_nom
// at the actual positions) is *commanded* as the standoff of the faster aircraft's vector field,
// the slower one keeps r_des; speeds by Eq. 9 with each aircraft's commanded radius, turn rates
// by Eq. 8. Respects the limits.
#include <algorithm>

#include "policy_helpers.hpp"
#include "standoff/guidance/vector_field.hpp"
#include "standoff/policies/registry.hpp"

namespace standoff {
namespace {

class GvfRadPolicy final : public Policy {
 public:
  explicit GvfRadPolicy(const PolicySetup& setup)
      : parameters_(setup.parameters),
        heading_gain_per_s_(setup.options.at("heading_gain_per_s").get<double>()),
        phase_gain_(setup.options.at("phase_gain").get<double>()) {}
  std::string_view name() const override { return "gvf_rad"; }

  void command(const PolicyContext& context, std::span<const AircraftState> states,
               std::span<AircraftCommand> commands) override {
    // Eqs. 10–11: the faster aircraft's radius, from the field (r_des, u_nom).
    const policies_detail::TransverseRanking ranking =
        policies_detail::rank_transverse_speeds(context, states, parameters_.standoff_m, name());
    double standoff_m[2];
    standoff_m[ranking.faster] = ranking.radius_m;
    standoff_m[ranking.slower] = parameters_.standoff_m;

    double range_m[2], theta_rad[2], nominal_speed_mps[2], speed_mps[2];
    for (int i = 0; i < 2; ++i) nominal_speed_mps[i] = context.aircraft[i].nominal_speed_mps;
    policies_detail::polar_positions(context, states, range_m, theta_rad);
    // Eq. 9 with each aircraft's commanded radius in the ratio r_{k,i,des}²/r_i².
    phase_keeping_speeds(theta_rad, range_m, standoff_m, parameters_.standoff_m, nominal_speed_mps,
                         parameters_.separation_rad, phase_gain_, speed_mps);
    for (int i = 0; i < 2; ++i) {
      const AircraftLimits& limits = context.aircraft[i].limits;
      const double speed = std::clamp(speed_mps[i], limits.min_speed_mps, limits.max_speed_mps);
      // Eq. 12: the field with the commanded radius, then Eq. 8.
      commands[i] = policies_detail::field_command_or_throw(
                        context, i, states[i], speed, standoff_m[i], heading_gain_per_s_, name())
                        .command;
    }
  }

 private:
  PolicyParameters parameters_;
  double heading_gain_per_s_;
  double phase_gain_;
};

}  // namespace

PolicyDefinition gvf_rad_policy_definition() {
  PolicyDefinition definition;
  definition.name = "gvf_rad";
  definition.summary =
      "mu_gvf_rad: two aircraft; the faster one is commanded the Eq. 11 radius through its "
      "vector field (Eq. 12), both keep phase by speed (Eq. 9); flyable";
  definition.keys = {policies_detail::heading_gain_key(), policies_detail::phase_gain_key()};
  definition.validate = [](const PolicySetup& setup) {
    policies_detail::require_two_aircraft(setup.aircraft_count, "gvf_rad");
    policies_detail::check_heading_gain(setup);
    policies_detail::check_phase_gain(setup);
  };
  definition.make = [](const PolicySetup& setup) -> std::unique_ptr<Policy> {
    return std::make_unique<GvfRadPolicy>(setup);
  };
  return definition;
}

}  // namespace standoff
