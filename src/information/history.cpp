#include "standoff/information/history.hpp"

#include <cmath>
#include <limits>

namespace standoff {

InformationHistory information_history(const SensingGeometry& geometry,
                                       const RangeBearingSensor& sensor,
                                       const InformationOptions& options, double standoff_m) {
  const std::vector<Eigen::MatrixXd> information = fisher_information(geometry, sensor, options);
  const std::vector<Eigen::MatrixXd> ideal =
      ideal_fisher_information(geometry.epochs(), standoff_m, sensor, options, geometry.aircraft());
  const int epochs = geometry.epochs();
  InformationHistory history;
  history.epoch.resize(epochs);
  history.log_det.resize(epochs);
  history.eta_hat.resize(epochs);
  history.rho_max_m.resize(epochs);
  history.a_criterion.resize(epochs);
  history.e_criterion.resize(epochs);
  history.singular.resize(epochs);
  for (int j = 0; j < epochs; ++j) {
    const auto index = static_cast<std::size_t>(j);
    const Criteria criteria = evaluate_criteria(information[index]);
    const double log_det_ideal = log_determinant(ideal[index]);
    history.epoch[j] = j + 1;
    history.log_det[j] = criteria.log_det;
    // η̂ in log space: the determinants themselves overflow for small sigmas.
    history.eta_hat[j] = criteria.singular ? 0.0 : std::exp(criteria.log_det - log_det_ideal);
    history.rho_max_m[j] = criteria.rho_max_m;
    history.a_criterion[j] = criteria.a_criterion;
    history.e_criterion[j] = criteria.e_criterion;
    history.singular[j] = criteria.singular;
  }
  return history;
}

}  // namespace standoff
