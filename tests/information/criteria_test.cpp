// Optimality criteria of an information matrix (Sec. III, Sec. V.A).
#include "standoff/information/criteria.hpp"

#include <gtest/gtest.h>

#include <Eigen/QR>
#include <cmath>
#include <limits>
#include <numbers>
#include <random>
#include <string>

#include "compare.hpp"
#include "reference.hpp"
#include "standoff/error.hpp"
#include "standoff/information/fisher.hpp"

namespace standoff {
namespace {

using testing::Compare;
using testing::LongMatrix;
using testing::MatricesNear;

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kPi = std::numbers::pi;

// Reference criteria in long double: explicit LLT inverse, log det from the Cholesky diagonal,
// eigenvalues of each block of the inverse from the long-double eigensolver.
struct ReferenceCriteria {
  double log_det, a, rho, a_velocity, e_velocity;
};

ReferenceCriteria reference_criteria(const Eigen::MatrixXd& information) {
  const LongMatrix j = testing::to_long(information);
  const LongMatrix inverse = testing::long_inverse(j);
  const Eigen::SelfAdjointEigenSolver<LongMatrix> position_spectrum(inverse.topLeftCorner(2, 2));
  ReferenceCriteria reference{static_cast<double>(testing::long_log_det(j)),
                              static_cast<double>(inverse.topLeftCorner(2, 2).trace()),
                              static_cast<double>(std::sqrt(position_spectrum.eigenvalues()(1))),
                              0.0, 0.0};
  if (inverse.rows() == 4) {
    const Eigen::SelfAdjointEigenSolver<LongMatrix> velocity_spectrum(
        inverse.bottomRightCorner(2, 2));
    reference.a_velocity = static_cast<double>(inverse.bottomRightCorner(2, 2).trace());
    reference.e_velocity = static_cast<double>(std::sqrt(velocity_spectrum.eigenvalues()(1)));
  }
  return reference;
}

void expect_blocks_near(const Criteria& c, const ReferenceCriteria& r, double tolerance) {
  EXPECT_NEAR(c.a_position_m2, r.a, tolerance * r.a);
  EXPECT_NEAR(c.e_position_m, r.rho, tolerance * r.rho);
  EXPECT_NEAR(c.a_velocity_m2ps2, r.a_velocity, tolerance * r.a_velocity);
  EXPECT_NEAR(c.e_velocity_mps, r.e_velocity, tolerance * r.e_velocity);
}

Eigen::MatrixXd random_spd(std::mt19937_64& random, int n, double log10_condition) {
  // Q diag(10^u) Qᵀ with a random orthogonal Q and log-uniform eigenvalues spanning the condition.
  std::normal_distribution<double> normal;
  Eigen::MatrixXd g(n, n);
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) g(i, j) = normal(random);
  const Eigen::HouseholderQR<Eigen::MatrixXd> qr(g);
  const Eigen::MatrixXd q = qr.householderQ();
  Eigen::VectorXd eigenvalues(n);
  for (int i = 0; i < n; ++i) eigenvalues(i) = std::pow(10.0, log10_condition * i / (n - 1));
  Eigen::MatrixXd spd = q * eigenvalues.asDiagonal() * q.transpose();
  return 0.5 * (spd + spd.transpose());
}

void expect_singular(const Criteria& criteria) {
  EXPECT_TRUE(criteria.singular);
  EXPECT_EQ(criteria.det, 0.0);
  EXPECT_EQ(criteria.log_det, -kInf);
  EXPECT_EQ(criteria.a_position_m2, kInf);
  EXPECT_EQ(criteria.e_position_m, kInf);
  EXPECT_EQ(criteria.rho_max_m, kInf);
  if (criteria.has_velocity) {
    EXPECT_EQ(criteria.a_velocity_m2ps2, kInf);
    EXPECT_EQ(criteria.e_velocity_mps, kInf);
  }
}

TEST(Criteria, MatchLongDoubleReferenceOnRandomWellConditionedMatrices) {
  // Reference: long-double inverse and eigenvalues (reference_criteria). For κ ≤ 1e4 the double
  // computation loses at most κ ε ≈ 2e-12 relative in the inverse: tolerance 1e-11 relative
  // (log det: 1e-11 absolute — a sum of logs of Cholesky pivots; det: 1e-11 relative).
  std::mt19937_64 random(7);
  for (int n : {2, 4}) {
    for (int trial = 0; trial < 100; ++trial) {
      const double scale = std::pow(10.0, std::uniform_real_distribution<double>(-6, 6)(random));
      const Eigen::MatrixXd j = scale * random_spd(random, n, 4.0 * (trial % 5) / 4.0);
      const Criteria c = evaluate_criteria(j);
      const ReferenceCriteria r = reference_criteria(j);
      ASSERT_FALSE(c.singular);
      EXPECT_NEAR(c.log_det, r.log_det, 1e-11);
      EXPECT_NEAR(c.det, std::exp(r.log_det), 1e-11 * std::exp(r.log_det));
      expect_blocks_near(c, r, 1e-11);
      EXPECT_EQ(c.has_velocity, n == 4);
      EXPECT_NEAR(c.rho_max_m, r.rho, 1e-11 * r.rho);
      EXPECT_NEAR(log_determinant(j), r.log_det, 1e-11);
      const Eigen::Matrix2d bound = position_covariance_bound(j);
      const Eigen::MatrixXd expected =
          testing::to_double(testing::long_inverse(testing::to_long(j))).topLeftCorner(2, 2);
      EXPECT_TRUE(MatricesNear(bound / expected.norm(), expected / expected.norm(), 1e-11,
                               Compare::absolute));
    }
  }
}

TEST(Criteria, AccurateOnBadlyGradedInformation) {
  // The moving-target case of Sec. V.B with σ_R = 3 cm: J's diagonal spans 1e-4 … 3e10, so an
  // unscaled eigensolver or inverse would be accurate only relative to λ_max. Reference: the
  // long-double inverse of the same matrix. The unit-diagonal form has κ < 100, so the scaled
  // Cholesky and the Schur complement lose ≲ 100 ε: tolerance 1e-12 relative.
  const SensingGeometry geometry = testing::orbit_geometry(450, 300.0, 1.2);
  InformationOptions options;
  options.model = TargetModel::constant_velocity;
  const std::vector<Eigen::MatrixXd> history =
      fisher_information(geometry, SensorModel{0.03, kPi / 180}, options);
  for (int k : {1, 3, 50, 450}) {
    const Eigen::MatrixXd& j = history[static_cast<std::size_t>(k - 1)];
    const Criteria c = evaluate_criteria(j);
    const ReferenceCriteria r = reference_criteria(j);
    ASSERT_FALSE(c.singular) << "k = " << k;
    EXPECT_NEAR(c.log_det, r.log_det, 1e-12 * std::max(1.0, std::abs(r.log_det)));
    SCOPED_TRACE(k);
    expect_blocks_near(c, r, 1e-12);
    EXPECT_NEAR(c.rho_max_m, r.rho, 1e-12 * r.rho) << "k = " << k;
  }
}

TEST(Criteria, GradedDiagonalIsRegular) {
  // diag(1e-20, 1e20) is perfectly determined (each state separately); scaling to unit diagonal
  // must not call it singular. Closed form: det = 1, A = 1e20 + 1e-20, E = ρ = 1e10.
  Eigen::Matrix2d j = Eigen::Vector2d(1e-20, 1e20).asDiagonal();
  const Criteria c = evaluate_criteria(j);
  EXPECT_FALSE(c.singular);
  EXPECT_NEAR(c.log_det, 0.0, 1e-15);
  EXPECT_NEAR(c.a_position_m2, 1e20, 1e5);
  EXPECT_NEAR(c.e_position_m, 1e10, 1e-5);
  EXPECT_NEAR(c.rho_max_m, 1e10, 1e-5);
}

TEST(Criteria, ZeroAndRankDeficientMatricesAreSingularNeverNaN) {
  expect_singular(evaluate_criteria(Eigen::Matrix2d::Zero()));
  expect_singular(evaluate_criteria(Eigen::Matrix4d::Zero()));
  // One range-only measurement: u uᵀ, rank 1 (rounded entries make det ≈ ε, not 0).
  const ChannelInformation channels = channel_information(300.0, 0.7);
  expect_singular(evaluate_criteria(1e3 * channels.range()));
  expect_singular(evaluate_criteria(channels.bearing()));
  // 450 accumulated rank-one measurements from the same direction (round-off builds up).
  Eigen::Matrix2d sum = Eigen::Matrix2d::Zero();
  for (int k = 0; k < 450; ++k) sum += channel_information(300.0, 2.3).range();
  expect_singular(evaluate_criteria(sum));
  // 4-state: position measured, velocity never (no prior, no propagation).
  Eigen::Matrix4d position_only = Eigen::Matrix4d::Zero();
  position_only.topLeftCorner<2, 2>() = Eigen::Vector2d(5.0, 7.0).asDiagonal();
  expect_singular(evaluate_criteria(position_only));
  // 4-state, rank 3: velocity observed along x only.
  Eigen::Matrix4d rank_three = Eigen::Matrix4d::Identity();
  rank_three(3, 3) = 0.0;
  expect_singular(evaluate_criteria(rank_three));
  EXPECT_EQ(log_determinant(Eigen::Matrix2d::Zero()), -kInf);
  EXPECT_THROW(position_covariance_bound(position_only), InfeasibleError);
}

TEST(Criteria, SingularityThresholdIsAtRelativePerturbation1e12) {
  // R diag(1, δ) Rᵀ at 45°, scaled: the unit-diagonal pivot is 2δ/(1 + δ). Below the documented
  // threshold (pivot ≤ 1e-12) it is singular; above it is regular and its log det is accurate
  // relative to the long-double reference. The entries of J carry round-off ~ε relative to 1, so
  // log det (= log δ) is accurate to ~ε/δ: tolerance 1e-4 at δ = 1e-11, 1e-7 at δ = 1e-8.
  auto rotated = [](double delta) {
    Eigen::Matrix2d r;
    r << std::cos(kPi / 4), -std::sin(kPi / 4), std::sin(kPi / 4), std::cos(kPi / 4);
    Eigen::Matrix2d j = r * Eigen::Vector2d(1.0, delta).asDiagonal() * r.transpose();
    return Eigen::Matrix2d(0.5 * (j + j.transpose()));
  };
  expect_singular(evaluate_criteria(rotated(1e-16)));
  expect_singular(evaluate_criteria(rotated(1e-13)));
  const Criteria c11 = evaluate_criteria(rotated(1e-11));
  EXPECT_FALSE(c11.singular);
  EXPECT_NEAR(c11.log_det, std::log(1e-11), 1e-4);
  const Criteria c8 = evaluate_criteria(rotated(1e-8));
  EXPECT_FALSE(c8.singular);
  EXPECT_NEAR(c8.log_det, std::log(1e-8), 1e-7);
  EXPECT_NEAR(c8.rho_max_m, 1e4, 1e4 * 1e-7);
}

TEST(Criteria, RotationInvariance) {
  // Invariance: J → R J Rᵀ (R = diag(R_φ, R_φ)) is a change of frame; det, A, E, ρ_max do not
  // change. Rounding of the rotation: 1e-12 relative.
  std::mt19937_64 random(11);
  const Eigen::MatrixXd j = random_spd(random, 4, 3.0);
  const double phi = 0.9;
  Eigen::Matrix2d r2;
  r2 << std::cos(phi), -std::sin(phi), std::sin(phi), std::cos(phi);
  Eigen::Matrix4d r = Eigen::Matrix4d::Zero();
  r.topLeftCorner<2, 2>() = r2;
  r.bottomRightCorner<2, 2>() = r2;
  const Criteria a = evaluate_criteria(j), b = evaluate_criteria(r * j * r.transpose());
  EXPECT_NEAR(a.log_det, b.log_det, 1e-12);
  // The trace of each block is invariant under a rotation of that block, and so is its largest
  // eigenvalue.
  EXPECT_NEAR(a.a_position_m2, b.a_position_m2, 1e-12 * a.a_position_m2);
  EXPECT_NEAR(a.a_velocity_m2ps2, b.a_velocity_m2ps2, 1e-12 * a.a_velocity_m2ps2);
  EXPECT_NEAR(a.e_velocity_mps, b.e_velocity_mps, 1e-12 * a.e_velocity_mps);
  EXPECT_NEAR(a.rho_max_m, b.rho_max_m, 1e-12 * a.rho_max_m);
}

template <typename Function>
void expect_input_error(Function&& function, const std::string& value) {
  try {
    function();
    ADD_FAILURE() << "expected InputError: " << value;
  } catch (const InputError& error) {
    const std::string message = error.what();
    EXPECT_NE(message.find("information"), std::string::npos) << message;
    EXPECT_NE(message.find(value), std::string::npos) << message;
    EXPECT_NE(message.find("must"), std::string::npos) << message;
  }
}

TEST(Criteria, RejectsMatricesThatAreNotInformation) {
  expect_input_error([] { evaluate_criteria(Eigen::Matrix3d::Identity()); }, "3x3");
  expect_input_error([] { evaluate_criteria(Eigen::MatrixXd::Identity(2, 4)); }, "2x4");
  Eigen::Matrix2d nan = Eigen::Matrix2d::Identity();
  nan(0, 1) = nan(1, 0) = std::nan("");
  expect_input_error([&] { evaluate_criteria(nan); }, "non-finite");
  Eigen::Matrix2d asymmetric;
  asymmetric << 1.0, 0.5, 0.0, 1.0;
  expect_input_error([&] { evaluate_criteria(asymmetric); }, "|J - J^T|");
  Eigen::Matrix2d indefinite;
  indefinite << 1.0, 2.0, 2.0, 1.0;
  expect_input_error([&] { evaluate_criteria(indefinite); }, "pivot");
  expect_input_error([&] { log_determinant(indefinite); }, "pivot");
  expect_input_error(
      [] { evaluate_criteria(Eigen::Vector2d(1.0, -1.0).asDiagonal().toDenseMatrix()); }, "pivot");
  Eigen::Matrix2d zero_diagonal;
  zero_diagonal << 0.0, 1.0, 1.0, 1.0;
  expect_input_error([&] { evaluate_criteria(zero_diagonal); }, "pivot");
}

}  // namespace
}  // namespace standoff
