#pragma once
// Independent long-double references for the information tests (second derivations): they
// share no code with src/ and carry ~11 more bits than double (64-bit mantissa, ε ≈ 1.1e-19).
#include <Eigen/Cholesky>
#include <Eigen/Core>
#include <Eigen/Eigenvalues>
#include <Eigen/LU>
#include <cmath>
#include <numbers>
#include <random>

#include "standoff/information/fisher.hpp"

namespace standoff::testing {

using LongMatrix = Eigen::Matrix<long double, Eigen::Dynamic, Eigen::Dynamic>;

// Hᵀ R⁻¹ H for one aircraft, built from the Jacobian (not from the closed form of Eq. 19):
// H = [[−cos θ, −sin θ], [sin θ / r, −cos θ / r]], R⁻¹ = diag(a, b).
inline LongMatrix long_measurement_information(long double range_m, long double theta_rad,
                                               long double range_weight,
                                               long double bearing_weight) {
  LongMatrix h(2, 2);
  h << -std::cos(theta_rad), -std::sin(theta_rad), std::sin(theta_rad) / range_m,
      -std::cos(theta_rad) / range_m;
  LongMatrix weight = LongMatrix::Zero(2, 2);
  weight(0, 0) = range_weight;
  weight(1, 1) = bearing_weight;
  return h.transpose() * weight * h;
}

// Φ^{-n} for the model, in closed form: Φ^{-n} = [[I, −nT I], [0, I]] (Eq. 34 to the power −n).
inline LongMatrix long_inverse_transition_power(TargetModel model, long double step_s, int n) {
  const int d = model == TargetModel::static_position ? 2 : 4;
  LongMatrix phi = LongMatrix::Identity(d, d);
  if (d == 4) {
    phi(0, 2) = -n * step_s;
    phi(1, 3) = -n * step_s;
  }
  return phi;
}

// Batch information (no process noise): J_K = Φ^{-K}ᵀ J_0 Φ^{-K} + Σ_j Φ^{-(K-j)}ᵀ M_j Φ^{-(K-j)}.
inline LongMatrix long_batch_information(const SensingGeometry& geometry, int epochs,
                                         long double range_weight, long double bearing_weight,
                                         TargetModel model, long double step_s,
                                         const LongMatrix& prior_information) {
  const int d = model == TargetModel::static_position ? 2 : 4;
  LongMatrix phi = long_inverse_transition_power(model, step_s, epochs);
  LongMatrix total = phi.transpose() * prior_information * phi;
  for (int j = 1; j <= epochs; ++j) {
    LongMatrix m = LongMatrix::Zero(d, d);
    for (int i = 0; i < geometry.aircraft(); ++i) {
      m.topLeftCorner(2, 2) += long_measurement_information(
          geometry.range_m(j - 1, i), geometry.bearing_rad(j - 1, i), range_weight, bearing_weight);
    }
    phi = long_inverse_transition_power(model, step_s, epochs - j);
    total += phi.transpose() * m * phi;
  }
  return total;
}

inline long double long_log_det(const LongMatrix& spd) {
  const Eigen::LLT<LongMatrix> llt(spd);
  long double sum = 0.0L;
  for (Eigen::Index i = 0; i < spd.rows(); ++i) sum += 2.0L * std::log(llt.matrixL()(i, i));
  return sum;
}

inline LongMatrix long_inverse(const LongMatrix& spd) {
  const Eigen::LLT<LongMatrix> llt(spd);
  return llt.solve(LongMatrix::Identity(spd.rows(), spd.cols()));
}

// Scales a symmetric matrix to unit diagonal with the reference's diagonal: comparing D^{-1/2} J
// D^{-1/2} makes a tolerance meaningful for badly graded matrices (position vs velocity blocks).
inline Eigen::MatrixXd unit_diagonal(const Eigen::MatrixXd& matrix,
                                     const Eigen::MatrixXd& scale_of) {
  const Eigen::VectorXd s = scale_of.diagonal().cwiseSqrt().cwiseInverse();
  return s.asDiagonal() * matrix * s.asDiagonal();
}

// A two-aircraft orbit: aircraft 1 at θ₁ = ω k, range r₁(k); aircraft 2 at θ₁ + γ with range r₂(k).
// Ranges oscillate around the standoff so the geometry is not degenerate.
inline SensingGeometry orbit_geometry(int epochs, double standoff_m, double gamma_rad,
                                      double angular_step_rad = 20.0 / 300.0) {
  SensingGeometry geometry;
  geometry.range_m.resize(epochs, 2);
  geometry.bearing_rad.resize(epochs, 2);
  for (int j = 0; j < epochs; ++j) {
    const double theta = angular_step_rad * (j + 1);
    geometry.range_m(j, 0) = standoff_m * (1.0 + 0.1 * std::sin(0.05 * j));
    geometry.range_m(j, 1) = standoff_m * (1.3 + 0.4 * std::cos(0.03 * j));
    geometry.bearing_rad(j, 0) = theta;
    geometry.bearing_rad(j, 1) = theta + gamma_rad;
  }
  return geometry;
}

inline SensingGeometry random_geometry(std::mt19937_64& random, int epochs, int aircraft,
                                       double standoff_m) {
  std::uniform_real_distribution<double> range(0.5 * standoff_m, 3.0 * standoff_m);
  std::uniform_real_distribution<double> angle(-std::numbers::pi, std::numbers::pi);
  SensingGeometry geometry;
  geometry.range_m.resize(epochs, aircraft);
  geometry.bearing_rad.resize(epochs, aircraft);
  for (int j = 0; j < epochs; ++j) {
    for (int i = 0; i < aircraft; ++i) {
      geometry.range_m(j, i) = range(random);
      geometry.bearing_rad(j, i) = angle(random);
    }
  }
  return geometry;
}

inline Eigen::MatrixXd to_double(const LongMatrix& matrix) { return matrix.cast<double>(); }
inline LongMatrix to_long(const Eigen::MatrixXd& matrix) { return matrix.cast<long double>(); }

}  // namespace standoff::testing
