#pragma once
// μ_rad (Sec. II, Eqs. 10–11), two aircraft: holds the phase, gives up the range. Each step k
// the transverse speeds v_θ,des of the field (r_des, u_nom) are taken at both aircraft's actual
// positions; the slower aircraft flies the field at u_nom (Eqs. 7–8), the faster one is
// *placed* at k+1 on the radius r_des v_θ,max / v_θ,min (Eq. 11), at the slower aircraft's
// new polar angle plus the angular offset of step k (so γ stays constant), with the field's
// heading there. Placement ignores the speed and turn-rate limits by design; every placed row
// is marked. The command recorded for the placed aircraft is the field command it would have
// flown (its state is then overwritten).
#include <vector>

#include "standoff/policies/policy.hpp"

namespace standoff {

class RadPolicy final : public Policy {
 public:
  explicit RadPolicy(const PolicyParameters& parameters);
  std::string_view name() const override { return "rad"; }
  void check_team_size(int aircraft_count) const override;
  void command(const PolicyStep& step, std::span<const AircraftState> states,
               std::span<AircraftCommand> commands) override;
  void place(const PolicyStep& step, std::span<AircraftState> states,
             std::span<bool> placed) override;
  bool places_aircraft() const override { return true; }

 private:
  struct Placement {
    int placed = 0;     // i_max (0-based)
    int reference = 1;  // i_min
    double radius_m = 0.0;
    double offset_rad = 0.0;  // θ_imax − θ_imin at step k
  };
  PolicyParameters parameters_;
  bool pending_ = false;
  Placement placement_;
};

}  // namespace standoff
