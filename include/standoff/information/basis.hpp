#pragma once
// The information basis (docs/design.md, fact 2). Without process noise the Fisher information is
// linear in the per-channel sensor weights: J_k = C_k + Σ_c A_{c,k}/σ_c² over the K = 3 channels
// (range, bearing, elevation), with C_k the propagated prior and A_{c,k} the propagated unit
// information of channel c (sensor_model.hpp; the sensor's limits, P_d and range-dependent noise
// are part of A_c, so they are fixed when the basis is built). A sweep over sensor noise
// accumulates C and the A_c once per trajectory and evaluates each sensor with one small sum.
#include <Eigen/Core>
#include <array>
#include <limits>
#include <vector>

#include "standoff/information/criteria.hpp"
#include "standoff/information/fisher.hpp"

namespace standoff {

class InformationBasis {
 public:
  // Throws InputError if options carry a non-zero process noise (the basis does not exist then).
  // `limits` are the sensor limits every later evaluation uses (default: none, the paper's).
  InformationBasis(const SensingGeometry& geometry, const InformationOptions& options,
                   const SensorLimits& limits = {});

  int epochs() const;
  int dimension() const;
  // J_k for epoch k in 1..epochs(). The sensor's limits must be the basis's (InputError else).
  Eigen::MatrixXd information(int k, const SensorModel& sensor) const;
  Eigen::MatrixXd prior_part(int k) const;                     // C_k
  Eigen::MatrixXd channel_part(Channel channel, int k) const;  // A_{c,k} (per 1/σ_c²)
  Eigen::MatrixXd range_part(int k) const { return channel_part(Channel::range, k); }
  Eigen::MatrixXd bearing_part(int k) const { return channel_part(Channel::bearing, k); }
  // D_k: the ideal team's measurement part ((N/2) I₂ on the position every epoch for the
  // geometry's N aircraft, propagated), so that J_k^ideal = C_k + w D_k with
  // w = P_d (f_R/σ_R² + 1/(r_min² σ_θ²)) (see ideal_fisher_information).
  Eigen::MatrixXd ideal_part(int k) const;
  const SensorLimits& limits() const { return limits_; }

  // η̂_k = det J_k / det J_k^ideal (Eq. 33 for the static model; the ideal normalisation of
  // docs/design.md for the constant-velocity model) at one epoch k for each σ̂ of the array, with
  // σ_θ = bearing_sigma_rad and σ_R = r_min σ_θ / σ̂. Computed in log space: no overflow.
  // Domain: k in 1..epochs(); every σ̂ finite and >= 0 (σ̂ = 0: bearings only); standoff_m and
  // bearing_sigma_rad finite and > 0; elevation_sigma_rad > 0 (inf: not measured). A singular
  // J_k gives η̂ = 0 (criteria.hpp's rule). Allocation-free per σ̂ (fixed-size factorisations).
  Eigen::VectorXd eta_hat(
      int k, const Eigen::VectorXd& sigma_hat, double standoff_m, double bearing_sigma_rad,
      double elevation_sigma_rad = std::numeric_limits<double>::infinity()) const;

 private:
  SensorLimits limits_;
  int epochs_ = 0;
  int dimension_ = 2;
  bool prior_is_zero_ = true;
  // Per epoch, C, A_range, A_bearing, A_elevation, D (column-major, d² doubles each)
  // contiguous: the only storage (no per-epoch allocation), read by eta_hat's hot path.
  std::vector<double> packed_;
  void check_epoch(int k) const;
  Eigen::MatrixXd part(int k, int index) const;  // index 0 = C, 1..3 = A_c, 4 = D
};

}  // namespace standoff
