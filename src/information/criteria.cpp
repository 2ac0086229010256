#include "standoff/information/criteria.hpp"

#include <fmt/format.h>

#include <Eigen/Eigenvalues>
#include <cmath>
#include <limits>

#include "spd.hpp"
#include "standoff/error.hpp"

namespace standoff {
namespace {

constexpr double kInfinity = std::numeric_limits<double>::infinity();

// Shape, finiteness and symmetry of a user-supplied information matrix; returns its symmetric
// part (asymmetry up to 1e-9 of the largest entry is accepted as round-off).
Eigen::MatrixXd checked_information(const Eigen::MatrixXd& information) {
  const auto rows = information.rows(), cols = information.cols();
  if (rows != cols || (rows != 2 && rows != 4)) {
    throw InputError("information", fmt::format("{}x{} matrix", rows, cols),
                     "must be 2x2 (static target) or 4x4 (constant velocity), position first");
  }
  if (!information.allFinite()) {
    throw InputError("information", "a matrix with a non-finite entry",
                     "every entry must be finite");
  }
  const double scale = information.cwiseAbs().maxCoeff();
  const double asymmetry = (information - information.transpose()).cwiseAbs().maxCoeff();
  if (asymmetry > 1e-9 * scale) {
    throw InputError("information",
                     fmt::format("a matrix with max |J - J^T| = {}", format_value(asymmetry)),
                     "must be symmetric");
  }
  return 0.5 * (information + information.transpose());
}

[[noreturn]] void throw_indefinite(double pivot) {
  throw InputError("information",
                   fmt::format("a matrix with a scaled pivot of {}", format_value(pivot)),
                   "must be positive semidefinite");
}

Criteria singular_criteria(bool has_velocity) {
  Criteria criteria;
  criteria.has_velocity = has_velocity;
  criteria.det = 0.0;
  criteria.log_det = -kInfinity;
  criteria.a_position_m2 = kInfinity;
  criteria.e_position_m = kInfinity;
  criteria.a_velocity_m2ps2 = kInfinity;
  criteria.e_velocity_mps = kInfinity;
  criteria.rho_max_m = kInfinity;
  criteria.singular = true;
  return criteria;
}

// λ_max of a symmetric 2×2 matrix without cancellation: mean + hypot(half difference, offdiag).
double largest_eigenvalue_2x2(const Eigen::Matrix2d& m) {
  return 0.5 * (m(0, 0) + m(1, 1)) + std::hypot(0.5 * (m(0, 0) - m(1, 1)), m(0, 1));
}

// The position block of J⁻¹ from the Schur complement: with the states ordered [velocity,
// position] and J scaled to unit diagonal, the trailing 2×2 Cholesky block L₂₂ gives
// (J⁻¹)_pos = (K Kᵀ)⁻¹ with K = D_pos^{1/2} L₂₂ — a 2×2 triangular inverse, no 4×4 inverse.
template <int N>
Eigen::Matrix2d position_bound_from(const detail::PositionLastCholesky<N>& cholesky) {
  Eigen::Matrix2d k = cholesky.lower.template bottomRightCorner<2, 2>();
  for (int i = 0; i < 2; ++i) k.row(i) /= cholesky.scale(cholesky.order(N - 2 + i));
  Eigen::Matrix2d k_inverse;
  k_inverse << 1.0 / k(0, 0), 0.0, -k(1, 0) / (k(0, 0) * k(1, 1)), 1.0 / k(1, 1);
  Eigen::Matrix2d bound = k_inverse.transpose() * k_inverse;
  bound(1, 0) = bound(0, 1);
  return bound;
}

template <int N>
Criteria evaluate_fixed(const detail::Square<N>& information) {
  const detail::SpdFactor<N> factor = detail::factor_spd<N>(information);
  if (factor.indefinite) throw_indefinite(factor.min_pivot);
  if (factor.singular) return singular_criteria(N == 4);
  detail::PositionLastCholesky<N> cholesky;
  if (!detail::position_last_cholesky<N>(information, cholesky)) return singular_criteria(N == 4);

  Criteria criteria;
  criteria.singular = false;
  criteria.log_det = factor.log_det;
  criteria.det = std::exp(factor.log_det);  // may be inf if det J exceeds the double range
  // The position block from the Schur complement (accurate even when J is badly graded).
  const Eigen::Matrix2d position = position_bound_from<N>(cholesky);
  criteria.a_position_m2 = position(0, 0) + position(1, 1);  // a sum of positive terms
  criteria.rho_max_m = std::sqrt(largest_eigenvalue_2x2(position));
  criteria.e_position_m = criteria.rho_max_m;
  if constexpr (N == 4) {
    // J⁻¹ = D^{-1/2} S'⁻¹ D^{-1/2} (reordered back), S'⁻¹ = L⁻ᵀ L⁻¹; its velocity block.
    const detail::Square<N> l_inverse =
        cholesky.lower.template triangularView<Eigen::Lower>().solve(detail::Square<N>::Identity());
    const detail::Square<N> scaled_inverse = l_inverse.transpose() * l_inverse;
    Eigen::Matrix2d velocity;
    for (int i = 0; i < 2; ++i) {
      for (int j = 0; j < 2; ++j) {
        // Rows/columns 2, 3 of the original order are the velocity states.
        int si = 0, sj = 0;
        for (int m = 0; m < N; ++m) {
          if (cholesky.order(m) == 2 + i) si = m;
          if (cholesky.order(m) == 2 + j) sj = m;
        }
        velocity(i, j) = cholesky.scale(2 + i) * cholesky.scale(2 + j) * scaled_inverse(si, sj);
      }
    }
    velocity(1, 0) = velocity(0, 1);
    criteria.has_velocity = true;
    criteria.a_velocity_m2ps2 = velocity(0, 0) + velocity(1, 1);
    criteria.e_velocity_mps = std::sqrt(largest_eigenvalue_2x2(velocity));
  }
  return criteria;
}

}  // namespace

Criteria evaluate_criteria(const Eigen::MatrixXd& information) {
  const Eigen::MatrixXd symmetric = checked_information(information);
  if (symmetric.rows() == 2) return evaluate_fixed<2>(detail::Square<2>(symmetric));
  return evaluate_fixed<4>(detail::Square<4>(symmetric));
}

double log_determinant(const Eigen::MatrixXd& information) {
  const Eigen::MatrixXd symmetric = checked_information(information);
  auto run = [](const auto& factor) {
    if (factor.indefinite) throw_indefinite(factor.min_pivot);
    return factor.log_det;  // −inf when singular
  };
  if (symmetric.rows() == 2) return run(detail::factor_spd<2>(detail::Square<2>(symmetric)));
  return run(detail::factor_spd<4>(detail::Square<4>(symmetric)));
}

Eigen::Matrix2d position_covariance_bound(const Eigen::MatrixXd& information) {
  const Eigen::MatrixXd symmetric = checked_information(information);
  auto run = [](const auto& fixed) -> Eigen::Matrix2d {
    constexpr int n = static_cast<int>(std::decay_t<decltype(fixed)>::RowsAtCompileTime);
    const detail::SpdFactor<n> factor = detail::factor_spd<n>(fixed);
    if (factor.indefinite) throw_indefinite(factor.min_pivot);
    detail::PositionLastCholesky<n> cholesky;
    if (factor.singular || !detail::position_last_cholesky<n>(fixed, cholesky)) {
      throw InfeasibleError(
          "position_covariance_bound: the information matrix is singular (a scaled Cholesky "
          "pivot <= 1e-12), so the position is not observable and J^-1 does not exist");
    }
    return position_bound_from<n>(cholesky);
  };
  if (symmetric.rows() == 2) return run(detail::Square<2>(symmetric));
  return run(detail::Square<4>(symmetric));
}

}  // namespace standoff
