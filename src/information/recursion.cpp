// The process-noise kernels of the information recursion (recursion.hpp), compiled once for the
// static (N = 2) and constant-velocity (N = 4) models: the eigensolver, LDLᵀ and Cholesky
// factorisations they instantiate are among the costliest code to compile in the library.
#include "recursion.hpp"

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>

namespace standoff::detail {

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

// (Ĵ⁻¹ + G Gᵀ)⁻¹ in a form that is positive semidefinite by construction (Ĵ may be singular):
// with Ĵ = F Fᵀ from a pivoted LDLᵀ (F = Pᵀ L D^{1/2}, round-off negative pivots clamped to 0),
//   (Ĵ⁻¹ + G Gᵀ)⁻¹ = F (I + Fᵀ G Gᵀ F)⁻¹ Fᵀ = Y Yᵀ,  Y = F K⁻ᵀ,  K Kᵀ = I + (GᵀF)ᵀ (GᵀF).
// I + (GᵀF)ᵀ(GᵀF) is a Gram matrix plus I (eigenvalues ≥ 1), so K always exists, and Y Yᵀ is
// symmetric and positive semidefinite however ill-conditioned Ĵ is (no subtraction).
template <int N>
Square<N> add_active_process_noise(const Square<N>& predicted, const ProcessNoiseFactor<N>& noise) {
  // F: the Cholesky factor when Ĵ is positive definite (the usual case, and the cheap one);
  // otherwise Pᵀ L D^{1/2} from the pivoted LDLᵀ (singular or round-off-indefinite Ĵ).
  Square<N> factor;
  const Eigen::LLT<Square<N>> cholesky_of_predicted(predicted);
  if (cholesky_of_predicted.info() == Eigen::Success) {
    factor = cholesky_of_predicted.matrixL();
  } else {
    const Eigen::LDLT<Square<N>> ldlt(predicted);
    Eigen::Matrix<double, N, 1> root = ldlt.vectorD();
    for (int i = 0; i < N; ++i) root(i) = root(i) > 0.0 ? std::sqrt(root(i)) : 0.0;
    factor = ldlt.matrixL();
    factor = factor * root.asDiagonal();
    factor = ldlt.transpositionsP().transpose() * factor;
  }
  const Square<N> gf = noise.g.transpose() * factor;
  Square<N> inner = gf.transpose() * gf;
  inner.diagonal().array() += 1.0;
  const Eigen::LLT<Square<N>> cholesky(inner);
  // Y = F K⁻ᵀ  ⇔  Yᵀ = K⁻¹ Fᵀ.
  const Square<N> y_transpose = cholesky.matrixL().solve(factor.transpose());
  return y_transpose.transpose() * y_transpose;
}

template ProcessNoiseFactor<2> factor_process_noise<2>(const Eigen::MatrixXd&);
template ProcessNoiseFactor<4> factor_process_noise<4>(const Eigen::MatrixXd&);
template Square<2> add_active_process_noise<2>(const Square<2>&, const ProcessNoiseFactor<2>&);
template Square<4> add_active_process_noise<4>(const Square<4>&, const ProcessNoiseFactor<4>&);

}  // namespace standoff::detail
