// Fisher recursion (Eqs. 15–16, 34–36) with and without process noise.
#include "standoff/information/fisher.hpp"

#include <gtest/gtest.h>

#include <Eigen/LU>
#include <cmath>
#include <limits>
#include <numbers>
#include <random>
#include <string>

#include "compare.hpp"
#include "reference.hpp"
#include "standoff/analysis/sensitivity.hpp"
#include "standoff/error.hpp"
#include "standoff/information/criteria.hpp"

namespace standoff {
namespace {

using testing::Compare;
using testing::LongMatrix;
using testing::MatricesNear;

constexpr double kPi = std::numbers::pi;
constexpr double kDegree = kPi / 180.0;

InformationOptions constant_velocity_options() {
  InformationOptions options;
  options.model = TargetModel::constant_velocity;
  return options;
}

// Σ_i H_iᵀ R⁻¹ H_i at one epoch from the public per-aircraft function.
Eigen::MatrixXd epoch_measurement(const SensingGeometry& geometry, int row,
                                  const SensorModel& sensor, int dimension) {
  Eigen::MatrixXd m = Eigen::MatrixXd::Zero(dimension, dimension);
  for (int i = 0; i < geometry.aircraft(); ++i) {
    m.topLeftCorner(2, 2) +=
        measurement_information(sensor, geometry.range_m(row, i), geometry.bearing_rad(row, i));
  }
  return m;
}

TEST(FisherRecursion, StaticTargetIsTheSumOfMeasurements) {
  // Reference: Φ = I and J_0 = 0 (Sec. V.A) make J_k = Σ_{j≤k} M_j; the library may associate
  // the 40 × 3 positive terms differently, so the bound is n ε ≈ 120 · 1.1e-16 = 1.3e-14
  // relative to the sum's norm: 2e-14.
  std::mt19937_64 random(1);
  const SensingGeometry geometry = testing::random_geometry(random, 40, 3, 300.0);
  const SensorModel sensor{20.0, 2.0 * kDegree};
  const std::vector<Eigen::MatrixXd> history = fisher_information(geometry, sensor, {});
  ASSERT_EQ(history.size(), 40u);
  Eigen::MatrixXd sum = Eigen::MatrixXd::Zero(2, 2);
  for (int k = 1; k <= 40; ++k) {
    sum += epoch_measurement(geometry, k - 1, sensor, 2);
    EXPECT_TRUE(MatricesNear(history[static_cast<std::size_t>(k - 1)] / sum.norm(),
                             sum / sum.norm(), 2e-14, Compare::absolute))
        << "k = " << k;
  }
  EXPECT_TRUE(MatricesNear(final_fisher_information(geometry, sensor, {}), history.back(), 0.0,
                           Compare::absolute));
}

TEST(FisherRecursion, ConstantVelocityMatchesLongDoubleBatchAtBadScaling) {
  // The hard case of the issue: P_0 = diag(1000², 1000², 100², 100²) (Eq. 36) and σ_R = 3 cm, so
  // the prior is 1e-6 … 1e-4 while position information reaches 1e6 and velocity 1e13.
  // Reference: the batch information Σ_j Φ^{-(K-j)}ᵀ M_j Φ^{-(K-j)} + Φ^{-K}ᵀ J_0 Φ^{-K} in long
  // double (a second derivation: closed-form powers instead of a recursion, 11 more bits).
  // Compared after scaling to unit diagonal so every entry is O(1): the recursion adds K ≤ 450
  // propagated PSD terms, each with O(ε) relative error, so at worst ~K ε ≈ 1e-13 (typically
  // √K ε; observed ≤ 1.3e-15). Tolerance 1e-13.
  const SensingGeometry geometry = testing::orbit_geometry(450, 300.0, kPi / 2);
  for (double range_sigma : {0.03, 52.35, 1e4}) {
    const SensorModel sensor{range_sigma, kDegree};
    const InformationOptions options = constant_velocity_options();
    const std::vector<Eigen::MatrixXd> history = fisher_information(geometry, sensor, options);
    const LongMatrix prior = testing::to_long(options.prior_information());
    for (int k : {1, 2, 10, 100, 450}) {
      const LongMatrix reference = testing::long_batch_information(
          geometry, k, sensor.range_weight(), sensor.bearing_weight(), options.model, 1.0L, prior);
      const Eigen::MatrixXd expected = testing::to_double(reference);
      const Eigen::MatrixXd& actual = history[static_cast<std::size_t>(k - 1)];
      const Eigen::MatrixXd unit = testing::unit_diagonal(expected, expected);
      EXPECT_TRUE(
          MatricesNear(testing::unit_diagonal(actual, expected), unit, 1e-13, Compare::absolute))
          << "sigma_R = " << range_sigma << ", k = " << k;
      // The unit-diagonal matrix S is well conditioned although J is not (its diagonal spans
      // 1e-4 … 3e10): κ(S) < 100 (checked). A perturbation δ ≤ 1e-13 of S then moves log det by
      // ≤ n κ(S) δ ≈ 4e-11 and ρ_max, a relatively by ≤ κ(S) δ ≈ 1e-11.
      const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> spectrum(unit);
      ASSERT_LT(spectrum.eigenvalues().maxCoeff() / spectrum.eigenvalues().minCoeff(), 100.0);
      const Criteria criteria = evaluate_criteria(actual);
      ASSERT_FALSE(criteria.singular);
      EXPECT_NEAR(criteria.log_det, static_cast<double>(testing::long_log_det(reference)), 4e-11)
          << "sigma_R = " << range_sigma << ", k = " << k;
      // ρ_max and A from the long-double inverse.
      const LongMatrix covariance = testing::long_inverse(reference);
      const Eigen::Matrix2d position = testing::to_double(covariance.topLeftCorner(2, 2));
      const double rho =
          std::sqrt(Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d>(position).eigenvalues()(1));
      EXPECT_NEAR(criteria.rho_max_m, rho, 1e-11 * rho) << "k = " << k;
      const double trace = static_cast<double>(covariance.topLeftCorner(2, 2).trace());
      EXPECT_NEAR(criteria.a_position_m2, trace, 1e-11 * trace) << "k = " << k;
    }
  }
}

// Kalman covariance recursion, a second derivation of J_k⁻¹ with explicit inverses only of
// well-conditioned matrices: P⁻ = Φ P Φᵀ + Q, then for each aircraft
// P ← P⁻ − P⁻ Hᵀ (H P⁻ Hᵀ + R)⁻¹ H P⁻ (sequential updates, Eq. 16's independence).
std::vector<Eigen::MatrixXd> covariance_recursion(const SensingGeometry& geometry,
                                                  const SensorModel& sensor,
                                                  const InformationOptions& options,
                                                  const Eigen::MatrixXd& prior_covariance) {
  const int d = state_dimension(options.model);
  const Eigen::MatrixXd phi = options.transition();
  const Eigen::MatrixXd q =
      options.process_noise ? *options.process_noise : Eigen::MatrixXd::Zero(d, d);
  Eigen::MatrixXd p = prior_covariance;
  std::vector<Eigen::MatrixXd> history;
  for (int row = 0; row < geometry.epochs(); ++row) {
    p = phi * p * phi.transpose() + q;
    for (int i = 0; i < geometry.aircraft(); ++i) {
      Eigen::MatrixXd h = Eigen::MatrixXd::Zero(2, d);
      h.leftCols(2) =
          measurement_jacobian_position(geometry.range_m(row, i), geometry.bearing_rad(row, i));
      Eigen::Matrix2d r = Eigen::Vector2d(sensor.range_sigma_m * sensor.range_sigma_m,
                                          sensor.bearing_sigma_rad * sensor.bearing_sigma_rad)
                              .asDiagonal();
      const Eigen::MatrixXd innovation = h * p * h.transpose() + r;
      p = p - p * h.transpose() * innovation.inverse() * h * p;
      p = 0.5 * (p + p.transpose()).eval();
    }
    history.push_back(p);
  }
  return history;
}

TEST(FisherRecursion, AgreesWithCovarianceFormWhereWellConditioned) {
  // Reference: the Kalman covariance recursion (above). With P_0 = diag(100², 100², 10², 10²),
  // σ_R = 40 m, σ_θ = 2° and 30 epochs every matrix has condition < 1e6, so the covariance form
  // (which subtracts) loses at most ~1e6 ε ≈ 1e-10 relative: tolerance 1e-8 on J⁻¹ scaled to
  // unit diagonal. With and without process noise.
  const SensingGeometry geometry = testing::orbit_geometry(30, 300.0, 1.1);
  const SensorModel sensor{40.0, 2.0 * kDegree};
  const Eigen::MatrixXd prior = default_prior_covariance(100.0, 10.0);
  for (bool with_noise : {false, true}) {
    InformationOptions options = constant_velocity_options();
    options.prior_covariance = prior;
    if (with_noise) {
      Eigen::MatrixXd q(4, 4);  // white-acceleration model, q = 0.5 m²/s³
      const double t = 1.0, s = 0.5;
      q << t * t * t / 3, 0, t * t / 2, 0, 0, t * t * t / 3, 0, t * t / 2, t * t / 2, 0, t, 0, 0,
          t * t / 2, 0, t;
      options.process_noise = s * q;
    }
    const std::vector<Eigen::MatrixXd> information = fisher_information(geometry, sensor, options);
    const std::vector<Eigen::MatrixXd> covariance =
        covariance_recursion(geometry, sensor, options, prior);
    for (std::size_t j = 0; j < information.size(); ++j) {
      const Eigen::MatrixXd inverse = information[j].inverse();
      EXPECT_TRUE(MatricesNear(testing::unit_diagonal(inverse, covariance[j]),
                               testing::unit_diagonal(covariance[j], covariance[j]), 1e-8,
                               Compare::absolute))
          << "noise " << with_noise << ", k = " << j + 1;
    }
  }
}

// J_k = (Φ J_{k-1}⁻¹ Φᵀ + Q)⁻¹ + M_k with explicit inverses (the naive formula).
std::vector<Eigen::MatrixXd> naive_recursion(const SensingGeometry& geometry,
                                             const SensorModel& sensor,
                                             const InformationOptions& options) {
  const int d = state_dimension(options.model);
  const Eigen::MatrixXd phi = options.transition();
  Eigen::MatrixXd j = options.prior_information();
  std::vector<Eigen::MatrixXd> history;
  for (int row = 0; row < geometry.epochs(); ++row) {
    j = (phi * j.inverse() * phi.transpose() + *options.process_noise).inverse() +
        epoch_measurement(geometry, row, sensor, d);
    history.push_back(j);
  }
  return history;
}

TEST(FisherRecursion, ProcessNoiseMatchesNaiveFormulaWhereWellConditioned) {
  // Reference: the naive formula with explicit inverses, valid here because every J has
  // condition < 1e5 (P_0 = diag(50², 50², 5², 5²), σ_R = 30 m, σ_θ = 3°, 25 epochs): the
  // explicit inverses lose ≲ 1e5 ε ≈ 2e-11, tolerance 1e-9 on unit-diagonal J. Three noise
  // matrices: full rank, singular (velocity only — the Woodbury form needs no Q⁻¹), and rank one.
  const SensingGeometry geometry = testing::orbit_geometry(25, 300.0, 0.8);
  const SensorModel sensor{30.0, 3.0 * kDegree};
  Eigen::MatrixXd full(4, 4);
  full << 1.0 / 3, 0, 0.5, 0, 0, 1.0 / 3, 0, 0.5, 0.5, 0, 1, 0, 0, 0.5, 0, 1;
  const Eigen::MatrixXd velocity_only = Eigen::Vector4d(0, 0, 0.3, 0.3).asDiagonal();
  const Eigen::Vector4d g(0.2, -0.1, 0.5, 0.4);
  const Eigen::MatrixXd rank_one = g * g.transpose();
  for (const Eigen::MatrixXd& q : {full, velocity_only, rank_one}) {
    InformationOptions options = constant_velocity_options();
    options.prior_covariance = default_prior_covariance(50.0, 5.0);
    options.process_noise = q;
    const std::vector<Eigen::MatrixXd> actual = fisher_information(geometry, sensor, options);
    const std::vector<Eigen::MatrixXd> expected = naive_recursion(geometry, sensor, options);
    for (std::size_t j = 0; j < actual.size(); ++j) {
      EXPECT_TRUE(MatricesNear(testing::unit_diagonal(actual[j], expected[j]),
                               testing::unit_diagonal(expected[j], expected[j]), 1e-9,
                               Compare::absolute))
          << "k = " << j + 1 << "\nQ =\n"
          << q;
    }
  }
}

TEST(FisherRecursion, StaticTargetWithProcessNoiseAndNoPrior) {
  // Reference: with J_0 = 0, J_1 = M_1 (no information to propagate), then the naive formula
  // J_2 = (M_1⁻¹ + Q)⁻¹ + M_2 (M_1 regular: two aircraft, both channels). 1e-12 relative:
  // a 2×2 explicit inverse of a matrix with condition < 1e3.
  const SensingGeometry geometry = testing::orbit_geometry(2, 300.0, 1.0);
  const SensorModel sensor{30.0, kDegree};
  InformationOptions options;
  options.process_noise = Eigen::Matrix2d::Identity() * 4.0;
  const std::vector<Eigen::MatrixXd> actual = fisher_information(geometry, sensor, options);
  const Eigen::MatrixXd m1 = epoch_measurement(geometry, 0, sensor, 2);
  const Eigen::MatrixXd m2 = epoch_measurement(geometry, 1, sensor, 2);
  EXPECT_TRUE(MatricesNear(actual[0] / m1.norm(), m1 / m1.norm(), 1e-15, Compare::absolute));
  const Eigen::MatrixXd j2 = (m1.inverse() + *options.process_noise).inverse() + m2;
  EXPECT_TRUE(MatricesNear(actual[1] / j2.norm(), j2 / j2.norm(), 1e-12, Compare::absolute));
}

TEST(FisherRecursion, VanishingProcessNoiseRecoversTheDeterministicRecursion) {
  // Reference: the Q = 0 recursion. J depends smoothly on Q with ∂J/∂Q = O(‖J‖²), so for
  // Q = ε Q₀ the unit-diagonal difference is O(ε ‖J‖): it must shrink ~linearly with ε and be
  // below 1e-12 once ε ‖J‖ < 1e-13 (and exactly Q = 0 must give the same doubles).
  const SensingGeometry geometry = testing::orbit_geometry(100, 300.0, kPi / 2);
  const SensorModel sensor{10.0, kDegree};
  const InformationOptions deterministic = constant_velocity_options();
  const Eigen::MatrixXd expected = final_fisher_information(geometry, sensor, deterministic);
  const double scale = expected.diagonal().maxCoeff();
  double previous = std::numeric_limits<double>::infinity();
  for (double epsilon : {1e-8, 1e-11, 1e-14, 1e-17, 1e-20}) {
    InformationOptions options = deterministic;
    options.process_noise = epsilon * Eigen::MatrixXd::Identity(4, 4);
    const Eigen::MatrixXd actual = final_fisher_information(geometry, sensor, options);
    const double difference =
        (testing::unit_diagonal(actual, expected) - testing::unit_diagonal(expected, expected))
            .cwiseAbs()
            .maxCoeff();
    EXPECT_LE(difference, std::max(1e-13, 100.0 * epsilon * scale)) << "epsilon " << epsilon;
    EXPECT_LE(difference, previous + 1e-14);
    previous = difference;
  }
  InformationOptions zero = deterministic;
  zero.process_noise = Eigen::MatrixXd::Zero(4, 4);
  EXPECT_TRUE(MatricesNear(final_fisher_information(geometry, sensor, zero), expected, 0.0,
                           Compare::absolute));
}

Eigen::Matrix2d rotation(double angle) {
  Eigen::Matrix2d r;
  r << std::cos(angle), -std::sin(angle), std::sin(angle), std::cos(angle);
  return r;
}

TEST(FisherRecursion, RotatingTheSceneRotatesTheInformation) {
  // Invariance: rotating the whole scene by φ (θ_i → θ_i + φ) maps the target state by
  // R = diag(R_φ, R_φ), so J → R J Rᵀ; with the isotropic prior of Eq. 36 and an isotropic Q every
  // criterion is unchanged. Rounding of cos/sin of shifted angles: 1e-13 on unit-diagonal J,
  // 1e-11 on log det (absolute) and ρ (relative).
  const SensingGeometry geometry = testing::orbit_geometry(200, 300.0, 1.3);
  const SensorModel sensor{5.0, kDegree};
  for (bool with_noise : {false, true}) {
    InformationOptions options = constant_velocity_options();
    if (with_noise) options.process_noise = 1e-3 * Eigen::MatrixXd::Identity(4, 4);
    const Eigen::MatrixXd j = final_fisher_information(geometry, sensor, options);
    for (double phi : {0.3, -2.0, kPi}) {
      SensingGeometry rotated = geometry;
      rotated.bearing_rad.array() += phi;
      Eigen::Matrix4d r = Eigen::Matrix4d::Zero();
      r.topLeftCorner<2, 2>() = rotation(phi);
      r.bottomRightCorner<2, 2>() = rotation(phi);
      const Eigen::MatrixXd expected = r * j * r.transpose();
      const Eigen::MatrixXd actual = final_fisher_information(rotated, sensor, options);
      EXPECT_TRUE(MatricesNear(testing::unit_diagonal(actual, expected),
                               testing::unit_diagonal(expected, expected), 1e-13,
                               Compare::absolute));
      const Criteria a = evaluate_criteria(actual), b = evaluate_criteria(j);
      EXPECT_NEAR(a.log_det, b.log_det, 1e-11);
      EXPECT_NEAR(a.rho_max_m, b.rho_max_m, 1e-11 * b.rho_max_m);
      EXPECT_NEAR(a.a_position_m2, b.a_position_m2, 1e-11 * b.a_position_m2);
      EXPECT_NEAR(a.a_velocity_m2ps2, b.a_velocity_m2ps2, 1e-11 * b.a_velocity_m2ps2);
    }
  }
}

TEST(FisherRecursion, SwappingAircraftChangesNothing) {
  // Invariance (Eq. 16 sums over aircraft): swapping the columns only reorders one addition per
  // epoch: 1e-15 relative on unit-diagonal J.
  const SensingGeometry geometry = testing::orbit_geometry(300, 300.0, 2.0);
  SensingGeometry swapped = geometry;
  swapped.range_m.col(0) = geometry.range_m.col(1);
  swapped.range_m.col(1) = geometry.range_m.col(0);
  swapped.bearing_rad.col(0) = geometry.bearing_rad.col(1);
  swapped.bearing_rad.col(1) = geometry.bearing_rad.col(0);
  const SensorModel sensor{25.0, 0.5 * kDegree};
  for (const InformationOptions& options : {InformationOptions{}, constant_velocity_options()}) {
    const Eigen::MatrixXd a = final_fisher_information(geometry, sensor, options);
    const Eigen::MatrixXd b = final_fisher_information(swapped, sensor, options);
    EXPECT_TRUE(MatricesNear(testing::unit_diagonal(b, a), testing::unit_diagonal(a, a), 1e-14,
                             Compare::absolute));
  }
}

TEST(FisherRecursion, AnyNumberOfAircraftAddsTheirInformation) {
  // Reference (Eq. 16): the information of a 3-aircraft team equals the sum of three 1-aircraft
  // runs for the static model without prior (everything is linear): 1e-14 relative.
  std::mt19937_64 random(9);
  const SensingGeometry geometry = testing::random_geometry(random, 60, 3, 300.0);
  const SensorModel sensor{15.0, 1.5 * kDegree};
  Eigen::MatrixXd sum = Eigen::MatrixXd::Zero(2, 2);
  for (int i = 0; i < 3; ++i) {
    SensingGeometry one;
    one.range_m = geometry.range_m.col(i);
    one.bearing_rad = geometry.bearing_rad.col(i);
    sum += final_fisher_information(one, sensor, {});
  }
  const Eigen::MatrixXd all = final_fisher_information(geometry, sensor, {});
  EXPECT_TRUE(MatricesNear(all / sum.norm(), sum / sum.norm(), 1e-14, Compare::absolute));
}

TEST(FisherRecursion, ZeroEpochsAndTheDefaultPriors) {
  // Sec. V.A: no prior for the static target; Eq. 36: P_0 = diag(1000², 1000², 100², 100²).
  SensingGeometry empty;
  empty.range_m.resize(0, 2);
  empty.bearing_rad.resize(0, 2);
  const SensorModel sensor;
  EXPECT_TRUE(fisher_information(empty, sensor, {}).empty());
  EXPECT_TRUE(MatricesNear(final_fisher_information(empty, sensor, {}), Eigen::Matrix2d::Zero(),
                           0.0, Compare::absolute));
  const Eigen::Matrix4d eq36_information = Eigen::Vector4d(1e-6, 1e-6, 1e-4, 1e-4).asDiagonal();
  EXPECT_TRUE(MatricesNear(constant_velocity_options().prior_information(), eq36_information, 1e-22,
                           Compare::absolute));
  EXPECT_TRUE(MatricesNear(default_prior_covariance(),
                           Eigen::Vector4d(1e6, 1e6, 1e4, 1e4).asDiagonal().toDenseMatrix(), 0.0,
                           Compare::absolute));
  // A user prior is inverted (explicit inverse of a well-conditioned 2×2: 1e-15).
  InformationOptions custom;
  Eigen::Matrix2d p0;
  p0 << 4.0, 1.0, 1.0, 3.0;
  custom.prior_covariance = p0;
  EXPECT_TRUE(MatricesNear(custom.prior_information(), p0.inverse(), 1e-15));
}

TEST(FisherRecursion, TransitionIsEq34AndItsInverseIsExact) {
  // Eq. 34, and Φ⁻¹ = Φ(−T_s) exactly (the products involve only 0, 1 and ±T).
  const Eigen::MatrixXd phi = transition_matrix(TargetModel::constant_velocity, 0.7);
  Eigen::Matrix4d eq34 = Eigen::Matrix4d::Identity();
  eq34(0, 2) = eq34(1, 3) = 0.7;
  EXPECT_TRUE(MatricesNear(phi, eq34, 0.0, Compare::absolute));
  Eigen::Matrix4d phi_inverse = Eigen::Matrix4d::Identity();
  phi_inverse(0, 2) = phi_inverse(1, 3) = -0.7;
  EXPECT_TRUE(MatricesNear(phi * phi_inverse, Eigen::Matrix4d::Identity(), 0.0, Compare::absolute));
  EXPECT_TRUE(MatricesNear(phi_inverse * phi, Eigen::Matrix4d::Identity(), 0.0, Compare::absolute));
  EXPECT_TRUE(MatricesNear(transition_matrix(TargetModel::static_position, 2.0),
                           Eigen::Matrix2d::Identity(), 0.0, Compare::absolute));
  EXPECT_EQ(state_dimension(TargetModel::static_position), 2);
  EXPECT_EQ(state_dimension(TargetModel::constant_velocity), 4);
}

TEST(IdealInformation, StaticWithoutPriorIsKSquaredEtaStar) {
  // Eq. 33: η_k^ideal = k² η_D* with η_D* of Eq. 23 (the closed form of the analysis module).
  // 1e-14: k additions of w·I.
  const SensorModel sensor{52.35, kDegree};
  const std::vector<Eigen::MatrixXd> ideal = ideal_fisher_information(50, 300.0, sensor, {});
  for (int k = 1; k <= 50; ++k) {
    const double det = ideal[static_cast<std::size_t>(k - 1)].determinant();
    EXPECT_NEAR(det, k * k * eta_d_star(300.0, sensor), 1e-14 * det) << "k = " << k;
  }
}

TEST(IdealInformation, EqualsTheRecursionOfTheIdealConfiguration) {
  // Reference: fisher_information of a rigid [r_min, r_min, π/2] team rotating at u/r_min
  // (μ_ideal, Eq. 13) — its measurement information is w·I at every epoch regardless of θ.
  // Constant-velocity model with the Eq. 36 prior and σ_R = 3 cm: 1e-12 on unit-diagonal J.
  const int epochs = 450;
  SensingGeometry geometry;
  geometry.range_m = Eigen::MatrixXd::Constant(epochs, 2, 300.0);
  geometry.bearing_rad.resize(epochs, 2);
  for (int j = 0; j < epochs; ++j) {
    geometry.bearing_rad(j, 0) = (j + 1) * 20.0 / 300.0;
    geometry.bearing_rad(j, 1) = geometry.bearing_rad(j, 0) + kPi / 2;
  }
  const SensorModel sensor{0.03, kDegree};
  const InformationOptions options = constant_velocity_options();
  const std::vector<Eigen::MatrixXd> ideal =
      ideal_fisher_information(epochs, 300.0, sensor, options);
  const std::vector<Eigen::MatrixXd> flown = fisher_information(geometry, sensor, options);
  for (int k : {1, 7, 100, 450}) {
    const auto j = static_cast<std::size_t>(k - 1);
    EXPECT_TRUE(MatricesNear(testing::unit_diagonal(ideal[j], flown[j]),
                             testing::unit_diagonal(flown[j], flown[j]), 1e-12, Compare::absolute))
        << "k = " << k;
  }
}

template <typename Function>
void expect_input_error(Function&& function, const std::string& field) {
  try {
    function();
    ADD_FAILURE() << "expected InputError for " << field;
  } catch (const InputError& error) {
    const std::string message = error.what();
    EXPECT_NE(message.find(field), std::string::npos) << message;
    EXPECT_NE(message.find("must"), std::string::npos) << message;
  }
}

TEST(FisherRecursion, RejectsBadInputWithClearMessages) {
  SensingGeometry geometry = testing::orbit_geometry(3, 300.0, 1.0);
  const SensorModel sensor;
  SensingGeometry negative = geometry;
  negative.range_m(1, 0) = -2.0;
  expect_input_error([&] { fisher_information(negative, sensor, {}); }, "geometry.range_m(1, 0)");
  SensingGeometry nan = geometry;
  nan.bearing_rad(2, 1) = std::nan("");
  expect_input_error([&] { fisher_information(nan, sensor, {}); }, "geometry.bearing_rad(2, 1)");
  SensingGeometry shape = geometry;
  shape.bearing_rad.resize(3, 1);
  expect_input_error([&] { fisher_information(shape, sensor, {}); }, "geometry.bearing_rad");

  InformationOptions step;
  step.step_s = 0.0;
  expect_input_error([&] { fisher_information(geometry, sensor, step); }, "options.step_s");
  InformationOptions wrong_shape = constant_velocity_options();
  wrong_shape.prior_covariance = Eigen::Matrix2d::Identity();
  expect_input_error([&] { wrong_shape.validate(); }, "options.prior_covariance");
  InformationOptions singular_prior = constant_velocity_options();
  singular_prior.prior_covariance = Eigen::Vector4d(1, 1, 0, 1).asDiagonal().toDenseMatrix();
  expect_input_error([&] { singular_prior.validate(); }, "options.prior_covariance");
  InformationOptions indefinite_noise;
  indefinite_noise.process_noise = Eigen::Vector2d(1.0, -1.0).asDiagonal().toDenseMatrix();
  expect_input_error([&] { indefinite_noise.validate(); }, "options.process_noise");
  InformationOptions asymmetric_noise;
  Eigen::Matrix2d q;
  q << 1.0, 0.5, 0.0, 1.0;
  asymmetric_noise.process_noise = q;
  expect_input_error([&] { asymmetric_noise.validate(); }, "options.process_noise");
  expect_input_error([&] { ideal_fisher_information(-1, 300.0, sensor, {}); }, "epochs");
  expect_input_error([&] { ideal_fisher_information(3, 0.0, sensor, {}); }, "standoff_m");
  expect_input_error([&] { default_prior_covariance(-1.0, 1.0); }, "position_sigma_m");
  expect_input_error(
      [&] {
        fisher_information(geometry, SensorModel{-1.0, 1.0}, {});
      },
      "sensor.range_sigma_m");
}

}  // namespace
}  // namespace standoff
