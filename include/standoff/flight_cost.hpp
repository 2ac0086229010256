#pragma once
// The cost of flying a policy (beyond the paper, Sec. VI: "fuel usage or power expended to turn
// the UAS, as opposed to accelerate it"): per aircraft, the control effort of its commands and,
// with a power model ([[aircraft]] power), the power of the drag polar in the coordinated turn,
// the work of changing airspeed and the electrical energy. Formulas and the choices made:
// docs/flight-cost.md.
#include <Eigen/Core>
#include <span>
#include <string_view>
#include <vector>

#include "standoff/kinematics.hpp"

namespace standoff {

inline constexpr double standard_gravity_mps2 = 9.80665;

// Throws InputError naming `field`.<key> ("aircraft[2].power.mass_kg") for a field that is not
// finite and > 0 (within the plausible magnitudes of error.hpp), or an efficiency outside (0, 1].
void validate_power_model(const PowerModel& model, std::string_view field);

// Load factor n = L / W of a coordinated level turn at airspeed V and turn rate ω: the bank φ
// with tan φ = V ω / g gives n = 1 / cos φ = √(1 + (V ω / g)²). Level flight: 1.
double load_factor(double speed_mps, double turn_rate_radps);

// The thrust power of steady flight at airspeed V and load factor n (W = m g, q = ½ ρ V²):
//   parasitic  D_0 V = q S C_D0 V = ½ ρ V³ S C_D0
//   induced    D_i V = q S C_L² / (π e AR) V with C_L = n W / (q S), i.e. 2 n² W² / (ρ V S π e AR)
struct SteadyFlightPower {
  double parasitic_w = 0.0;
  double induced_w = 0.0;
  double thrust_w() const { return parasitic_w + induced_w; }
};
// Domain: a valid model, V > 0, finite ω.
SteadyFlightPower steady_flight_power(const PowerModel& model, double speed_mps,
                                      double turn_rate_radps);

// The least electrical power of level flight (ω = 0) at an airspeed within the limits, and that
// airspeed: P(V) = a V³ + b / V is convex, its minimum at V⁴ = b / (3 a), clamped into
// [v_min, v_max]. No run within the limits can average less (turning, accelerating add power).
struct LevelFlightMinimum {
  double speed_mps = 0.0;
  double electrical_power_w = 0.0;
};
LevelFlightMinimum least_level_flight_power(const PowerModel& model, const AircraftLimits& limits);

// What one aircraft's commands cost over a run. The commands of rows 0..K−1 are flown, each held
// over one step T_s (the zero-order hold); the last row's is not applied. The airspeed therefore
// jumps between steps: the speed effort is the sum of the jumps and the work of a jump is the
// change of kinetic energy ½ m (u_k² − u_{k−1}²), counted when positive (no regeneration: slowing
// down returns nothing to the battery). The run starts at its first command's airspeed (the
// scenario gives none before t = 0, so no jump is charged at the start).
struct FlightCost {
  double duration_s = 0.0;           // K T_s
  double turn_effort_rad2ps = 0.0;   // ∫ ω² dt (rad²/s)
  double speed_effort_mps = 0.0;     // ∫ |du/dt| dt: the total variation of the airspeed (m/s)
  double turn_limit_fraction = 0.0;  // share of the time at |ω| = ω_max
  double min_speed_fraction = 0.0;   // share of the time at u = v_min
  double max_speed_fraction = 0.0;   // share of the time at u = v_max
  bool has_power = false;            // the aircraft has a power model; else the rest is NaN
  double energy_j = 0.0;             // electrical energy ∫ P / η dt
  double mean_power_w = 0.0;         // energy_j / duration_s (electrical)
  double max_power_w = 0.0;          // largest electrical power of a step
  // The thrust-side energy by term (energy_j = their sum / η).
  double parasitic_energy_j = 0.0, induced_energy_j = 0.0, acceleration_energy_j = 0.0;
};

// The flight cost accumulated row by row, in O(aircraft) memory (simulate_summary streams it).
class FlightCostAccumulator {
 public:
  FlightCostAccumulator(std::span<const AircraftSpec> aircraft, double step_s);
  // The commands of one applied row (held over one step), one per aircraft.
  void add(std::span<const AircraftCommand> commands);
  std::vector<FlightCost> result() const;

 private:
  std::vector<AircraftSpec> aircraft_;
  double step_s_;
  int steps_ = 0;
  std::vector<FlightCost> costs_;  // sums; fractions hold counts until result()
  std::vector<double> previous_speed_mps_;
};

// The flight cost of stored histories: rows k = 0..K of airspeed and turn rate (one column per
// aircraft, as in Trajectory), rows 0..K−1 flown. Domain: same shape, at least two rows, one
// column per spec.
std::vector<FlightCost> flight_costs(std::span<const AircraftSpec> aircraft,
                                     const Eigen::MatrixXd& speed_mps,
                                     const Eigen::MatrixXd& turn_rate_radps, double step_s);

}  // namespace standoff
