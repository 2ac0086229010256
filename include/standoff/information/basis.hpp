#pragma once
// The information basis (docs/design.md, fact 2). Without process noise the Fisher information is
// linear in the sensor weights: J_k(σ_R, σ_θ) = C_k + A_k/σ_R² + B_k/σ_θ², with C_k the
// propagated prior and A_k, B_k the propagated range and bearing channels. A sweep over sensor
// noise accumulates C, A, B once per trajectory and evaluates each sensor with one small sum.
#include <Eigen/Core>
#include <vector>

#include "standoff/information/criteria.hpp"
#include "standoff/information/fisher.hpp"

namespace standoff {

class InformationBasis {
 public:
  // Throws InputError if options carry a non-zero process noise (the basis does not exist then).
  InformationBasis(const SensingGeometry& geometry, const InformationOptions& options);

  int epochs() const;
  int dimension() const;
  // J_k for epoch k in 1..epochs().
  Eigen::MatrixXd information(int k, const RangeBearingSensor& sensor) const;
  const Eigen::MatrixXd& prior_part(int k) const;    // C_k
  const Eigen::MatrixXd& range_part(int k) const;    // A_k (per 1/σ_R²)
  const Eigen::MatrixXd& bearing_part(int k) const;  // B_k (per 1/σ_θ²)
  // D_k: the ideal team's measurement part ((N/2) I₂ on the position every epoch for the
  // geometry's N aircraft, propagated), so that J_k^ideal = C_k + w D_k with
  // w = 1/σ_R² + 1/(r_min² σ_θ²) (see ideal_fisher_information).
  const Eigen::MatrixXd& ideal_part(int k) const;

  // η̂_k = det J_k / det J_k^ideal (Eq. 33 for the static model; the ideal normalisation of
  // docs/design.md for the constant-velocity model) at one epoch k for each σ̂ of the array, with
  // σ_θ = bearing_sigma_rad and σ_R = r_min σ_θ / σ̂. Computed in log space: no overflow.
  // Domain: k in 1..epochs(); every σ̂ finite and >= 0 (σ̂ = 0: bearings only); standoff_m and
  // bearing_sigma_rad finite and > 0. A singular J_k gives η̂ = 0 (criteria.hpp's rule).
  // Allocation-free per σ̂ (fixed-size 2×2 / 4×4 factorisations).
  Eigen::VectorXd eta_hat(int k, const Eigen::VectorXd& sigma_hat, double standoff_m,
                          double bearing_sigma_rad) const;

 private:
  std::vector<Eigen::MatrixXd> prior_, range_, bearing_, ideal_;
  int dimension_ = 2;
  bool prior_is_zero_ = true;
  // Per epoch, C, A, B, D (column-major, d² doubles each) contiguous, for eta_hat's hot path.
  std::vector<double> packed_;
  void check_epoch(int k) const;
};

}  // namespace standoff
