// The step-wise InformationFilter: the same numbers as the batch recursion, and a process-noise
// step that stays positive semidefinite at condition numbers up to 1e12 (reference: the
// covariance form (Ĵ⁻¹ + Q)⁻¹ with explicit long-double inverses).
#include "standoff/information/filter.hpp"

#include <gtest/gtest.h>

#include <Eigen/QR>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <random>

#include "compare.hpp"
#include "reference.hpp"

namespace standoff {
namespace {

using testing::Compare;
using testing::LongMatrix;
using testing::MatricesNear;

TEST(InformationFilter, StepwiseEqualsTheBatchRecursion) {
  // The filter and fisher_information run the same kernels: identical to the last bit.
  const SensingGeometry geometry = testing::orbit_geometry(200, 300.0, 1.1);
  InformationOptions options;
  options.model = TargetModel::constant_velocity;
  const SensorModel sensor(5.0, 0.01);
  const std::vector<Eigen::MatrixXd> batch = fisher_information(geometry, sensor, options);
  InformationFilter filter(options);
  std::vector<SensingPose> poses(static_cast<std::size_t>(geometry.aircraft()));
  for (int row = 0; row < geometry.epochs(); ++row) {
    for (int i = 0; i < geometry.aircraft(); ++i) poses[i] = geometry.pose(row, i);
    filter.step(sensor, poses);
    ASSERT_EQ(filter.information(), batch[static_cast<std::size_t>(row)]) << "epoch " << row + 1;
  }
  EXPECT_EQ(filter.epoch(), geometry.epochs());
}

Eigen::Matrix4d random_spd(std::mt19937_64& random, double log10_condition) {
  std::normal_distribution<double> normal;
  Eigen::Matrix4d g;
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j) g(i, j) = normal(random);
  const Eigen::HouseholderQR<Eigen::Matrix4d> qr(g);
  const Eigen::Matrix4d q = qr.householderQ();
  Eigen::Vector4d eigenvalues;
  for (int i = 0; i < 4; ++i) eigenvalues(i) = std::pow(10.0, log10_condition * i / 3.0);
  const Eigen::Matrix4d spd = q * eigenvalues.asDiagonal() * q.transpose();
  return 0.5 * (spd + spd.transpose());
}

TEST(InformationFilter, ProcessNoiseStepIsPositiveSemidefiniteUpToCondition1e12) {
  // Ĵ = Φ⁻ᵀ J Φ⁻¹ with J random SPD of condition 10^0 … 10^12, Q random PSD of rank 2 (DWNA
  // shape) and of full rank. Checks: (1) the result is exactly symmetric and has no negative
  // eigenvalue below −1e-15·λ_max (round-off of the eigensolver itself; a subtraction form such
  // as Woodbury can go negative by ~κ ε λ_max); (2) it equals the long-double covariance form
  // (Φ J⁻¹ Φᵀ + Q)⁻¹. Factoring Ĵ (condition κ) loses up to κ ε in its weakest direction, which
  // carries into the result: compared in the unit-diagonal scaling with tolerance
  // 1e-13 + 10 κ ε (ε = 1.1e-16; at κ = 1e12 that is 1.1e-3, and the measured worst is 5.5e-6).
  std::mt19937_64 random(5);
  double worst = 0.0;
  for (double log10_condition : {0.0, 3.0, 6.0, 9.0, 12.0}) {
    for (int trial = 0; trial < 20; ++trial) {
      const double scale = std::pow(10.0, std::uniform_real_distribution<double>(-4, 4)(random));
      const Eigen::Matrix4d j = scale * random_spd(random, log10_condition);
      InformationOptions options;
      options.model = TargetModel::constant_velocity;
      options.step_s = 0.5;
      Eigen::Matrix<double, 4, 2> gamma = Eigen::Matrix<double, 4, 2>::Zero();
      gamma.topRows<2>() = 0.125 * Eigen::Matrix2d::Identity();
      gamma.bottomRows<2>() = 0.5 * Eigen::Matrix2d::Identity();
      const double sigma = std::pow(10.0, std::uniform_real_distribution<double>(-3, 1)(random));
      Eigen::Matrix4d q = sigma * sigma * gamma * gamma.transpose();
      if (trial % 2 == 1) q += 1e-3 * sigma * sigma * Eigen::Matrix4d::Identity();
      options.process_noise = Eigen::MatrixXd(q);
      InformationFilter filter(options);
      filter.set_information(j);
      const Eigen::MatrixXd start = filter.information();
      filter.predict();
      const Eigen::MatrixXd result = filter.information();
      EXPECT_EQ(result, result.transpose());
      const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> spectrum(result);
      EXPECT_GE(spectrum.eigenvalues()(0), -1e-15 * spectrum.eigenvalues()(3))
          << "condition 1e" << log10_condition;
      // Long-double covariance form from the filter's own J_0 (what it started from).
      LongMatrix phi = LongMatrix::Identity(4, 4);
      phi(0, 2) = phi(1, 3) = 0.5L;
      const LongMatrix covariance =
          phi * testing::long_inverse(testing::to_long(start)) * phi.transpose() +
          testing::to_long(q);
      const Eigen::MatrixXd expected = testing::to_double(testing::long_inverse(covariance));
      const Eigen::MatrixXd a = testing::unit_diagonal(result, expected);
      const Eigen::MatrixXd b = testing::unit_diagonal(expected, expected);
      worst = std::max(worst, (a - b).cwiseAbs().maxCoeff());
      const double tolerance = 1e-13 + 10.0 * std::pow(10.0, log10_condition) * 1.1e-16;
      EXPECT_TRUE(MatricesNear(a, b, tolerance, Compare::absolute))
          << "condition 1e" << log10_condition;
      if (trial == 19) {
        std::fprintf(stderr, "condition 1e%g: worst unit-diagonal error so far %.3g\n",
                     log10_condition, worst);
      }
    }
  }
  RecordProperty("worst_unit_diagonal_error", std::to_string(worst));
}

TEST(InformationFilter, StaticModelWithoutPriorAndNoiseStaysZeroUntilMeasured) {
  // J_0 = 0 is singular: the PSD process-noise step must give 0, not NaN.
  InformationOptions options;
  options.process_noise = Eigen::MatrixXd(Eigen::Matrix2d::Identity());
  InformationFilter filter(options);
  filter.predict();
  EXPECT_TRUE(filter.information().isZero(0.0));
  EXPECT_TRUE(filter.criteria().singular);
}

}  // namespace
}  // namespace standoff
