#include "standoff/information/history.hpp"

#include <cmath>
#include <limits>
#include <optional>
#include <vector>

#include "standoff/error.hpp"
#include "standoff/information/criteria.hpp"
#include "standoff/information/filter.hpp"

namespace standoff {

namespace {

// The row of the position covariance bound for a criteria/information pair.
void store_covariance(InformationHistory& history, int j, const Criteria& criteria,
                      const Eigen::MatrixXd& information) {
  constexpr double inf = std::numeric_limits<double>::infinity();
  history.position_covariance_m2.row(j) << inf, 0.0, inf;
  if (criteria.singular) return;
  try {
    const Eigen::Matrix2d bound = position_covariance_bound(information);
    history.position_covariance_m2.row(j) << bound(0, 0), 0.5 * (bound(0, 1) + bound(1, 0)),
        bound(1, 1);
  } catch (const InfeasibleError&) {
    // Singular by the bound's own test: keep the unbounded row.
  }
}

void store_bound(InformationHistory& history, int j, const Criteria& criteria) {
  history.rho_max_m[j] = criteria.rho_max_m;
  history.a_position_m2[j] = criteria.a_position_m2;
  history.a_velocity_m2ps2[j] = criteria.a_velocity_m2ps2;
  history.e_velocity_mps[j] = criteria.e_velocity_mps;
  history.singular[j] = criteria.singular;
}

}  // namespace

InformationHistory information_history(const SensingGeometry& geometry, const SensorModel& sensor,
                                       const InformationOptions& options, double standoff_m) {
  return information_history(geometry, sensor, options, standoff_m, NuisanceModel{});
}

InformationHistory information_history(const SensingGeometry& geometry, const SensorModel& sensor,
                                       const InformationOptions& options, double standoff_m,
                                       const NuisanceModel& nuisance) {
  sensor.validate();
  geometry.validate_for(sensor);
  options.validate();
  // The hybrid filter only when there is a nuisance parameter: without one the outputs are the
  // noise-only filter's, computed by exactly the code they always were.
  std::optional<HybridInformationFilter> hybrid;
  if (!nuisance.empty()) hybrid.emplace(options, sensor, nuisance, geometry.aircraft());
  // Two filters side by side, epoch by epoch: the team's and the ideal team's (the same prior,
  // model and process noise; measurement information w·I₂ every epoch, fisher.hpp).
  InformationFilter team(options);
  InformationFilter ideal(options);
  const Eigen::Matrix2d ideal_measurement =
      ideal_measurement_information(sensor, standoff_m, geometry.aircraft());
  const int epochs = geometry.epochs();
  InformationHistory history;
  history.epoch.resize(epochs);
  history.log_det.resize(epochs);
  history.eta_hat.resize(epochs);
  history.rho_max_m.resize(epochs);
  history.a_position_m2.resize(epochs);
  history.a_velocity_m2ps2.resize(epochs);
  history.e_velocity_mps.resize(epochs);
  history.singular.resize(epochs);
  history.position_covariance_m2.resize(epochs, 3);
  history.has_velocity = team.dimension() == 4;
  history.hybrid = hybrid.has_value();
  if (hybrid) history.rho_max_noise_only_m.resize(epochs);
  std::vector<SensingPose> poses(static_cast<std::size_t>(geometry.aircraft()));
  for (int j = 0; j < epochs; ++j) {
    for (int i = 0; i < geometry.aircraft(); ++i)
      poses[static_cast<std::size_t>(i)] = geometry.pose(j, i);
    team.step(sensor, poses);
    ideal.predict();
    ideal.add_position_information(ideal_measurement);
    const Criteria criteria = team.criteria();
    const double log_det_ideal = log_determinant(ideal.information());
    history.epoch[j] = j + 1;
    history.log_det[j] = criteria.log_det;
    // η̂ in log space: the determinants themselves overflow for small sigmas.
    history.eta_hat[j] = criteria.singular ? 0.0 : std::exp(criteria.log_det - log_det_ideal);
    if (!hybrid) {
      store_bound(history, j, criteria);
      store_covariance(history, j, criteria, team.information());
      continue;
    }
    hybrid->step(sensor, poses);
    const Eigen::MatrixXd target = hybrid->target_information();
    const Criteria bound = evaluate_criteria(target);
    history.rho_max_noise_only_m[j] = criteria.rho_max_m;
    store_bound(history, j, bound);
    store_covariance(history, j, bound, target);
  }
  return history;
}

}  // namespace standoff
