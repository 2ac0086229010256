#pragma once
// A scenario: everything a run needs — time, target, wind, aircraft, policy, sensor and the
// estimation model — as plain structs with defaults, and their validation. Files are io's
// business (io/scenario_file.hpp reads TOML and JSON into this struct); this header parses
// nothing.
#include <Eigen/Core>
#include <optional>
#include <string>
#include <vector>

#include "standoff/geodesy/site.hpp"
#include "standoff/information/fisher.hpp"
#include "standoff/information/nuisance.hpp"
#include "standoff/kinematics.hpp"
#include "standoff/policies/policy.hpp"
#include "standoff/sensing/sensor_model.hpp"
#include "standoff/terrain/elevation.hpp"

namespace standoff {

// Upper bound on TimeOptions::steps, so that a typo such as steps = 4500000000 is refused up
// front. simulate() stores every step; simulate_summary() streams, in O(aircraft + state²)
// memory, and runs the cap.
inline constexpr int max_time_steps = 10'000'000;

struct TimeOptions {
  double step_s = 1.0;  // T_s
  int steps = 450;      // trajectory rows k = 0..steps
};

struct TargetOptions {
  Eigen::Vector2d position_m{0.0, 0.0};
  Eigen::Vector2d velocity_mps{10.0, 0.0};  // zero for a static target
  double altitude_m = 0.0;                  // height of the target above the reference plane
  // [target] on_ground: the target's height is the terrain's below it at every epoch (needs
  // [terrain]; altitude_m is then unused).
  bool on_ground = false;
};

// The [estimation] section: the target model the bound is computed for, its prior and process
// noise.
struct EstimationOptions {
  TargetModel target_model = TargetModel::constant_velocity;
  // Unset: the model's default prior (none for static; Eq. 36 for constant velocity).
  std::optional<double> prior_position_sigma_m;
  std::optional<double> prior_velocity_sigma_mps;
  // Process noise (beyond the paper, which uses a deterministic target; Sec. VI points to the
  // posterior CRLB). Unset or 0: none. Constant velocity: discrete white-noise acceleration of
  // standard deviation σ_a held over each step, Q = σ_a² Γ Γᵀ with Γ = [T²/2 I₂; T I₂].
  // Static: a position random walk of σ_p per step, Q = σ_p² I₂.
  std::optional<double> process_noise_acceleration_sigma_mps2;  // constant_velocity only
  std::optional<double> process_noise_position_sigma_m;         // static only

  // Throws InputError naming "estimation.<key>".
  void validate() const;
  // The information options of this estimation model at sample time step_s.
  InformationOptions information_options(double step_s) const;
};

// Plausibility bounds (docs/scenario-files.md, "Plausible values"): values beyond them are legal
// numbers but almost always a unit slip, so validate() refuses them and names the slip.
inline constexpr double max_plausible_heading_rad = 2.0 * 3.14159265358979323846;  // one turn
inline constexpr double max_plausible_turn_rate_radps = 3.14159265358979323846;    // 180°/s

// The radius of the smallest circle about the target that an aircraft flying at airspeed u with
// turn-rate limit ω_max can hold when the target moves at |v_m| = |v_target − v_wind| relative
// to the air: (u + |v_m|)² / (u ω_max). Relative to the target the aircraft moves at
// w = u e_ψ − v_m; holding a circle of radius r needs the direction of w to turn at |w|/r, i.e.
// ψ̇ = |w|³ / (r u (u − v_m·e_ψ)), largest where e_ψ = −v_m/|v_m| (|w| = u + |v_m|). With a
// static target in calm air this is u/ω_max. Domain: u > 0, ω_max > 0.
double tightest_orbit_radius_m(double speed_mps, double relative_speed_mps,
                               double turn_rate_limit_radps);

// Everything a run needs; what a scenario file describes. Plain struct with defaults.
struct Scenario {
  TimeOptions time;
  TargetOptions target;
  Eigen::Vector2d wind_velocity_mps{0.0, 0.0};
  std::vector<AircraftSpec> aircraft;  // initial state, limits and altitude of each aircraft
  PolicyParameters policy;
  SensorModel sensor;
  EstimationOptions estimation;
  // The errors of a real team beside the measurement noise: sensor biases ([sensor]
  // <channel>_bias_sigma_*) and navigation errors ([[aircraft]] navigation_sigma_m). Empty (the
  // default): the paper's ideal team, and every output is the noise-only bound.
  NuisanceModel nuisance;
  // [site]: the geodetic origin of the local east-north-up frame (x east, y north). Unset: a
  // flat plane with no place on the Earth (every output as before).
  std::optional<Site> site;
  // [terrain]: the elevation raster and its grid in the site's frame (needs the site). With it,
  // every aircraft's line of sight to the target is tested at every epoch (ViewLoss::terrain).
  std::optional<TerrainOptions> terrain;

  // The loaded elevation grid, or nullptr without [terrain].
  const ElevationGrid* elevation() const {
    return terrain && terrain->grid ? terrain->grid.get() : nullptr;
  }
  // The part of the local frame a run of this scenario needs elevations for: the box of the
  // target's path and the aircraft's starts, widened by the standoff and by twice the widest
  // turn (u_max / ω_max) of any aircraft, plus 10 %.
  LocalArea terrain_area() const;

  // Throws InputError naming the field ("aircraft[2].speed_limits_mps", "policy.standoff_m", ...),
  // or InfeasibleError when the target (relative to the wind) outruns an aircraft.
  void validate() const;
  // Settings that are legal but probably unintended, one message each in the validate() form
  // ("<field> = <value>: <why>"), e.g. a standoff the turn limit can hold only at some of the
  // speeds the policy may command. Call on a valid scenario.
  std::vector<std::string> warnings() const;
  // The start on the standoff circle at polar angle θ (counter-clockwise from +x, seen from the
  // target at t = 0): position target + r_des [cos θ, sin θ] and the vector field's heading there
  // (Eq. 7 at the aircraft's nominal airspeed). Throws InputError for a non-finite angle or
  // standoff, InfeasibleError when the field has no solution (|v_m| ≥ nominal speed).
  AircraftState on_orbit_start(const AircraftSpec& spec, double polar_angle_rad) const;
  // The information options of the scenario (its estimation model at its sample time).
  InformationOptions information_options() const {
    return estimation.information_options(time.step_s);
  }
};

}  // namespace standoff
