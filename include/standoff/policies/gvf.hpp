#pragma once
// μ_gvf (Sec. II): every aircraft flies the Lyapunov guidance vector field of Eq. 7 on the
// standoff circle r_des, turning by Eq. 8 and keeping phase by the speed law of Eq. 9. Holds the
// range, gives up the phase. Defined for any team size N ≥ 1 (Eq. 9 generalised to a chain:
// see phase_keeping_speeds()).
#include <vector>

#include "standoff/policies/policy.hpp"

namespace standoff {

class GvfPolicy final : public Policy {
 public:
  explicit GvfPolicy(const PolicyParameters& parameters);
  std::string_view name() const override { return "gvf"; }
  void check_team_size(int aircraft_count) const override;
  void command(const PolicyStep& step, std::span<const AircraftState> states,
               std::span<AircraftCommand> commands) override;

 private:
  PolicyParameters parameters_;
  std::vector<double> range_m_, theta_rad_, standoff_m_, nominal_speed_mps_, speed_mps_;
};

}  // namespace standoff
