// μ_gvf (Sec. II): every aircraft flies the Lyapunov guidance vector field of Eq. 7 on the
// standoff circle r_des, turning by Eq. 8 and keeping phase by the speed law of Eq. 9. Holds the
// range, gives up the phase. Defined for any team size N ≥ 1 (Eq. 9 generalised to a chain:
// see phase_keeping_speeds()).
#include <algorithm>
#include <vector>

#include "policy_helpers.hpp"
#include "standoff/guidance/vector_field.hpp"
#include "standoff/policies/registry.hpp"

namespace standoff {
namespace {

class GvfPolicy final : public Policy {
 public:
  explicit GvfPolicy(const PolicySetup& setup)
      : parameters_(setup.parameters),
        heading_gain_per_s_(setup.options.at("heading_gain_per_s").get<double>()),
        phase_gain_(setup.options.at("phase_gain").get<double>()) {}
  std::string_view name() const override { return "gvf"; }

  void command(const PolicyContext& context, std::span<const AircraftState> states,
               std::span<AircraftCommand> commands) override {
    const std::size_t count = states.size();
    range_m_.resize(count);
    theta_rad_.resize(count);
    standoff_m_.assign(count, parameters_.standoff_m);
    nominal_speed_mps_.resize(count);
    speed_mps_.resize(count);
    for (std::size_t i = 0; i < count; ++i)
      nominal_speed_mps_[i] = context.aircraft[i].nominal_speed_mps;
    policies_detail::polar_positions(context, states, range_m_, theta_rad_);
    // Eq. 9 (chain form for N ≠ 2).
    phase_keeping_speeds(theta_rad_, range_m_, standoff_m_, parameters_.standoff_m,
                         nominal_speed_mps_, parameters_.separation_rad, phase_gain_, speed_mps_);
    for (std::size_t i = 0; i < count; ++i) {
      const AircraftLimits& limits = context.aircraft[i].limits;
      const double speed = std::clamp(speed_mps_[i], limits.min_speed_mps, limits.max_speed_mps);
      // Eqs. 7–8 with the saturated speed.
      commands[i] = policies_detail::field_command_or_throw(context, static_cast<int>(i), states[i],
                                                            speed, parameters_.standoff_m,
                                                            heading_gain_per_s_, name())
                        .command;
    }
  }

 private:
  PolicyParameters parameters_;
  double heading_gain_per_s_;
  double phase_gain_;
  std::vector<double> range_m_, theta_rad_, standoff_m_, nominal_speed_mps_, speed_mps_;
};

}  // namespace

PolicyDefinition gvf_policy_definition() {
  PolicyDefinition definition;
  definition.name = "gvf";
  definition.summary =
      "mu_gvf: every aircraft flies the guidance vector field on the standoff circle (Eqs. 7-8) "
      "and keeps phase by speed (Eq. 9); holds the range, gives up some phase; any team size";
  definition.keys = {policies_detail::heading_gain_key(), policies_detail::phase_gain_key()};
  definition.validate = [](const PolicySetup& setup) {
    policies_detail::require_any_aircraft(setup.aircraft_count, "gvf");
    policies_detail::check_heading_gain(setup);
    policies_detail::check_phase_gain(setup);
  };
  definition.make = [](const PolicySetup& setup) -> std::unique_ptr<Policy> {
    return std::make_unique<GvfPolicy>(setup);
  };
  return definition;
}

}  // namespace standoff
