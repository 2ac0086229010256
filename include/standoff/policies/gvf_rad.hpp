#pragma once
// μ_gvf_rad (Sec. II, Eq. 12), two aircraft: the radius of Eq. 11 (field with r_des and u_nom
// at the actual positions) is *commanded* as the standoff of the faster aircraft's vector field,
// the slower one keeps r_des; speeds by Eq. 9 with each aircraft's commanded radius, turn rates
// by Eq. 8. Respects the limits.
#include <vector>

#include "standoff/policies/policy.hpp"

namespace standoff {

class GvfRadPolicy final : public Policy {
 public:
  explicit GvfRadPolicy(const PolicyParameters& parameters);
  std::string_view name() const override { return "gvf_rad"; }
  void check_team_size(int aircraft_count) const override;
  void command(const PolicyStep& step, std::span<const AircraftState> states,
               std::span<AircraftCommand> commands) override;

 private:
  PolicyParameters parameters_;
};

}  // namespace standoff
