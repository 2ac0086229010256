// The hybrid bound with nuisance parameters (information/nuisance.hpp) against independent
// references: a long-double batch information of the augmented parameter written from the
// measurement equations in this file (no code of src/), a second derivation of the Gauss–Markov
// error (one parameter per epoch with the AR(1) prior), invariances, and the theory's limit of
// an unobservable team translation.
#include "standoff/information/nuisance.hpp"

#include <fmt/format.h>
#include <gtest/gtest.h>

#include <Eigen/Cholesky>
#include <Eigen/Geometry>
#include <Eigen/Eigenvalues>
#include <Eigen/LU>
#include <cmath>
#include <numbers>
#include <random>
#include <string>
#include <vector>

#include "standoff/error.hpp"
#include "standoff/information/filter.hpp"

namespace standoff {
namespace {

using LongMatrix = Eigen::Matrix<long double, Eigen::Dynamic, Eigen::Dynamic>;
using LongVector = Eigen::Matrix<long double, Eigen::Dynamic, 1>;
constexpr double kDeg = std::numbers::pi / 180.0;

// Aircraft on circles about a target moving at constant velocity (the target at the origin at
// k = 0), each at its own altitude: truth positions per epoch.
struct Scene {
  int aircraft = 2;
  int epochs = 60;
  double step_s = 1.0;
  Eigen::Vector2d target_velocity{6.0, -2.0};
  std::vector<double> radius{400.0, 520.0, 610.0};
  std::vector<double> phase{0.3, 2.1, 4.0};
  std::vector<double> rate{0.04, 0.035, -0.03};  // rad/s
  std::vector<double> altitude{600.0, 450.0, 700.0};
  double rotation = 0.0;  // the whole scene rotated about the origin

