#pragma once
// μ_ideal (Sec. II, Eq. 13): the configuration [r_des, …, r_des] with aircraft i at polar angle
// θ_1 + (i−1) γ_des, rotating rigidly about the (moving) target at ω = u_nom,1 / r_des, θ_1
// starting at aircraft 1's initial polar angle. Realised by direct specification: every row,
// including row 0, is placed. Any team size N ≥ 1.
//
// Recorded state and commands are those of the required motion: the air velocity
// a = ω r_des e_θ + v_m, so heading = direction of a, speed = |a| (not limited), turn rate
// = (a × ȧ)/|a|² with ȧ = −ω² r_des e_r.
#include "standoff/policies/policy.hpp"

namespace standoff {

class IdealPolicy final : public Policy {
 public:
  explicit IdealPolicy(const PolicyParameters& parameters);
  std::string_view name() const override { return "ideal"; }
  void check_team_size(int aircraft_count) const override;
  void command(const PolicyStep& step, std::span<const AircraftState> states,
               std::span<AircraftCommand> commands) override;
  void place(const PolicyStep& step, std::span<AircraftState> states,
             std::span<bool> placed) override;
  bool places_aircraft() const override { return true; }

 private:
  PolicyParameters parameters_;
  double initial_theta_rad_ = 0.0;  // θ_1 at k = 0
};

}  // namespace standoff
