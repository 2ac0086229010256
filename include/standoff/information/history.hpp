#pragma once
// The information a team collects along a trajectory, epoch by epoch, with every criterion and
// the normalised η̂_k = det J_k / det J_k^ideal (Eq. 33 for the static model; docs/design.md's ideal
// normalisation of Eq. 37 for the constant-velocity model).
#include <Eigen/Core>

#include "standoff/information/criteria.hpp"
#include "standoff/information/fisher.hpp"
#include "standoff/information/nuisance.hpp"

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
  // With nuisance parameters (nuisance.hpp): ρ_max, the A and E criteria, the covariance and
  // `singular` are the hybrid bound of the scenario as given; log det J and η̂ keep the paper's
  // definition, the noise-only information (so η̂ still compares with the ideal team of Eq. 37),
  // and rho_max_noise_only_m holds the noise-only ρ_max beside the hybrid one. Without nuisance
  // parameters `hybrid` is false and rho_max_noise_only_m is empty.
  bool hybrid = false;
  Eigen::VectorXd rho_max_noise_only_m;
  int epochs() const { return static_cast<int>(epoch.size()); }
};

// standoff_m is r_min of the ideal configuration used for η̂. Runs two InformationFilters (the
// team's and the ideal's) epoch by epoch: no per-epoch matrices are stored.
InformationHistory information_history(const SensingGeometry& geometry, const SensorModel& sensor,
                                       const InformationOptions& options, double standoff_m);
// The same with nuisance parameters: a third filter, the hybrid one, gives the bound (see
// InformationHistory::hybrid). An empty nuisance model is the function above exactly.
InformationHistory information_history(const SensingGeometry& geometry, const SensorModel& sensor,
                                       const InformationOptions& options, double standoff_m,
                                       const NuisanceModel& nuisance);

}  // namespace standoff