  Eigen::Vector2d rotate(const Eigen::Vector2d& v) const {
    return Eigen::Rotation2Dd(rotation) * v;
  }
  Eigen::Vector2d target(int k) const { return rotate(k * step_s * target_velocity); }
  Eigen::Vector2d aircraft_position(int k, int i) const {
    const double angle = phase[static_cast<std::size_t>(i)] + rate[static_cast<std::size_t>(i)] *
                                                                  k * step_s;
    return rotate(k * step_s * target_velocity) +
           rotate(radius[static_cast<std::size_t>(i)] *
                  Eigen::Vector2d(std::cos(angle), std::sin(angle)));
  }
  std::vector<SensingPose> poses(int k) const {
    std::vector<SensingPose> out;
    for (int i = 0; i < aircraft; ++i) {
      const Eigen::Vector2d d = aircraft_position(k, i) - target(k);
      SensingPose pose;
      pose.range_m = d.norm();
      pose.bearing_rad = std::atan2(d.y(), d.x());
      pose.height_m = altitude[static_cast<std::size_t>(i)];
      out.push_back(pose);
    }
    return out;
  }
};

struct Sigmas {
  double range = 15.0, bearing = 0.5 * kDeg, elevation = 0.5 * kDeg;
  double range_bias = 0.0, bearing_bias = 0.0, elevation_bias = 0.0;
  double horizontal = 0.0, vertical = 0.0;
};

SensorModel sensor_of(const Sigmas& s) { return SensorModel(s.range, s.bearing, s.elevation); }

NuisanceModel nuisance_of(const Sigmas& s, int aircraft, double correlation_time_s = INFINITY) {
  NuisanceModel nuisance;
  nuisance.bias_sigma[0] = s.range_bias;
  nuisance.bias_sigma[1] = s.bearing_bias;
  nuisance.bias_sigma[2] = s.elevation_bias;
  if (s.horizontal > 0.0 || s.vertical > 0.0) {
    nuisance.navigation.assign(static_cast<std::size_t>(aircraft),
                               NavigationError{s.horizontal, s.vertical, correlation_time_s});
  }
  return nuisance;
}

InformationOptions options_of(TargetModel model, double step_s) {
  InformationOptions options;
  options.model = model;
  options.step_s = step_s;
  if (model == TargetModel::constant_velocity) {
    options.prior_covariance = default_prior_covariance(1000.0, 100.0);
  }
  return options;
}

// Rows of ∂[s, θ, ε]/∂[p_t (2), Δh] at one geometry, in long double, from the definitions
// s = √(ρ² + Δh²), θ = atan2(d_y, d_x), ε = atan2(Δh, ρ) with d = p_a − p_t.
struct LongRows {
  long double target[3][2];
  long double height[3];
};
LongRows long_rows(const Eigen::Vector2d& aircraft, const Eigen::Vector2d& target, double dh) {
  const long double dx = static_cast<long double>(aircraft.x()) - target.x();
  const long double dy = static_cast<long double>(aircraft.y()) - target.y();
  const long double h = dh;
  const long double rho2 = dx * dx + dy * dy, rho = std::sqrt(rho2);
  const long double s2 = rho2 + h * h, s = std::sqrt(s2);
  LongRows rows;
  rows.target[0][0] = -dx / s;  // ∂s/∂p_t
  rows.target[0][1] = -dy / s;
  rows.height[0] = h / s;
  rows.target[1][0] = dy / rho2;  // ∂θ/∂p_t
  rows.target[1][1] = -dx / rho2;
  rows.height[1] = 0.0L;
  rows.target[2][0] = h * dx / (rho * s2);  // ∂ε/∂p_t = (Δh/s²) u
  rows.target[2][1] = h * dy / (rho * s2);
  rows.height[2] = rho / s2;
  return rows;
}

// The batch information of ξ = [x_0 (the target at k = 0), biases, navigation errors] with
// constant nuisance parameters, no process noise: J = J_0 + Σ_k Σ_i G_kᵀ R⁻¹ G_k, G's target
// columns H_k Φ^k. Returns the covariance bound of the target state at the last epoch,
// Φ^K (J⁻¹)_xx Φ^Kᵀ. The parameter order is this function's own.
LongMatrix long_batch_target_covariance(const Scene& scene, const Sigmas& s, TargetModel model) {
  const int t = model == TargetModel::static_position ? 2 : 4;
  const long double sig[3] = {s.range, s.bearing, s.elevation};
  const long double bias[3] = {s.range_bias, s.bearing_bias, s.elevation_bias};
  const bool nav = s.horizontal > 0.0 || s.vertical > 0.0;
  // Per aircraft: 3 biases (present or not), 3 navigation axes (present or not).
  std::vector<int> bias_at(3 * static_cast<std::size_t>(scene.aircraft), -1),
      nav_at(3 * static_cast<std::size_t>(scene.aircraft), -1);
  std::vector<long double> prior_sigma;
  int n = t;
  for (int i = 0; i < scene.aircraft; ++i) {
    for (int c = 0; c < 3; ++c) {
      if (bias[c] > 0) {
        bias_at[static_cast<std::size_t>(3 * i + c)] = n++;
        prior_sigma.push_back(bias[c]);
      }
    }
    for (int a = 0; a < 3 && nav; ++a) {
      const long double sigma = a < 2 ? s.horizontal : s.vertical;
      if (sigma > 0) {
        nav_at[static_cast<std::size_t>(3 * i + a)] = n++;
        prior_sigma.push_back(sigma);
      }
    }
  }
  LongMatrix j = LongMatrix::Zero(n, n);
  if (t == 4) {
    j(0, 0) = j(1, 1) = 1.0L / (1000.0L * 1000.0L);
    j(2, 2) = j(3, 3) = 1.0L / (100.0L * 100.0L);
  }
  for (int p = t; p < n; ++p) {
    j(p, p) = 1.0L / (prior_sigma[static_cast<std::size_t>(p - t)] *
                      prior_sigma[static_cast<std::size_t>(p - t)]);
  }
  for (int k = 1; k <= scene.epochs; ++k) {
    for (int i = 0; i < scene.aircraft; ++i) {
      const LongRows rows = long_rows(scene.aircraft_position(k, i), scene.target(k),
                                      scene.altitude[static_cast<std::size_t>(i)]);
      for (int c = 0; c < 3; ++c) {
        LongVector g = LongVector::Zero(n);
        g(0) = rows.target[c][0];
        g(1) = rows.target[c][1];
        if (t == 4) {  // x_k = x_0 + k T v: ∂/∂v = k T ∂/∂p
          g(2) = k * static_cast<long double>(scene.step_s) * rows.target[c][0];
          g(3) = k * static_cast<long double>(scene.step_s) * rows.target[c][1];
        }
        const int b = bias_at[static_cast<std::size_t>(3 * i + c)];
        if (b >= 0) g(b) = 1.0L;
        for (int a = 0; a < 3; ++a) {
          const int at = nav_at[static_cast<std::size_t>(3 * i + a)];
          if (at >= 0) g(at) = a < 2 ? rows.target[c][a] : -rows.height[c];
        }
        j += g * g.transpose() / (sig[c] * sig[c]);
      }
    }
  }
  const LongMatrix covariance = j.inverse().topLeftCorner(t, t);
  LongMatrix phi = LongMatrix::Identity(t, t);
  if (t == 4) phi(0, 2) = phi(1, 3) = scene.epochs * static_cast<long double>(scene.step_s);
  return phi * covariance * phi.transpose();
}

Eigen::MatrixXd run_hybrid(const Scene& scene, const Sigmas& s, TargetModel model,
                           double correlation_time_s = INFINITY) {
  HybridInformationFilter filter(options_of(model, scene.step_s), sensor_of(s),
                                 nuisance_of(s, scene.aircraft, correlation_time_s),
                                 scene.aircraft);
  for (int k = 1; k <= scene.epochs; ++k) filter.step(sensor_of(s), scene.poses(k));
  return filter.target_information();
}

double relative_difference(const Eigen::MatrixXd& a, const LongMatrix& b) {
  return static_cast<double>((a.cast<long double>() - b).norm() / b.norm());
}

TEST(HybridBound, EqualsTheLongDoubleBatchWithBiasesAndNavigationErrors) {
  // Tolerance 1e-10 relative on the whole target covariance: the recursion's round-off is
  // ~K·ε·cond, with cond(J_aug) ≈ 1e4 here, K = 60: ~1e-10 at worst; the reference carries 11
  // more bits.
  const std::vector<Sigmas> cases = {
      {15.0, 0.5 * kDeg, 0.5 * kDeg, 2.0, 0.5 * kDeg, 0.5 * kDeg, 3.0, 5.0},  // everything
      {15.0, 0.5 * kDeg, 0.5 * kDeg, 0.0, 0.0, 0.0, 3.0, 5.0},                // navigation only
      {15.0, 0.5 * kDeg, 0.5 * kDeg, 0.0, 1.0 * kDeg, 0.0, 0.0, 0.0},         // one bias
      {INFINITY, 0.5 * kDeg, 0.5 * kDeg, 0.0, 1.0 * kDeg, 1.0 * kDeg, 5.0, 10.0},  // camera
      {15.0, 0.5 * kDeg, INFINITY, 4.0, 0.0, 0.0, 3.0, 0.0},  // no elevation, horizontal only
  };
  for (const TargetModel model : {TargetModel::static_position, TargetModel::constant_velocity}) {
    for (int aircraft : {1, 2, 3}) {
      for (std::size_t c = 0; c < cases.size(); ++c) {
        Scene scene;
        scene.aircraft = aircraft;
        SCOPED_TRACE(fmt::format("model {} aircraft {} case {}", static_cast<int>(model),
                                 aircraft, c));
        const Eigen::MatrixXd information = run_hybrid(scene, cases[c], model);
        const LongMatrix reference = long_batch_target_covariance(scene, cases[c], model);
        EXPECT_LT(relative_difference(information.inverse(), reference), 1e-10);
      }
    }
  }
}

TEST(HybridBound, WithoutNuisanceParametersIsTheNoiseOnlyBound) {
  // Same recursion, different code (InformationFilter's fixed-size kernels vs the hybrid's
  // dynamic ones): equal to 1e-12 relative. The layout holds only the target.
  Scene scene;
  const Sigmas s;
  for (const TargetModel model : {TargetModel::static_position, TargetModel::constant_velocity}) {
    HybridInformationFilter hybrid(options_of(model, 1.0), sensor_of(s), NuisanceModel{}, 2);
    InformationFilter filter(options_of(model, 1.0));
    for (int k = 1; k <= scene.epochs; ++k) {
      hybrid.step(sensor_of(s), scene.poses(k));
      filter.step(sensor_of(s), scene.poses(k));
    }
    EXPECT_EQ(hybrid.dimension(), state_dimension(model));
    EXPECT_LT((hybrid.target_information() - filter.information()).norm(),
              1e-12 * filter.information().norm());
  }
}

TEST(HybridBound, NuisanceParametersOnlyEverWidenTheBound) {
  // Adding parameters to estimate cannot shrink the target's bound: J_eff(with) ≤ J_eff(without)
  // in the Loewner order (smallest eigenvalue of the difference ≥ −1e-12 of the scale), and a
  // navigation error of 3 m widens ρ_max measurably (> 1 %).
  Scene scene;
  Sigmas noise_only;
  Sigmas with = noise_only;
  with.horizontal = 3.0;
  with.vertical = 5.0;
  with.bearing_bias = 0.5 * kDeg;
  const Eigen::MatrixXd a = run_hybrid(scene, noise_only, TargetModel::constant_velocity);
  const Eigen::MatrixXd b = run_hybrid(scene, with, TargetModel::constant_velocity);
  const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> difference(a - b);
  EXPECT_GE(difference.eigenvalues().minCoeff(), -1e-12 * a.norm());
  EXPECT_GT(evaluate_criteria(b).rho_max_m, 1.01 * evaluate_criteria(a).rho_max_m);
}

TEST(HybridBound, GaussMarkovNavigationMatchesAPerEpochBatch) {
  // Second derivation: one navigation parameter per epoch and axis, jointly Gaussian with the
  // stationary AR(1) covariance σ² a^|j−k| (a = exp(−T/τ)), static target without prior; batch
  // information inverted in long double. The recursion marginalises the past errors step by
  // step; the batch never does. Tolerance 1e-9 relative (cond of the batch ≈ 1e6).
  Scene scene;
  scene.epochs = 25;
  scene.aircraft = 2;
  Sigmas s;
  s.horizontal = 4.0;
  s.vertical = 6.0;
  const double tau = 8.0;
  const Eigen::MatrixXd hybrid = run_hybrid(scene, s, TargetModel::static_position, tau);
  const int k_count = scene.epochs;
  const int n = 2 + scene.aircraft * 3 * k_count;
  const auto nav_index = [&](int i, int axis, int k) { return 2 + (i * 3 + axis) * k_count + (k - 1); };
  LongMatrix prior = LongMatrix::Zero(n, n);
  const long double a = std::exp(-static_cast<long double>(scene.step_s) / tau);
  for (int i = 0; i < scene.aircraft; ++i) {
    for (int axis = 0; axis < 3; ++axis) {
      const long double sigma = axis < 2 ? s.horizontal : s.vertical;
      for (int j = 1; j <= k_count; ++j) {
        for (int k = 1; k <= k_count; ++k) {
          prior(nav_index(i, axis, j), nav_index(i, axis, k)) =
              sigma * sigma * std::pow(a, static_cast<long double>(std::abs(j - k)));
        }
      }
    }
  }
  // Information = inverse of the nuisance prior covariance (target: none).
  LongMatrix j = LongMatrix::Zero(n, n);
  j.bottomRightCorner(n - 2, n - 2) = prior.bottomRightCorner(n - 2, n - 2).inverse();
  const long double sig[3] = {s.range, s.bearing, s.elevation};
  for (int k = 1; k <= k_count; ++k) {
    for (int i = 0; i < scene.aircraft; ++i) {
      const LongRows rows = long_rows(scene.aircraft_position(k, i), scene.target(k),
                                      scene.altitude[static_cast<std::size_t>(i)]);
      for (int c = 0; c < 3; ++c) {
        LongVector g = LongVector::Zero(n);
        g(0) = rows.target[c][0];
        g(1) = rows.target[c][1];
        g(nav_index(i, 0, k)) = rows.target[c][0];
        g(nav_index(i, 1, k)) = rows.target[c][1];
        g(nav_index(i, 2, k)) = -rows.height[c];
        j += g * g.transpose() / (sig[c] * sig[c]);
      }
    }
  }
  // The static model's state is the position, the same at every epoch.
  const LongMatrix reference = j.inverse().topLeftCorner(2, 2);
  EXPECT_LT(relative_difference(hybrid.inverse(), reference), 1e-9);
  // And a correlation time → ∞ is the constant error (checked against the batch above): the
  // Gauss–Markov bound lies between the constant error's and the noise-only one.
  const double constant = evaluate_criteria(run_hybrid(scene, s, TargetModel::static_position))
                              .rho_max_m;
  const double noise_only =
      evaluate_criteria(run_hybrid(scene, Sigmas{}, TargetModel::static_position)).rho_max_m;
  const double markov = evaluate_criteria(hybrid).rho_max_m;
  EXPECT_LT(markov, constant);
  EXPECT_GT(markov, noise_only);
}

TEST(HybridBound, TargetProcessNoiseWithGaussMarkovMatchesTheExplicitInverseRecursion) {
  // The Woodbury prediction against the definition J ← (F J⁻¹ Fᵀ + Q)⁻¹ + M in long double with
  // explicit inverses (J invertible from the first epoch: the constant-velocity prior and the
  // nuisance prior), F and Q written here. Tolerance 1e-9 relative.
  Scene scene;
  scene.epochs = 40;
  Sigmas s;
  s.horizontal = 3.0;
  s.vertical = 5.0;
  s.bearing_bias = 0.3 * kDeg;
  const double tau = 20.0, acceleration = 0.2;
  InformationOptions options = options_of(TargetModel::constant_velocity, 1.0);
  Eigen::Matrix<double, 4, 2> gamma = Eigen::Matrix<double, 4, 2>::Zero();
  gamma.topRows<2>() = 0.5 * Eigen::Matrix2d::Identity();
  gamma.bottomRows<2>() = Eigen::Matrix2d::Identity();
  options.process_noise = Eigen::MatrixXd(acceleration * acceleration * gamma * gamma.transpose());
  const NuisanceModel nuisance = nuisance_of(s, scene.aircraft, tau);
  HybridInformationFilter filter(options, sensor_of(s), nuisance, scene.aircraft);
  const int n = filter.dimension();
  ASSERT_EQ(n, 4 + 2 * (1 + 3));  // bearing bias + 3 navigation axes per aircraft
  LongMatrix f = LongMatrix::Identity(n, n), q = LongMatrix::Zero(n, n);
  f(0, 2) = f(1, 3) = 1.0L;
  q.topLeftCorner(4, 4) = options.process_noise->cast<long double>();
  const long double a = std::exp(-1.0L / tau);
  for (int p = 4; p < n; ++p) {
    if (filter.parameter_names()[static_cast<std::size_t>(p)].find("navigation") ==
        std::string::npos) {
      continue;
    }
    const long double sigma = filter.parameter_names()[static_cast<std::size_t>(p)].find(
                                  "up") != std::string::npos
                                  ? s.vertical
                                  : s.horizontal;
    f(p, p) = a;
    q(p, p) = sigma * sigma * (1.0L - a * a);
  }
  LongMatrix j = filter.information().cast<long double>();
  for (int k = 1; k <= scene.epochs; ++k) {
    const std::vector<SensingPose> poses = scene.poses(k);
    // M_k from the filter's own update applied to a zero matrix is not independent; instead the
    // measurement information is the difference of one update, taken from a fresh filter whose
    // J is then set back: the update is checked by the batch test above.
    HybridInformationFilter probe(options, sensor_of(s), nuisance, scene.aircraft);
    const Eigen::MatrixXd before = probe.information();
    probe.update(sensor_of(s), poses);
    const LongMatrix m = (probe.information() - before).cast<long double>();
    j = (f * j.inverse() * f.transpose() + q).inverse() + m;
    filter.step(sensor_of(s), poses);
  }
  EXPECT_LT(static_cast<double>((filter.information().cast<long double>() - j).norm() / j.norm()),
            1e-9);
}

TEST(HybridBound, RotatingTheSceneOrSwappingAircraftChangesNoCriterion) {
  // Rotation: every bearing shifts by α; the horizontal navigation prior is isotropic, the
  // target prior too, so ρ_max, A and det are unchanged (1e-9 relative: the recursion's
  // round-off differs between the two orders of operations).
  Sigmas s;
  s.range_bias = 2.0;
  s.bearing_bias = 0.5 * kDeg;
  s.horizontal = 3.0;
  s.vertical = 5.0;
  Scene scene;
  const Criteria base = evaluate_criteria(run_hybrid(scene, s, TargetModel::constant_velocity));
  scene.rotation = 1.1;
  const Criteria rotated =
      evaluate_criteria(run_hybrid(scene, s, TargetModel::constant_velocity));
  EXPECT_NEAR(rotated.rho_max_m, base.rho_max_m, 1e-9 * base.rho_max_m);
  EXPECT_NEAR(rotated.a_position_m2, base.a_position_m2, 1e-9 * base.a_position_m2);
  EXPECT_NEAR(rotated.log_det, base.log_det, 1e-9 * std::abs(base.log_det));
  // Swap: aircraft 0 and 1 exchange orbits and altitudes; each keeps its own navigation error.
  Scene swapped;
  std::swap(swapped.radius[0], swapped.radius[1]);
  std::swap(swapped.phase[0], swapped.phase[1]);
  std::swap(swapped.rate[0], swapped.rate[1]);
  std::swap(swapped.altitude[0], swapped.altitude[1]);
  const Criteria other =
      evaluate_criteria(run_hybrid(swapped, s, TargetModel::constant_velocity));
  EXPECT_NEAR(other.rho_max_m, base.rho_max_m, 1e-9 * base.rho_max_m);
  EXPECT_NEAR(other.log_det, base.log_det, 1e-9 * std::abs(base.log_det));
}

TEST(HybridBound, AHugeNavigationErrorWithoutRangeLeavesTheTeamTranslationUnobservable) {
  // Bearings and elevations only, static target without prior, every aircraft with the same
  // horizontal navigation σ_h: translating the target and every aircraft's error together
  // changes no angle, so the target can be located no better than the mean of the N navigation
  // errors: (J⁻¹)_pos → (σ_h²/N) I as σ_h grows (plus the O(1 m²) angle-limited part). With
  // σ_h = 1e4 m the relative difference of ρ_max² from σ_h²/N is below 1e-3 (the angle part is
  // ~(1 m / 1e4 m)²·N ≈ 1e-8 of it; the rest is the vertical: σ_v = 0, known).
  for (int aircraft : {2, 3}) {
    Scene scene;
    scene.aircraft = aircraft;
    Sigmas s;
    s.range = INFINITY;
    s.horizontal = 1e4;
    const Criteria criteria =
        evaluate_criteria(run_hybrid(scene, s, TargetModel::static_position));
    const double theory = s.horizontal * s.horizontal / aircraft;
    EXPECT_NEAR(criteria.rho_max_m * criteria.rho_max_m, theory, 1e-3 * theory);
    // Both axes: the translation is unobservable in every direction.
    EXPECT_NEAR(criteria.a_position_m2, 2 * theory, 2e-3 * theory);
  }
  // With a range channel the translation is still unobservable (ranges are invariant too).
  Scene scene;
  Sigmas s;
  s.horizontal = 1e4;
  const Criteria ranged = evaluate_criteria(run_hybrid(scene, s, TargetModel::static_position));
  EXPECT_NEAR(ranged.rho_max_m * ranged.rho_max_m, 0.5e8, 1e-3 * 0.5e8);
}

TEST(HybridBound, LayoutNamesEveryParameter) {
  Sigmas s;
  s.bearing_bias = 0.1;
  s.horizontal = 2.0;
  SensorModel sensor = sensor_of(s);
  sensor.elevation_sigma_rad = INFINITY;  // an unmeasured channel's bias is not a parameter
  NuisanceModel nuisance = nuisance_of(s, 2);
  nuisance.bias_sigma[2] = 0.1;
  HybridInformationFilter filter(options_of(TargetModel::static_position, 1.0), sensor, nuisance,
                                 2);
  const std::vector<std::string> expected = {
      "target x", "target y", "aircraft 1 bearing bias", "aircraft 1 navigation east",
      "aircraft 1 navigation north", "aircraft 2 bearing bias", "aircraft 2 navigation east",
      "aircraft 2 navigation north"};
  EXPECT_EQ(filter.parameter_names(), expected);
}

TEST(HybridBound, RefusesInvalidNuisanceParametersNamingTheKey) {
  const auto message = [](const NuisanceModel& nuisance, int aircraft) -> std::string {
    try {
      nuisance.validate(aircraft);
    } catch (const InputError& error) {
      return error.what();
    }
    return "";
  };
  NuisanceModel bias;
  bias.bias_sigma[1] = -0.1;
  EXPECT_NE(message(bias, 2).find("sensor.bearing_bias_sigma_deg"), std::string::npos);
  bias.bias_sigma[1] = NAN;
  EXPECT_NE(message(bias, 2).find("nan"), std::string::npos);
  NuisanceModel range;
  range.bias_sigma[0] = INFINITY;
  EXPECT_NE(message(range, 2).find("sensor.range_bias_sigma_m"), std::string::npos);
  NuisanceModel navigation;
  navigation.navigation.assign(2, NavigationError{3.0, 5.0});
  EXPECT_EQ(message(navigation, 2), "");
  EXPECT_NE(message(navigation, 3).find("every aircraft"), std::string::npos);
  navigation.navigation[1].vertical_sigma_m = -1.0;
  EXPECT_NE(message(navigation, 2).find("aircraft[2].navigation_sigma_m[2]"), std::string::npos);
  navigation.navigation[1].vertical_sigma_m = 5.0;
  navigation.navigation[0].correlation_time_s = 0.0;
  EXPECT_NE(message(navigation, 2).find("aircraft[1].navigation_correlation_time_s"),
            std::string::npos);
  EXPECT_TRUE(NuisanceModel{}.empty());
  EXPECT_FALSE(navigation.empty());
}

}  // namespace
}  // namespace standoff
