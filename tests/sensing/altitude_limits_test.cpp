// The generalised measurement model: altitude (slant range), elevation, sensor limits.
// References: central finite differences of h (the Jacobian), Hᵀ R⁻¹ H assembled from that
// Jacobian in long double (the per-channel information), a long-double batch over a whole
// trajectory, the altitude → 0 limit, and invariances (rotating the scene, swapping aircraft).
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <numbers>
#include <random>

#include "../information/reference.hpp"
#include "compare.hpp"
#include "standoff/error.hpp"
#include "standoff/information/filter.hpp"
#include "standoff/information/history.hpp"
#include "standoff/sensing/sensor_model.hpp"
#include "standoff/simulation.hpp"

namespace standoff {
namespace {

using testing::Compare;
using testing::MatricesNear;
constexpr double kPi = std::numbers::pi;
constexpr double kInf = std::numeric_limits<double>::infinity();

// h as a function of the target's ground position (aircraft fixed at (x_a, y_a, h_a)).
Eigen::Vector3d measure_from(const Eigen::Vector2d& aircraft, double height,
                             const Eigen::Vector2d& target) {
  const Eigen::Vector2d d = aircraft - target;
  return measure(SensingPose{d.norm(), std::atan2(d.y(), d.x()), height, 0.0}).head<3>();
}

struct PoseCase {
  double range_m, bearing_rad, height_m;
};

TEST(MeasurementJacobian, MatchesCentralDifferencesAtOrdinaryDegenerateAndRandomPoses) {
  // Central differences have error O(δ²)·|h'''| ≈ (δ/ρ)² relative for these smooth functions;
  // δ = 1e-4·min(ρ, s) gives ~1e-8 plus round-off ~ε/δ·|h| ≈ 1e-12: tolerance 1e-6 relative
  // to the row's scale.
  std::vector<PoseCase> cases = {
      {300.0, 0.3, 0.0},     {300.0, 2.0, 1000.0},
      {300.0, -2.5, -400.0}, {5.0, 1.0, 1000.0},  // almost overhead (near-degenerate: ρ ≪ Δh)
      {3000.0, 0.1, 1e-3},                        // almost planar
  };
  std::mt19937_64 random(11);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  for (int i = 0; i < 50; ++i) {
    cases.push_back({10.0 + 3000.0 * unit(random), 2 * kPi * unit(random) - kPi,
                     2000.0 * unit(random) - 500.0});
  }
  for (const PoseCase& c : cases) {
    SCOPED_TRACE(::testing::Message()
                 << "rho " << c.range_m << " theta " << c.bearing_rad << " dh " << c.height_m);
    const Eigen::Vector2d target(17.0, -4.0);
    const Eigen::Vector2d aircraft =
        target + c.range_m * Eigen::Vector2d(std::cos(c.bearing_rad), std::sin(c.bearing_rad));
    const Eigen::Matrix<double, 3, 2> analytic =
        measurement_jacobian(SensingPose{c.range_m, c.bearing_rad, c.height_m, 0.0})
            .topLeftCorner<3, 2>();
    const double delta = 1e-4 * c.range_m;
    Eigen::Matrix<double, 3, 2> numeric;
    for (int axis = 0; axis < 2; ++axis) {
      Eigen::Vector2d step = Eigen::Vector2d::Zero();
      step(axis) = delta;
      Eigen::Vector3d difference = measure_from(aircraft, c.height_m, target + step) -
                                   measure_from(aircraft, c.height_m, target - step);
      difference(1) = std::remainder(difference(1), 2 * kPi);  // bearing across ±π
      numeric.col(axis) = difference / (2 * delta);
    }
    for (int row = 0; row < 3; ++row) {
      const double scale = std::max(analytic.row(row).norm(), 1e-12);
      EXPECT_LT((analytic.row(row) - numeric.row(row)).norm(), 1e-6 * scale) << "row " << row;
    }
  }
}

TEST(ChannelInformation, EqualsJacobianAssembledInLongDouble) {
  // Second derivation: Σ_c P_d w_c(s) (∂h_c/∂p)ᵀ(∂h_c/∂p) from the Jacobian, in long double,
  // with σ_R(s) = σ_R (s/r_ref)^p. Both are a handful of flops: 1e-13 relative.
  SensorModel sensor(30.0, 0.01, 0.02);
  sensor.limits.detection_probability = 0.7;
  sensor.limits.range_sigma_exponent = 1.5;
  sensor.limits.range_sigma_reference_m = 500.0;
  std::mt19937_64 random(3);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  for (int trial = 0; trial < 200; ++trial) {
    const SensingPose pose{20.0 + 2000.0 * unit(random), 2 * kPi * unit(random) - kPi,
                           1500.0 * unit(random), 0.0};
    const Eigen::Matrix<double, 3, 2> jacobian = measurement_jacobian(pose).topLeftCorner<3, 2>();
    const long double slant =
        std::hypot(static_cast<long double>(pose.range_m), static_cast<long double>(pose.height_m));
    const long double range_sigma = 30.0L * std::pow(slant / 500.0L, 1.5L);  // σ_R(s)
    const long double weights[3] = {1 / (range_sigma * range_sigma), 1 / (0.01L * 0.01L),
                                    1 / (0.02L * 0.02L)};
    Eigen::Matrix<long double, 2, 2> reference = Eigen::Matrix<long double, 2, 2>::Zero();
    for (int c = 0; c < 3; ++c) {
      const Eigen::Matrix<long double, 1, 2> row = jacobian.row(c).cast<long double>();
      reference += 0.7L * weights[c] * row.transpose() * row;
    }
    const Eigen::Matrix2d actual = measurement_information(sensor, pose);
    const Eigen::Matrix2d expected = reference.cast<double>();
    EXPECT_TRUE(MatricesNear(actual / expected.norm(), expected / expected.norm(), 1e-13,
                             Compare::absolute));
  }
}

TEST(ChannelInformation, AltitudeToZeroIsThePlanarEq19) {
  // The limit Δh → 0: the information of a pose with a tiny height equals Eq. 19's planar form
  // to O((Δh/ρ)²) = 1e-18 (and exactly for Δh = 0).
  const SensorModel sensor(52.35, kPi / 180, 0.01);
  for (double theta : {-2.0, 0.0, 0.7, 3.0}) {
    const Eigen::Matrix2d planar =
        measurement_information(SensorModel(52.35, kPi / 180), 300.0, theta);
    EXPECT_EQ(measurement_information(sensor, SensingPose{300.0, theta, 0.0, 0.0}), planar);
    EXPECT_TRUE(MatricesNear(measurement_information(sensor, SensingPose{300.0, theta, 3e-7, 0.0}),
                             planar, 1e-14));
  }
}

TEST(SensorLimits, MaxRangeFieldOfRegardAndDetectionProbability) {
  SensorLimits limits;
  // Slant range: 300 m horizontal at 400 m height is 500 m away.
  limits.max_range_m = 499.0;
  EXPECT_FALSE(in_view(limits, SensingPose{300.0, 0.0, 400.0, 0.0}));
  limits.max_range_m = 500.0;
  EXPECT_TRUE(in_view(limits, SensingPose{300.0, 0.0, 400.0, 0.0}));
  // Aircraft east of the target (θ = 0) heading north (ψ = π/2): the target is at azimuth π
  // (west) in the frame, i.e. +π/2 from the heading: on the left.
  SensorLimits left;
  left.field_of_regard_rad = std::array<double, 2>{kPi / 4, 3 * kPi / 4};
  SensorLimits right;
  right.field_of_regard_rad = std::array<double, 2>{-3 * kPi / 4, -kPi / 4};
  const SensingPose pose{300.0, 0.0, 0.0, kPi / 2};
  EXPECT_NEAR(target_azimuth_relative_rad(pose), kPi / 2, 1e-15);
  EXPECT_TRUE(in_view(left, pose));
  EXPECT_FALSE(in_view(right, pose));
  EXPECT_TRUE(channel_information(right, pose).range().isZero(0.0));
  // A sector across ±180° (from 90° to 270°, written [90, 270]).
  SensorLimits behind;
  behind.field_of_regard_rad = std::array<double, 2>{kPi / 2, 3 * kPi / 2};
  EXPECT_TRUE(in_view(behind, SensingPose{300.0, 0.0, 0.0, 0.0}));   // target straight behind
  EXPECT_FALSE(in_view(behind, SensingPose{300.0, kPi, 0.0, 0.0}));  // straight ahead
  // P_d scales the information exactly (a product by a power of two here).
  SensorModel sensor(10.0, 0.01);
  const Eigen::Matrix2d full = measurement_information(sensor, pose);
  sensor.limits.detection_probability = 0.5;
  EXPECT_EQ(measurement_information(sensor, pose), 0.5 * full);
  // σ_R(r_ref) = σ_R: at the reference range the exponent changes nothing (up to pow's ulp).
  SensorModel scaled(10.0, 0.01);
  scaled.limits.range_sigma_exponent = 2.0;
  scaled.limits.range_sigma_reference_m = 300.0;
  EXPECT_TRUE(MatricesNear(measurement_information(scaled, pose),
                           measurement_information(SensorModel(10.0, 0.01), pose), 1e-15));
}

TEST(SensorLimits, ValidateNamesTheKey) {
  auto message = [](const SensorLimits& limits) {
    try {
      limits.validate();
    } catch (const InputError& error) {
      return std::string(error.what());
    }
    return std::string("(no error)");
  };
  SensorLimits limits;
  limits.detection_probability = 0.0;
  EXPECT_THAT(message(limits), ::testing::HasSubstr("sensor.detection_probability = 0"));
  limits.detection_probability = 1.5;
  EXPECT_THAT(message(limits), ::testing::HasSubstr("sensor.detection_probability = 1.5"));
  limits = {};
  limits.field_of_regard_rad = std::array<double, 2>{1.0, 1.0};
  EXPECT_THAT(message(limits), ::testing::HasSubstr("an empty sector sees nothing"));
  limits = {};
  limits.max_range_m = std::nan("");
  EXPECT_THAT(message(limits), ::testing::HasSubstr("sensor.max_range_m = nan"));
}

// ---- whole runs --------------------------------------------------------------------------------

Scenario elevated_pair(double altitude_m) {
  Scenario scenario;
  scenario.time = {1.0, 120};
  scenario.target.velocity_mps = {4.0, 1.0};
  scenario.wind_velocity_mps = {1.0, -2.0};
  for (double theta : {0.0, kPi / 2}) {
    AircraftSpec aircraft;
    aircraft.position_m = 300.0 * Eigen::Vector2d(std::cos(theta), std::sin(theta));
    aircraft.heading_rad = theta + kPi / 2;
    aircraft.altitude_m = altitude_m;
    scenario.aircraft.push_back(aircraft);
  }
  scenario.sensor = SensorModel(20.0, 0.01, 0.005);
  scenario.sensor.limits.max_range_m = 2000.0;
  scenario.sensor.limits.field_of_regard_rad =
      std::array<double, 2>{1.5, 1.7};  // a narrow left-looking sector
  scenario.sensor.limits.detection_probability = 0.9;
  return scenario;
}

// The constant-velocity information written as a batch sum, in long double:
// J_K = Φ^{-ᵀK} J_0 Φ^{-K} + Σ_k Φ^{-ᵀ(K−k)} Hᵀ_k R⁻¹ H_k Φ^{-(K−k)}, with each measured channel's
// full 1×4 row of measurement_jacobian() at each pose (the position channels' velocity columns
// are zero), P_d, and visibility from in_view.
Eigen::Matrix4d long_double_batch(const SensingGeometry& geometry, const SensorModel& sensor,
                                  const InformationOptions& options) {
  using Long4 = Eigen::Matrix<long double, 4, 4>;
  const int epochs = geometry.epochs();
  auto inverse_transition = [&](int n) {
    Long4 phi = Long4::Identity();
    phi(0, 2) = phi(1, 3) = -static_cast<long double>(n) * options.step_s;
    return phi;
  };
  Long4 reference = inverse_transition(epochs).transpose() *
                    options.prior_information().cast<long double>() * inverse_transition(epochs);
  const double sigmas[channel_count] = {sensor.range_sigma_m, sensor.bearing_sigma_rad,
                                        sensor.elevation_sigma_rad, sensor.range_rate_sigma_mps};
  const long double detection = sensor.limits.detection_probability;
  for (int row = 0; row < epochs; ++row) {
    const Long4 phi = inverse_transition(epochs - (row + 1));
    for (int i = 0; i < geometry.aircraft(); ++i) {
      const SensingPose pose = geometry.pose(row, i);
      if (!in_view(sensor.limits, pose)) continue;
      const Eigen::Matrix<double, channel_count, 4> h = measurement_jacobian(pose);
      Long4 m = Long4::Zero();
      for (int c = 0; c < channel_count; ++c) {
        if (std::isinf(sigmas[c])) continue;
        const Eigen::Matrix<long double, 1, 4> r = h.row(c).cast<long double>();
        m += detection / (static_cast<long double>(sigmas[c]) * sigmas[c]) * r.transpose() * r;
      }
      reference += phi.transpose() * m * phi;
    }
  }
  return reference.cast<double>();
}

TEST(ElevatedRuns, InformationEqualsALongDoubleBatchOverTheTrajectory) {
  // Reference: long_double_batch(). The recursion and the batch agree to the conditioning of J
  // (≲1e4 here) times ε: 1e-11 relative (unit diagonal).
  const Scenario scenario = elevated_pair(1000.0);
  const Trajectory trajectory = simulate(scenario);
  const SensingGeometry geometry = trajectory.sensing_geometry();
  const InformationOptions options = scenario.information_options();
  const Eigen::MatrixXd actual = final_fisher_information(geometry, scenario.sensor, options);
  const Eigen::Matrix4d expected = long_double_batch(geometry, scenario.sensor, options);
  EXPECT_TRUE(MatricesNear(testing::unit_diagonal(actual, expected),
                           testing::unit_diagonal(expected, expected), 1e-11, Compare::absolute));
  // Some epochs are out of view (the left-looking sector), some in: the limits act.
  const auto measured = trajectory.measured(scenario.sensor.limits);
  EXPECT_GT(measured.count(), 0);
  EXPECT_LT(measured.count(), 2 * geometry.epochs());
}

TEST(ElevatedRuns, RangeRateInformationEqualsALongDoubleBatchOnTheFullState) {
  // The range rate informs the velocity: the same batch sum (long_double_batch(), range rate
  // included, σ_ṙ = 0.3 m/s). The geometry's relative velocity is first checked against its
  // definition, recomputed here (the airspeed flown into the epoch, the previous row's command,
  // along the heading at the epoch, plus the wind, minus the target's velocity). Tolerance as
  // above.
  Scenario scenario = elevated_pair(1000.0);
  scenario.sensor.range_rate_sigma_mps = 0.3;
  const Trajectory trajectory = simulate(scenario);
  const SensingGeometry geometry = trajectory.sensing_geometry();
  const InformationOptions options = scenario.information_options();
  for (int row = 0; row < geometry.epochs(); ++row) {
    for (int i = 0; i < geometry.aircraft(); ++i) {
      const int k = row + 1;  // trajectory row of epoch k
      const double heading = trajectory.heading_rad(k, i);
      const Eigen::Vector2d expected_velocity =
          trajectory.speed_mps(k - 1, i) * Eigen::Vector2d(std::cos(heading), std::sin(heading)) +
          scenario.wind_velocity_mps - scenario.target.velocity_mps;
      ASSERT_LT((geometry.pose(row, i).relative_velocity_mps - expected_velocity).norm(), 1e-12);
    }
  }
  const Eigen::MatrixXd actual = final_fisher_information(geometry, scenario.sensor, options);
  const Eigen::Matrix4d expected = long_double_batch(geometry, scenario.sensor, options);
  EXPECT_TRUE(MatricesNear(testing::unit_diagonal(actual, expected),
                           testing::unit_diagonal(expected, expected), 1e-11, Compare::absolute));
  // The range rate changes the bound, and most on the velocity: the velocity information grows
  // by more than the position information does (relative to the bound without it).
  Scenario without = scenario;
  without.sensor.range_rate_sigma_mps = kInf;
  const Eigen::MatrixXd before = final_fisher_information(geometry, without.sensor, options);
  const Eigen::Matrix4d gain = actual - before;
  const double velocity_gain =
      gain.bottomRightCorner<2, 2>().trace() / before.bottomRightCorner<2, 2>().trace();
  const double position_gain =
      gain.topLeftCorner<2, 2>().trace() / before.topLeftCorner<2, 2>().trace();
  EXPECT_GT(velocity_gain, position_gain);
}

TEST(ElevatedRuns, TheInformationFilterAddsTheRangeRateAsTheRecursionDoes) {
  // simulate_summary() streams InformationFilter::step() over Simulation::pose(): the same J_K as
  // the recursion over the stored trajectory (same operations: 1e-12 relative).
  Scenario scenario = elevated_pair(700.0);
  scenario.sensor.range_rate_sigma_mps = 0.5;
  const RunSummary summary = simulate_summary(scenario);
  const Trajectory trajectory = simulate(scenario);
  const Criteria stored = evaluate_criteria(final_fisher_information(
      trajectory.sensing_geometry(), scenario.sensor, scenario.information_options()));
  EXPECT_NEAR(summary.final_criteria.log_det, stored.log_det, 1e-12 * std::abs(stored.log_det));
  EXPECT_NEAR(summary.final_criteria.rho_max_m, stored.rho_max_m, 1e-10 * stored.rho_max_m);
}

TEST(ElevatedRuns, TheRangeRateNeedsTheConstantVelocityModel) {
  Scenario scenario = elevated_pair(700.0);
  scenario.target.velocity_mps.setZero();
  scenario.estimation.target_model = TargetModel::static_position;
  scenario.sensor.range_rate_sigma_mps = 0.5;
  try {
    scenario.validate();
    FAIL() << "a static model with the range rate was accepted";
  } catch (const InputError& error) {
    EXPECT_THAT(error.what(), ::testing::HasSubstr("sensor.range_rate_sigma_mps"));
    EXPECT_THAT(error.what(), ::testing::HasSubstr("constant_velocity"));
  }
}

TEST(ElevatedRuns, RotatingAndTranslatingTheSceneChangesNoCriterion) {
  // Invariance: rotate every position, velocity, heading and the wind by φ about a point and
  // translate; the field of regard is relative to the heading, so it turns with the scene. The
  // closed loop is rotation-equivariant up to round-off amplified by the loop (~1e-12 here):
  // η̂ and ρ_max to 1e-9 relative.
  const Scenario base = elevated_pair(800.0);
  const RunSummary reference = simulate_summary(base);
  for (double phi : {0.4, 2.0, -2.7}) {
    Scenario turned = base;
    const Eigen::Rotation2Dd rotation(phi);
    const Eigen::Vector2d shift(-1234.5, 678.0);
    turned.target.position_m = rotation * base.target.position_m + shift;
    turned.target.velocity_mps = rotation * base.target.velocity_mps;
    turned.wind_velocity_mps = rotation * base.wind_velocity_mps;
    for (std::size_t i = 0; i < base.aircraft.size(); ++i) {
      turned.aircraft[i].position_m = rotation * base.aircraft[i].position_m + shift;
      turned.aircraft[i].heading_rad = base.aircraft[i].heading_rad + phi;
    }
    const RunSummary summary = simulate_summary(turned);
    EXPECT_NEAR(summary.final_eta_hat, reference.final_eta_hat, 1e-9 * reference.final_eta_hat);
    EXPECT_NEAR(summary.final_criteria.rho_max_m, reference.final_criteria.rho_max_m,
                1e-9 * reference.final_criteria.rho_max_m);
    EXPECT_EQ(summary.measured_epochs, reference.measured_epochs);
  }
}

TEST(ElevatedRuns, SwappingAircraftChangesNoInformation) {
  // The information is a sum over aircraft: permuting the geometry's columns (ranges, bearings,
  // heights, headings together) changes only the order of additions: 1e-14 relative.
  const Scenario scenario = elevated_pair(1000.0);
  SensingGeometry geometry = simulate(scenario).sensing_geometry();
  const Eigen::MatrixXd before =
      final_fisher_information(geometry, scenario.sensor, scenario.information_options());
  for (Eigen::MatrixXd* matrix :
       {&geometry.range_m, &geometry.bearing_rad, &geometry.height_m, &geometry.heading_rad}) {
    matrix->col(0).swap(matrix->col(1));
  }
  const Eigen::MatrixXd after =
      final_fisher_information(geometry, scenario.sensor, scenario.information_options());
  EXPECT_TRUE(MatricesNear(testing::unit_diagonal(after, before),
                           testing::unit_diagonal(before, before), 1e-14, Compare::absolute));
}

TEST(ElevatedRuns, StreamingSummaryEqualsTheStoredHistory) {
  // simulate_summary streams through the same filter as information_history: identical.
  const Scenario scenario = elevated_pair(600.0);
  const Trajectory trajectory = simulate(scenario);
  const InformationHistory history = scenario_information(scenario, trajectory);
  const RunSummary summary = simulate_summary(scenario);
  const int last = history.epochs() - 1;
  EXPECT_EQ(summary.final_eta_hat, history.eta_hat[last]);
  EXPECT_EQ(summary.final_criteria.rho_max_m, history.rho_max_m[last]);
  EXPECT_EQ(summary.final_criteria.a_position_m2, history.a_position_m2[last]);
  for (int i = 0; i < 2; ++i) {
    EXPECT_EQ(summary.min_range_m(i), trajectory.range_m.col(i).minCoeff());
    EXPECT_EQ(summary.max_range_m(i), trajectory.range_m.col(i).maxCoeff());
  }
}

TEST(ElevatedRuns, ZeroAltitudeIsExactlyThePlanarRun) {
  // With every altitude 0 and no elevation channel the generalised model is the paper's.
  Scenario planar = elevated_pair(0.0);
  planar.sensor = SensorModel(20.0, 0.01);
  Scenario with_elevation = planar;
  with_elevation.sensor.elevation_sigma_rad = 0.005;  // Δh = 0: the elevation tells nothing
  const InformationHistory a = scenario_information(planar, simulate(planar));
  const InformationHistory b = scenario_information(with_elevation, simulate(with_elevation));
  EXPECT_EQ(a.eta_hat, b.eta_hat);
  EXPECT_EQ(a.rho_max_m, b.rho_max_m);
}

TEST(ElevatedRuns, BearingsOnlyFromOneStaticAircraftIsReportedSingular) {
  // One aircraft, bearings only, static target, the aircraft not moving relative to the target
  // in bearing (flying straight at it would be needed; here a single epoch): rank 1.
  const SensingGeometry geometry(Eigen::MatrixXd::Constant(1, 1, 300.0),
                                 Eigen::MatrixXd::Constant(1, 1, 0.3));
  InformationOptions options;  // static, no prior
  const InformationHistory history =
      information_history(geometry, SensorModel(kInf, 0.01), options, 300.0);
  EXPECT_TRUE(history.singular[0]);
  EXPECT_EQ(history.rho_max_m[0], kInf);
  EXPECT_EQ(history.eta_hat[0], 0.0);
}

}  // namespace
}  // namespace standoff
