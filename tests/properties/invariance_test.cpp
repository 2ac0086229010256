// Properties of the whole chain scenario → simulate → information (Sec. II–III):
//  * a rigid motion of the scene (rotation by φ and translation by d of the target's position
//    and velocity, every aircraft's position and heading, and the wind) leaves η̂_k and ρ_max,k
//    unchanged at every epoch: the dynamics and the policies depend only on relative positions
//    and velocities, J transforms as T J Tᵀ with T = diag(R, R) orthogonal, and the prior and
//    process noise are isotropic;
//  * scaling every length by λ and every time by τ (σ_R and r_des as lengths, speeds as λ/τ,
//    turn rates and the gains k_a, k_p as 1/τ, the prior and noise sigmas by their units) leaves
//    η̂_k unchanged — the paper's nondimensional form — and multiplies ρ_max,k by λ.
//
// Tolerance (random_scenario.hpp, Tolerance): 1e-9 relative + 1e-13 κ(S_k) at epoch k, S_k
// being J_k scaled to unit diagonal. Exact arithmetic gives equality; the transformed run
// differs by rounding, ~1e-16 relative in every position, speed and angle, carried through at
// most 40 closed-loop steps whose heading loop contracts (|1 − k_a T_s| < 1). A relative
// perturbation δ of J's entries moves log det J and ρ_max² by up to ~4 δ κ(S): for a
// well-conditioned J that is far below 1e-9, for a nearly singular one (one aircraft measuring
// bearings only, a weak prior: κ ~ 1e7) it is not, and the second term allows exactly that much
// (δ ≈ 2.5e-14: 40 steps of a few roundings of ε). Modelling errors — a forgotten wind rotation,
// a dimensional constant, a gain with the wrong unit — change η̂ by 1e-3 or more. The observed
// worst cases are printed (test output).
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <numbers>
#include <vector>

#include "random_scenario.hpp"
#include "standoff/standoff.hpp"

