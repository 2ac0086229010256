// The information basis J_k = C_k + A_k/σ_R² + B_k/σ_θ² and the normalised η̂ (docs/design.md).
#include "standoff/information/basis.hpp"

#include <gtest/gtest.h>

#include <Eigen/LU>
#include <atomic>
#include <cmath>
#include <cstdlib>
#include <limits>
#include <new>
#include <numbers>
#include <random>
#include <string>

#include "compare.hpp"
#include "reference.hpp"
#include "standoff/analysis/sensitivity.hpp"
#include "standoff/error.hpp"
#include "standoff/information/criteria.hpp"
#include "standoff/information/history.hpp"

// Counts heap allocations to check that eta_hat allocates nothing per σ̂. Eigen (and operator
// new) allocate through malloc, so malloc itself is interposed (glibc: forward to __libc_malloc).
// Not under AddressSanitizer, which owns malloc; the test is skipped there.
namespace {
std::atomic<long> allocation_count{0};
}  // namespace

#if defined(__GLIBC__) && !defined(__SANITIZE_ADDRESS__)
#define STANDOFF_COUNTS_ALLOCATIONS 1
extern "C" void* __libc_malloc(std::size_t size);
extern "C" void* malloc(std::size_t size) noexcept {
  allocation_count.fetch_add(1, std::memory_order_relaxed);
  return __libc_malloc(size);
}
#endif

