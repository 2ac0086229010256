#pragma once
// Internal (not installed): the fixed-size kernels of the Fisher recursion shared by
// fisher.cpp (direct recursion) and basis.cpp (information basis).
#include <Eigen/Cholesky>
#include <Eigen/Core>
#include <Eigen/Eigenvalues>
#include <cmath>

#include "spd.hpp"
#include "standoff/information/fisher.hpp"

namespace standoff::detail {

// N aircraft evenly spaced at r_min collect (N/2)(1/σ_R² + 1/(r_min²σ_θ²)) I per epoch (their
// range and bearing directions sum to an isotropic matrix); N = 2 is Eq. 22's configuration.
inline double ideal_team_scale(int aircraft) { return aircraft / 2.0; }

// Ĵ = Φ⁻ᵀ J Φ⁻¹ = (Φ J⁻¹ Φᵀ)⁻¹: the prediction step of Eq. 15 in information form, exact and
// without any inverse of J. Static model: Φ = I. Constant velocity (Eq. 34): Φ⁻¹ is Φ with
// T_s → −T_s, and with J = [[P, X], [Xᵀ, V]] (position, cross, velocity blocks)
//   Ĵ = [[P, X − T P], [Xᵀ − T P, V − T (X + Xᵀ) + T² P]],
// which is exactly symmetric when J is.
template <int N>
Square<N> propagate_information(const Square<N>& information, double step_s) {
  if constexpr (N == 2) {
    (void)step_s;
    return information;
  } else {
    static_assert(N == 4, "state dimension is 2 or 4");
    const Eigen::Matrix2d p = information.template topLeftCorner<2, 2>();
    const Eigen::Matrix2d x = information.template topRightCorner<2, 2>();
    const Eigen::Matrix2d v = information.template bottomRightCorner<2, 2>();
    const Eigen::Matrix2d cross = x - step_s * p;
    Square<N> propagated;
    propagated.template topLeftCorner<2, 2>() = p;
    propagated.template topRightCorner<2, 2>() = cross;
    propagated.template bottomLeftCorner<2, 2>() = cross.transpose();
    propagated.template bottomRightCorner<2, 2>() =
        v - step_s * (x + x.transpose()) + (step_s * step_s) * p;
    return propagated;
  }
}

// Q = G Gᵀ from the eigendecomposition of Q (handles singular Q: eigenvalues at round-off level
// relative to the largest are dropped, the matching columns of G are zero).
template <int N>
struct ProcessNoiseFactor {
  Square<N> g = Square<N>::Zero();
  bool active = false;  // false: Q = 0, the deterministic recursion
};

template <int N>
ProcessNoiseFactor<N> factor_process_noise(const Eigen::MatrixXd& process_noise) {
  ProcessNoiseFactor<N> factor;
  const Square<N> q = 0.5 * (process_noise + process_noise.transpose());
  const Eigen::SelfAdjointEigenSolver<Square<N>> solver(q);
  const double largest = solver.eigenvalues().cwiseAbs().maxCoeff();
  if (!(largest > 0.0)) return factor;
  for (int i = 0; i < N; ++i) {
    const double lambda = solver.eigenvalues()(i);
    if (lambda > 1e-14 * largest)
      factor.g.col(i) = solver.eigenvectors().col(i) * std::sqrt(lambda);
  }
  factor.active = true;
  return factor;
}

// (Ĵ⁻¹ + G Gᵀ)⁻¹ by the Woodbury identity, with no inverse of Ĵ (Ĵ may be singular):
//   (Ĵ⁻¹ + G Gᵀ)⁻¹ = Ĵ − Ĵ G (I + Gᵀ Ĵ G)⁻¹ Gᵀ Ĵ = Ĵ − Y Yᵀ,  Y = Ĵ G L⁻ᵀ,  L Lᵀ = I + Gᵀ Ĵ G.
// I + Gᵀ Ĵ G is SPD with eigenvalues ≥ 1, so its Cholesky factor always exists.
template <int N>
Square<N> add_process_noise(const Square<N>& predicted, const ProcessNoiseFactor<N>& noise) {
  if (!noise.active) return predicted;
  const Square<N> jg = predicted * noise.g;
  Square<N> inner = noise.g.transpose() * jg;
  inner = 0.5 * (inner + inner.transpose());
  inner.diagonal().array() += 1.0;
  const Eigen::LLT<Square<N>> cholesky(inner);
  // Y = Ĵ G L⁻ᵀ  ⇔  Yᵀ = L⁻¹ (Ĵ G)ᵀ.
  const Square<N> y_transpose = cholesky.matrixL().solve(jg.transpose());
  Square<N> result = predicted - y_transpose.transpose() * y_transpose;
  return 0.5 * (result + result.transpose());
}

// One prediction step J_{k-1} → (Φ J_{k-1}⁻¹ Φᵀ + Q)⁻¹.
template <int N>
Square<N> predict(const Square<N>& information, double step_s, const ProcessNoiseFactor<N>& noise) {
  return add_process_noise<N>(propagate_information<N>(information, step_s), noise);
}

// Per-channel information of every aircraft at one epoch (row of the geometry), summed:
// range = Σ u uᵀ, bearing = Σ v vᵀ / r² (corrected Eq. 19; the weights are applied by the caller).
struct EpochChannels {
  Eigen::Matrix2d range = Eigen::Matrix2d::Zero();
  Eigen::Matrix2d bearing = Eigen::Matrix2d::Zero();
};

inline EpochChannels epoch_channels(const SensingGeometry& geometry, int row) {
  EpochChannels sum;
  for (int i = 0; i < geometry.aircraft(); ++i) {
    const double range = geometry.range_m(row, i);
    const double theta = geometry.bearing_rad(row, i);
    const double c = std::cos(theta), s = std::sin(theta);
    const double inverse_range_squared = 1.0 / (range * range);
    sum.range(0, 0) += c * c;
    sum.range(0, 1) += c * s;
    sum.range(1, 1) += s * s;
    sum.bearing(0, 0) += s * s * inverse_range_squared;
    sum.bearing(0, 1) -= c * s * inverse_range_squared;
    sum.bearing(1, 1) += c * c * inverse_range_squared;
  }
  sum.range(1, 0) = sum.range(0, 1);
  sum.bearing(1, 0) = sum.bearing(0, 1);
  return sum;
}

// Σ_i H_iᵀ R⁻¹ H_i at one epoch: a·range + b·bearing, where a channel with zero weight
// (σ = inf) contributes exactly zero.
inline Eigen::Matrix2d epoch_information(const EpochChannels& channels, double range_weight,
                                         double bearing_weight) {
  Eigen::Matrix2d information = Eigen::Matrix2d::Zero();
  if (range_weight != 0.0) information += range_weight * channels.range;
  if (bearing_weight != 0.0) information += bearing_weight * channels.bearing;
  return information;
}

template <int N>
void add_to_position(Square<N>& information, const Eigen::Matrix2d& position) {
  information.template topLeftCorner<2, 2>() += position;
}

template <int N>
Square<N> to_fixed(const Eigen::MatrixXd& matrix) {
  return Square<N>(matrix);
}

}  // namespace standoff::detail