namespace standoff {
namespace {

using testing::HistoryDifference;
using testing::Random;

constexpr int kScenarios = 1000;

struct RunInformation {
  Trajectory trajectory;
  InformationHistory history;
};

RunInformation run(const Scenario& scenario) {
  Trajectory trajectory = simulate(scenario);
  InformationHistory history = scenario_information(scenario, trajectory);
  return {std::move(trajectory), std::move(history)};
}

Scenario rigidly_moved(Scenario scenario, double angle_rad, const Eigen::Vector2d& shift_m) {
  Eigen::Matrix2d rotation;
  rotation << std::cos(angle_rad), -std::sin(angle_rad), std::sin(angle_rad), std::cos(angle_rad);
  scenario.target.position_m = rotation * scenario.target.position_m + shift_m;
  scenario.target.velocity_mps = rotation * scenario.target.velocity_mps;
  scenario.wind_velocity_mps = rotation * scenario.wind_velocity_mps;
  for (AircraftSpec& aircraft : scenario.aircraft) {
    aircraft.position_m = rotation * aircraft.position_m + shift_m;
    aircraft.heading_rad += angle_rad;
  }
  return scenario;
}

Scenario scaled(Scenario scenario, double length, double time) {
  const double speed = length / time;
  const double rate = 1.0 / time;
  scenario.time.step_s *= time;
  scenario.target.position_m *= length;
  scenario.target.velocity_mps *= speed;
  scenario.wind_velocity_mps *= speed;
  for (AircraftSpec& aircraft : scenario.aircraft) {
    aircraft.position_m *= length;
    aircraft.limits.min_speed_mps *= speed;
    aircraft.limits.max_speed_mps *= speed;
    aircraft.limits.turn_rate_limit_radps *= rate;
    aircraft.nominal_speed_mps *= speed;
    aircraft.altitude_m *= length;
  }
  scenario.target.altitude_m *= length;
  SensorLimits& limits = scenario.sensor.limits;
  limits.max_range_m *= length;              // inf stays inf
  limits.range_sigma_reference_m *= length;  // P_d, p and the field of regard are pure numbers
  scenario.policy.standoff_m *= length;
  // k_a of Eq. 8 is in 1/s; so is k_p of Eq. 9 (k_p r_des is a speed).
  for (const char* gain : {"heading_gain_per_s", "phase_gain"}) {
    if (scenario.policy.options.contains(gain)) {
      scenario.policy.options[gain] = testing::policy_option(scenario, gain) * rate;
    }
  }
  scenario.sensor.range_sigma_m *= length;     // inf stays inf; σ_θ is an angle
  EstimationOptions& estimation = scenario.estimation;
  if (estimation.prior_position_sigma_m) *estimation.prior_position_sigma_m *= length;
  if (estimation.prior_velocity_sigma_mps) *estimation.prior_velocity_sigma_mps *= speed;
  if (estimation.process_noise_acceleration_sigma_mps2) {
    *estimation.process_noise_acceleration_sigma_mps2 *= length / (time * time);
  }
  if (estimation.process_noise_position_sigma_m) {
    *estimation.process_noise_position_sigma_m *= length;
  }
  return scenario;
}

TEST(PropertyInvariance, RigidMotionOfTheSceneLeavesEtaHatAndRhoMaxUnchanged) {
  Random random(0x5eed'0002);
  HistoryDifference worst;
  for (int n = 0; n < kScenarios; ++n) {
    const Scenario scenario = testing::random_scenario(random);
    const double angle = random.angle();
    const Eigen::Vector2d shift(random.uniform(-5000, 5000), random.uniform(-5000, 5000));
    SCOPED_TRACE("scenario " + std::to_string(n) + ", rotation " + std::to_string(angle) +
                 " rad: " + scenario_to_json(scenario).dump());
    const RunInformation expected = run(scenario);
    const RunInformation moved = run(rigidly_moved(scenario, angle, shift));
    ASSERT_EQ(moved.history.singular, expected.history.singular);
    const HistoryDifference difference = testing::compare_histories(
        moved.history, expected.history,
        [&] { return testing::condition_numbers(scenario, expected.trajectory); });
    ASSERT_TRUE(testing::WithinTolerance(difference));
    worst.merge(difference);
  }
  testing::print_worst("rigid motion", worst);
}

TEST(PropertyInvariance, ScalingLengthsAndTimesLeavesEtaHatUnchanged) {
  Random random(0x5eed'0003);
  testing::ScenarioChoices choices;
  choices.explicit_priors = true;  // Eq. 36's default sigmas are dimensional (1000 m, 100 m/s)
  HistoryDifference worst;
  for (int n = 0; n < kScenarios; ++n) {
    const Scenario scenario = testing::random_scenario(random, choices);
    const double length = random.log_uniform(1e-2, 1e2);
    // Turn rates scale by 1/time: up to 0.5 rad/s drawn, so time >= 0.2 keeps them under the
    // plausibility bound of π rad/s (scenario.hpp).
    const double time = random.log_uniform(0.2, 5.0);
    SCOPED_TRACE("scenario " + std::to_string(n) + ", length x" + std::to_string(length) +
                 ", time x" + std::to_string(time) + ": " + scenario_to_json(scenario).dump());
    const RunInformation expected = run(scenario);
    const RunInformation actual = run(scaled(scenario, length, time));
    ASSERT_EQ(actual.history.singular, expected.history.singular);
    InformationHistory rescaled = actual.history;  // ρ_max is a length
    rescaled.rho_max_m /= length;
    const HistoryDifference difference = testing::compare_histories(
        rescaled, expected.history,
        [&] { return testing::condition_numbers(scenario, expected.trajectory); });
    ASSERT_TRUE(testing::WithinTolerance(difference));
    worst.merge(difference);
  }
  testing::print_worst("scaling", worst);
}

}  // namespace
}  // namespace standoff