namespace standoff {
namespace {

using testing::Compare;
using testing::MatricesNear;

constexpr double kPi = std::numbers::pi;
constexpr double kDegree = kPi / 180.0;
constexpr double kStandoff = 300.0;

InformationOptions constant_velocity_options() {
  InformationOptions options;
  options.model = TargetModel::constant_velocity;
  return options;
}

Eigen::VectorXd log_spaced(double first, double last, int count) {
  Eigen::VectorXd values(count);
  for (int i = 0; i < count; ++i) {
    values(i) = std::pow(
        10.0, std::log10(first) + (std::log10(last) - std::log10(first)) * i / (count - 1));
  }
  return values;
}

TEST(InformationBasis, EqualsTheDirectRecursionForSigmaHatFromMilliToKilo) {
  // Reference: fisher_information (the direct recursion) for the same sensor. Both sum the same
  // propagated terms, grouped differently (by channel vs by epoch); on unit-diagonal matrices the
  // difference is a reassociation of K ≤ 450 PSD sums: ≲ K ε ≈ 1e-13, tolerance 1e-13.
  const SensingGeometry geometry = testing::orbit_geometry(450, kStandoff, 1.4);
  for (const InformationOptions& options : {InformationOptions{}, constant_velocity_options()}) {
    const InformationBasis basis(geometry, options);
    ASSERT_EQ(basis.epochs(), 450);
    ASSERT_EQ(basis.dimension(), state_dimension(options.model));
    for (double sigma_hat : {1e-3, 1e-2, 0.1, 1.0, 10.0, 100.0, 1e3}) {
      const SensorModel sensor = SensorModel::from_sigma_hat(sigma_hat, kStandoff, kDegree);
      const std::vector<Eigen::MatrixXd> direct = fisher_information(geometry, sensor, options);
      for (int k : {1, 2, 30, 450}) {
        const Eigen::MatrixXd& expected = direct[static_cast<std::size_t>(k - 1)];
        const Eigen::MatrixXd actual = basis.information(k, sensor);
        EXPECT_TRUE(MatricesNear(testing::unit_diagonal(actual, expected),
                                 testing::unit_diagonal(expected, expected), 1e-13,
                                 Compare::absolute))
            << "sigma_hat " << sigma_hat << " k " << k;
      }
    }
  }
}

TEST(InformationBasis, EtaHatOfTheStaticModelIsEq33) {
  // Reference: Eq. 33, η̂_k = det J_k / (k² η_D*), with det J_k of the direct recursion and η_D*
  // of Eq. 23. The 2×2 determinant of a matrix with condition ≤ 1e6 (σ̂ = 1e-3: bearing
  // information 1e6 × range information) loses ≤ 1e6 ε: tolerance 1e-9 relative.
  const SensingGeometry geometry = testing::orbit_geometry(450, kStandoff, 0.6);
  const InformationBasis basis(geometry, {});
  const Eigen::VectorXd sigma_hat = log_spaced(1e-3, 1e3, 13);
  for (int k : {1, 5, 100, 450}) {
    const Eigen::VectorXd eta = basis.eta_hat(k, sigma_hat, kStandoff, kDegree);
    for (Eigen::Index i = 0; i < sigma_hat.size(); ++i) {
      const SensorModel sensor = SensorModel::from_sigma_hat(sigma_hat(i), kStandoff, kDegree);
      const Eigen::MatrixXd j = fisher_information(geometry, sensor, {})[k - 1];
      const double expected = j.determinant() / (k * k * eta_d_star(kStandoff, sensor));
      EXPECT_NEAR(eta(i), expected, 1e-9 * expected) << "sigma_hat " << sigma_hat(i) << " k " << k;
    }
  }
}

TEST(InformationBasis, EtaHatOfTheMovingTargetIsTheIdealRatio) {
  // Reference: exp(log det J_k − log det J_k^ideal) from fisher_information and
  // ideal_fisher_information (the direct recursions; the normalisation of docs/design.md) and the
  // criteria's log det. The two log dets are accurate to ~1e-13 absolute (unit-diagonal κ < 100):
  // tolerance 1e-11 relative on η̂.
  const SensingGeometry geometry = testing::orbit_geometry(450, kStandoff, 0.3);
  const InformationOptions options = constant_velocity_options();
  const InformationBasis basis(geometry, options);
  const Eigen::VectorXd sigma_hat = log_spaced(1e-3, 1e3, 7);
  for (double bearing_sigma : {0.1 * kDegree, kDegree, 10.0 * kDegree}) {
    for (int k : {1, 2, 100, 450}) {
      const Eigen::VectorXd eta = basis.eta_hat(k, sigma_hat, kStandoff, bearing_sigma);
      for (Eigen::Index i = 0; i < sigma_hat.size(); ++i) {
        const SensorModel sensor =
            SensorModel::from_sigma_hat(sigma_hat(i), kStandoff, bearing_sigma);
        const double log_det =
            log_determinant(fisher_information(geometry, sensor, options)[k - 1]);
        const double log_ideal =
            log_determinant(ideal_fisher_information(k, kStandoff, sensor, options)[k - 1]);
        const double expected = std::exp(log_det - log_ideal);
        EXPECT_NEAR(eta(i), expected, 1e-11 * expected)
            << "sigma_hat " << sigma_hat(i) << " k " << k << " sigma_theta " << bearing_sigma;
      }
    }
  }
}

TEST(InformationBasis, EtaHatAgreesWithTheInformationHistory) {
  // Cross-check with the lead's information_history (a third path: the same recursion and
  // evaluate_criteria). Same tolerance argument as above: 1e-11 relative.
  const SensingGeometry geometry = testing::orbit_geometry(120, kStandoff, 1.0);
  const InformationOptions options = constant_velocity_options();
  const InformationBasis basis(geometry, options);
  const SensorModel sensor = SensorModel::from_sigma_hat(0.1, kStandoff, kDegree);
  const InformationHistory history = information_history(geometry, sensor, options, kStandoff);
  for (int k = 1; k <= 120; ++k) {
    const double eta = basis.eta_hat(k, Eigen::VectorXd::Constant(1, 0.1), kStandoff, kDegree)(0);
    EXPECT_NEAR(eta, history.eta_hat(k - 1), 1e-11 * history.eta_hat(k - 1)) << "k " << k;
  }
}

TEST(InformationBasis, IdealConfigurationHasEtaHatOne) {
  // Paper (Sec. V, μ_ideal): a team that holds [r_min, r_min, π/2] collects exactly the ideal
  // information, η̂_k = 1 for every k and σ̂; and for σ̂ = 1 any phase at r_min gives η̂ = 1
  // (Sec. V.B: the measurement information is circular). Round-off of 2 log dets: 1e-12.
  const int epochs = 200;
  for (double gamma : {kPi / 2, 0.4}) {
    SensingGeometry geometry;
    geometry.range_m = Eigen::MatrixXd::Constant(epochs, 2, kStandoff);
    geometry.bearing_rad.resize(epochs, 2);
    for (int j = 0; j < epochs; ++j) {
      geometry.bearing_rad(j, 0) = 0.05 * (j + 1);
      geometry.bearing_rad(j, 1) = geometry.bearing_rad(j, 0) + gamma;
    }
    for (const InformationOptions& options : {InformationOptions{}, constant_velocity_options()}) {
      const InformationBasis basis(geometry, options);
      const Eigen::VectorXd sigma_hat =
          gamma == kPi / 2 ? log_spaced(1e-3, 1e3, 9) : Eigen::VectorXd::Constant(1, 1.0);
      for (int k : {1, 10, 200}) {
        const Eigen::VectorXd eta = basis.eta_hat(k, sigma_hat, kStandoff, kDegree);
        for (Eigen::Index i = 0; i < eta.size(); ++i) {
          EXPECT_NEAR(eta(i), 1.0, 1e-12) << "gamma " << gamma << " k " << k;
        }
      }
    }
  }
}

TEST(InformationBasis, SingularInformationGivesZeroNotNaN) {
  // One aircraft, one epoch, bearings only (σ̂ = 0): J = b v vᵀ/r² has rank 1, so η̂ = 0; with
  // range as well (σ̂ > 0) it is regular and positive. Static model, no prior.
  SensingGeometry geometry;
  geometry.range_m = Eigen::MatrixXd::Constant(1, 1, kStandoff);
  geometry.bearing_rad = Eigen::MatrixXd::Constant(1, 1, 0.3);
  const InformationBasis basis(geometry, {});
  const Eigen::VectorXd eta =
      basis.eta_hat(1, Eigen::Vector3d(0.0, 1.0, 1e300), kStandoff, kDegree);
  EXPECT_EQ(eta(0), 0.0);
  // Closed form for one aircraft at r_min: det = a b/r², and the ideal single aircraft collects
  // (w/2) I (team_size_test.cpp), det (w/2)² = ((a + b/r²)/2)² ⇒ η̂ = 4σ̂²/(1 + σ̂²)² = 1 at σ̂ = 1.
  EXPECT_NEAR(eta(1), 1.0, 1e-15);
  // σ̂ → ∞: range only, rank 1 again ⇒ 0 (and no overflow from σ̂² = inf).
  EXPECT_EQ(eta(2), 0.0);
  EXPECT_FALSE(eta.hasNaN());
}

TEST(InformationBasis, LargeSigmaHatApproachesTheRangeOnlyLimit) {
  // Reference: for σ̂ → ∞ (static, no prior) J/w → A and J^ideal/w → D, so η̂ → det A / det D.
  // At σ̂ = 1e6 the bearing term is 1e-12 of the range term: tolerance 1e-10 relative.
  const SensingGeometry geometry = testing::orbit_geometry(50, kStandoff, 1.0);
  const InformationBasis basis(geometry, {});
  const double limit = basis.range_part(50).determinant() / basis.ideal_part(50).determinant();
  const double eta = basis.eta_hat(50, Eigen::VectorXd::Constant(1, 1e6), kStandoff, kDegree)(0);
  EXPECT_NEAR(eta, limit, 1e-10 * limit);
  EXPECT_TRUE(MatricesNear(basis.ideal_part(50), 50.0 * Eigen::Matrix2d::Identity(), 0.0,
                           Compare::absolute));
}

// Keeps a value alive so the compiler cannot drop the allocation that produced it.
void keep_alive(const Eigen::MatrixXd& matrix) {
  static volatile double sink = 0.0;
  sink = sink + matrix(0, 0);
}

TEST(InformationBasis, EtaHatAllocatesOnlyItsResult) {
  // The hot path of fig11 (1001 σ̂ per trajectory): fixed-size factorisations only, so one call
  // allocates exactly once (the returned vector), whatever the number of σ̂.
#ifndef STANDOFF_COUNTS_ALLOCATIONS
  GTEST_SKIP() << "allocation counting needs glibc without AddressSanitizer";
#endif
  // The counter sees Eigen's heap allocations (so this test can fail).
  const long probe_before = allocation_count.load();
  {
    Eigen::MatrixXd probe = Eigen::MatrixXd::Random(8, 8);
    keep_alive(probe);
  }
  ASSERT_GE(allocation_count.load() - probe_before, 1);
  for (const InformationOptions& options : {InformationOptions{}, constant_velocity_options()}) {
    const InformationBasis basis(testing::orbit_geometry(450, kStandoff, 1.0), options);
    const Eigen::VectorXd sigma_hat = log_spaced(1e-2, 1e3, 1001);
    const long before = allocation_count.load();
    const Eigen::VectorXd eta = basis.eta_hat(450, sigma_hat, kStandoff, kDegree);
    const long allocations = allocation_count.load() - before;
    EXPECT_EQ(allocations, 1) << "model dimension " << basis.dimension();
    EXPECT_EQ(eta.size(), 1001);
  }
}

TEST(InformationBasis, RejectsProcessNoiseAndBadArguments) {
  const SensingGeometry geometry = testing::orbit_geometry(5, kStandoff, 1.0);
  InformationOptions noisy;
  noisy.process_noise = Eigen::Matrix2d::Identity();
  EXPECT_THROW(InformationBasis(geometry, noisy), InputError);
  InformationOptions zero_noise;
  zero_noise.process_noise = Eigen::Matrix2d::Zero();
  EXPECT_NO_THROW(InformationBasis(geometry, zero_noise));
  const InformationBasis basis(geometry, {});
  const Eigen::VectorXd one = Eigen::VectorXd::Constant(1, 1.0);
  EXPECT_THROW(basis.eta_hat(0, one, kStandoff, kDegree), InputError);
  EXPECT_THROW(basis.eta_hat(6, one, kStandoff, kDegree), InputError);
  EXPECT_THROW(basis.prior_part(6), InputError);
  EXPECT_THROW(basis.eta_hat(1, Eigen::VectorXd::Constant(1, -1.0), kStandoff, kDegree),
               InputError);
  EXPECT_THROW(basis.eta_hat(1, Eigen::VectorXd::Constant(1, std::nan("")), kStandoff, kDegree),
               InputError);
  EXPECT_THROW(basis.eta_hat(1, one, -1.0, kDegree), InputError);
  EXPECT_THROW(basis.eta_hat(1, one, kStandoff, 0.0), InputError);
  try {
    basis.eta_hat(1, Eigen::Vector2d(1.0, -3.0), kStandoff, kDegree);
    ADD_FAILURE();
  } catch (const InputError& error) {
    EXPECT_NE(std::string(error.what()).find("sigma_hat[1] = -3"), std::string::npos)
        << error.what();
  }
}

}  // namespace
}  // namespace standoff
