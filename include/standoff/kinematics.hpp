#pragma once
// Aircraft kinematics of Sec. II (Eqs. 1–4): a unicycle with commanded airspeed u₁ and turn
// rate u₂, flying in a constant wind, integrated exactly under a zero-order hold.
#include <Eigen/Core>
#include <optional>

namespace standoff {

struct AircraftLimits {
  double min_speed_mps = 15.0;         // v_min > 0
  double max_speed_mps = 25.0;         // v_max ≥ v_min
  double turn_rate_limit_radps = 0.2;  // ω_max > 0: |u₂| ≤ ω_max
};

// What an aircraft's altitude_m is measured from ([[aircraft]] altitude_reference): the
// reference plane (with a [site], the site's vertical reference), or the terrain below the
// aircraft (terrain following; needs [terrain]).
enum class AltitudeReference { site, terrain };
// The drag polar and propulsion of one aircraft ([[aircraft]] power = { ... },
// docs/scenario-files.md): what flight_cost.hpp turns into power and energy. Every field > 0;
// oswald_efficiency and propulsive_efficiency in (0, 1].
struct PowerModel {
  double mass_kg = 0.0;
  double wing_area_m2 = 0.0;             // S
  double cd0 = 0.0;                      // parasitic drag coefficient C_D0 of C_D = C_D0 + C_L²/(π e AR)
  double oswald_efficiency = 0.0;        // e
  double aspect_ratio = 0.0;             // AR = b²/S
  double air_density_kgpm3 = 0.0;        // ρ at the flight altitude
  double propulsive_efficiency = 0.0;    // η: thrust power / electrical power (propeller, motor, ESC)
};

// Initial state and limits of one aircraft, as a scenario file gives them.
struct AircraftSpec {
  Eigen::Vector2d position_m{0.0, 0.0};
  double heading_rad = 0.0;  // ψ, counter-clockwise from +x
  AircraftLimits limits;
  double nominal_speed_mps = 20.0;  // u_nom of Eq. 9
  double altitude_m = 0.0;          // constant flight altitude above the reference plane, >= 0
  AltitudeReference altitude_reference = AltitudeReference::site;  // terrain: above the ground
  std::optional<PowerModel> power;  // none: the run reports effort, not power or energy
};

struct AircraftState {
  Eigen::Vector2d position_m{0.0, 0.0};
  double heading_rad = 0.0;
};

struct AircraftCommand {
  double speed_mps = 0.0;        // u₁, airspeed
  double turn_rate_radps = 0.0;  // u₂
};

// Wraps an angle to (−π, π]. Domain: finite angle_rad.
double wrap_angle_rad(double angle_rad);

// sin(x)/x, with its Taylor series near 0 (no singularity at x = 0).
double sinc(double x);

// Exact zero-order-hold step of Eqs. 1–4 in the inertial frame: over [0, step_s] the aircraft
// holds airspeed u = command.speed_mps and turn rate ω = command.turn_rate_radps, so
//   ψ(t) = ψ₀ + ω t,   ṗ = u [cos ψ, sin ψ] + v_w,
//   p(T) = p₀ + u T sinc(ωT/2) [cos(ψ₀ + ωT/2), sin(ψ₀ + ωT/2)] + v_w T.
// The sinc form has no singularity at ω = 0. The returned heading is wrapped to (−π, π].
// Domain: step_s ≥ 0, finite inputs. Limits are not applied here (see saturate()).
AircraftState propagate(const AircraftState& state, const AircraftCommand& command,
                        const Eigen::Vector2d& wind_velocity_mps, double step_s);

// The command clamped to the limits: v_min ≤ u₁ ≤ v_max, |u₂| ≤ ω_max (Eq. 1).
AircraftCommand saturate(const AircraftCommand& command, const AircraftLimits& limits);

// Ground velocity u [cos ψ, sin ψ] + v_w of Eq. 1 in the inertial frame.
Eigen::Vector2d ground_velocity(double heading_rad, double speed_mps,
                                const Eigen::Vector2d& wind_velocity_mps);

}  // namespace standoff
