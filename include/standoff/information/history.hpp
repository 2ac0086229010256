#pragma once
// The information a team collects along a trajectory, epoch by epoch, with every criterion and
// the normalised η̂_k = det J_k / det J_k^ideal (Eq. 33 for the static model; docs/design.md's ideal
// normalisation of Eq. 37 for the constant-velocity model).
#include <Eigen/Core>

#include "standoff/information/criteria.hpp"
#include "standoff/information/fisher.hpp"

namespace standoff {

struct InformationHistory {
  Eigen::VectorXi epoch;             // k = 1..K
  Eigen::VectorXd log_det;           // log det J_k (−inf when singular)
  Eigen::VectorXd eta_hat;           // det J_k / det J_k^ideal (0 when singular)
  Eigen::VectorXd rho_max_m;         // √λ_max of (J_k⁻¹)_pos, m: the position E criterion
  Eigen::VectorXd a_position_m2;     // trace (J_k⁻¹)_pos, m²: the position A criterion
  Eigen::VectorXd a_velocity_m2ps2;  // trace (J_k⁻¹)_vel, (m/s)² (0 for the static model)
  Eigen::VectorXd e_velocity_mps;    // √λ_max (J_k⁻¹)_vel, m/s (0 for the static model)
  // The position block of J_k⁻¹ (the 2×2 CRLB of the target position, m²), one row per epoch:
  // columns xx, xy, yy. inf on the diagonal (0 off it) when J_k is singular.
  Eigen::Matrix<double, Eigen::Dynamic, 3> position_covariance_m2;
  Eigen::Matrix<bool, Eigen::Dynamic, 1> singular;
  bool has_velocity = false;  // constant-velocity model: the velocity columns mean something
  int epochs() const { return static_cast<int>(epoch.size()); }
};

// standoff_m is r_min of the ideal configuration used for η̂. Runs two InformationFilters (the
// team's and the ideal's) epoch by epoch: no per-epoch matrices are stored.
InformationHistory information_history(const SensingGeometry& geometry, const SensorModel& sensor,
                                       const InformationOptions& options, double standoff_m);

}  // namespace standoff
