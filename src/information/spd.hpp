#pragma once
// Internal (not installed): factorisation of small symmetric positive semidefinite information
// matrices (dimension 2 or 4), fixed-size and allocation-free, shared by the criteria and the
// information basis so both apply the same singularity rule.
//
// Singularity rule. J is first scaled to unit diagonal, S = D^{-1/2} J D^{-1/2} with D = diag J
// (this makes the test independent of units and of the grading between position and velocity
// states: Cholesky is accurate for graded matrices, van der Sluis). S is then factored by LDLᵀ
// with diagonal pivoting, P S Pᵀ = L diag(d) Lᵀ, pivots d₁ ≥ d₂ ≥ … ∈ (0, 1]. J is *singular*
// when a diagonal entry of J is ≤ 0 or a pivot d_i ≤ kSingularPivot = 1e-12. With diagonal
// pivoting the last pivot is within a small factor (n ≤ 4) of λ_min(S), so "singular" means that
// J is within a relative perturbation of about 1e-12 of a rank-deficient matrix: its inverse
// would carry relative errors of at least ε/1e-12 ≈ 1e-4, and accumulated round-off of a
// recursion over thousands of epochs (≈ K·ε ≈ 1e-13) cannot make a rank-deficient J look regular.
#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>

namespace standoff::detail {

inline constexpr double kSingularPivot = 1e-12;
// A pivot below −kIndefinitePivot cannot come from round-off in a PSD matrix: the input is not
// positive semidefinite (only checked where a user hands a matrix in).
inline constexpr double kIndefinitePivot = 1e-8;

template <int N>
using Square = Eigen::Matrix<double, N, N>;

template <int N>
struct SpdFactor {
  bool singular = true;
  bool indefinite = false;  // clearly not PSD (a pivot < −kIndefinitePivot or diag < 0)
  double log_det = -std::numeric_limits<double>::infinity();  // log det J
  double min_pivot = 0.0;                                     // smallest pivot of S
};

// Factors J (symmetric; only the lower triangle is read). No allocation.
template <int N>
SpdFactor<N> factor_spd(const Square<N>& information) {
  SpdFactor<N> result;
  Eigen::Matrix<double, N, 1> scale;
  double diagonal_product = 1.0;
  for (int i = 0; i < N; ++i) {
    const double diagonal = information(i, i);
    if (!(diagonal > 0.0)) {  // zero: a state with no information; negative: not PSD; NaN
      // A zero diagonal entry with a non-zero entry in its row cannot be PSD.
      bool indefinite = diagonal < 0.0;
      for (int j = 0; j < N; ++j) {
        if (j != i && information(std::max(i, j), std::min(i, j)) != 0.0) indefinite = true;
      }
      result.indefinite = indefinite;
      result.min_pivot = diagonal;
      return result;
    }
    scale(i) = 1.0 / std::sqrt(diagonal);
    diagonal_product *= diagonal;
  }
  Square<N> s;  // lower triangle of the scaled matrix, overwritten by L and d
  for (int j = 0; j < N; ++j) {
    for (int i = j; i < N; ++i) s(i, j) = information(i, j) * scale(i) * scale(j);
  }
  double pivot_product = 1.0;  // in [kSingularPivot^N, 1]: no under/overflow
  double min_pivot = 1.0;
  for (int k = 0; k < N; ++k) {
    // Diagonal pivoting: bring the largest remaining diagonal entry to position k.
    int pivot = k;
    for (int i = k + 1; i < N; ++i) {
      if (s(i, i) > s(pivot, pivot)) pivot = i;
    }
    if (pivot != k) {
      // Symmetric swap of rows/columns k and pivot in the lower triangle.
      for (int j = 0; j < k; ++j) std::swap(s(k, j), s(pivot, j));
      std::swap(s(k, k), s(pivot, pivot));
      for (int i = k + 1; i < pivot; ++i) std::swap(s(i, k), s(pivot, i));
      for (int i = pivot + 1; i < N; ++i) std::swap(s(i, k), s(i, pivot));
    }
    const double d = s(k, k);
    min_pivot = std::min(min_pivot, d);
    if (!(d > kSingularPivot)) {
      result.min_pivot = d;
      // Indefinite when the pivot is clearly negative or the remaining Schur complement has an
      // off-diagonal entry that no PSD matrix with this (tiny) diagonal can have.
      bool indefinite = false;
      for (int j = k; j < N; ++j) {
        if (s(j, j) < -kIndefinitePivot) indefinite = true;
        for (int i = j + 1; i < N; ++i) {
          if (std::abs(s(i, j)) > kIndefinitePivot) indefinite = true;
        }
      }
      result.indefinite = indefinite;
      return result;
    }
    pivot_product *= d;
    for (int i = k + 1; i < N; ++i) s(i, k) /= d;  // column k of L
    for (int j = k + 1; j < N; ++j) {
      const double l_jk_d = s(j, k) * d;
      for (int i = j; i < N; ++i) s(i, j) -= s(i, k) * l_jk_d;
    }
  }
  result.singular = false;
  result.min_pivot = min_pivot;
  // One logarithm for the diagonal unless its product leaves the normal range of double.
  double log_diagonal = 0.0;
  if (diagonal_product > 1e-300 && diagonal_product < 1e300) {
    log_diagonal = std::log(diagonal_product);
  } else {
    for (int i = 0; i < N; ++i) log_diagonal += std::log(information(i, i));
  }
  result.log_det = std::log(pivot_product) + log_diagonal;
  return result;
}

// Cholesky factor of the unit-diagonal scaled matrix with the states reordered so that the
// position (the first two states of J) comes LAST: for the 4-state model, S' = [[S_vv, S_vp],
// [S_pv, S_pp]] = L Lᵀ, and the trailing 2×2 block L₂₂ satisfies L₂₂ L₂₂ᵀ = S_pp − S_pv S_vv⁻¹
// S_vp, the Schur complement, whose inverse is the position block of S⁻¹. Returns false if a pivot
// is not positive (the caller has already decided J is regular; this is a safety net).
template <int N>
struct PositionLastCholesky {
  Square<N> lower;                    // L of S' (position last)
  Eigen::Matrix<double, N, 1> scale;  // D^{-1/2} in the ORIGINAL state order
  Eigen::Matrix<int, N, 1> order;     // order(i) = original index of reordered state i
};

template <int N>
bool position_last_cholesky(const Square<N>& information, PositionLastCholesky<N>& out) {
  for (int i = 0; i < N; ++i) {
    out.order(i) = (i + 2) % N;  // N = 4: [2, 3, 0, 1]; N = 2: [0, 1]
    const double diagonal = information(i, i);
    if (!(diagonal > 0.0)) return false;
    out.scale(i) = 1.0 / std::sqrt(diagonal);
  }
  Square<N>& l = out.lower;
  l.setZero();
  for (int j = 0; j < N; ++j) {
    for (int i = j; i < N; ++i) {
      const int oi = out.order(i), oj = out.order(j);
      l(i, j) = information(oi, oj) * out.scale(oi) * out.scale(oj);
    }
  }
  for (int k = 0; k < N; ++k) {
    double d = l(k, k);
    for (int m = 0; m < k; ++m) d -= l(k, m) * l(k, m);
    if (!(d > 0.0)) return false;
    const double root = std::sqrt(d);
    l(k, k) = root;
    for (int i = k + 1; i < N; ++i) {
      double value = l(i, k);
      for (int m = 0; m < k; ++m) value -= l(i, m) * l(k, m);
      l(i, k) = value / root;
    }
  }
  for (int j = 0; j < N; ++j) {
    for (int i = 0; i < j; ++i) l(i, j) = 0.0;
  }
  return true;
}

}  // namespace standoff::detail
