#include <fmt/format.h>

#include <algorithm>

#include "standoff/error.hpp"
#include "standoff/paper/artifacts.hpp"

namespace standoff::paper {

void ReproduceOptions::validate() const {
  auto check = [](const char* flag, int value, int low, int high) {
    if (value < low || value > high) {
      throw InputError(flag, std::to_string(value),
                       fmt::format("must be an integer from {} to {}", low, high));
    }
  };
  check("--surface-points", surface_points, 2, 501);  // 3 × 501² rows ≈ 40 MB of CSV
  check("--curve-points", curve_points, 2, 100001);
  check("--sigma-points", sigma_points, 2, 100001);
  check("--settling-grid-points", settling_grid_points, 2, 401);
  check("--estimator-runs", estimator_runs, 10, 1000000);
  check("--mle-runs", mle_runs, 10, 1000000);
  check("--info-sigma-points", info_sigma_points, 2, 401);  // one info run per sample
  check("--threads", threads, 0, 256);
}

const std::vector<ArtifactInfo>& artifact_catalog() {
  static const std::vector<ArtifactInfo> catalog = {
      {"fig3", "trajectories of gvf, gvf_rad and rad tracking a target moving at [10, 0] m/s"},
      {"table1", "Table 1: min/max phase separation (deg) and max ranges (m), beside the paper"},
      {"sec4", "Sec. IV statements: crossings of J_r and J_gamma, phase-versus-range threshold"},
      {"fig5", "Eq. 28 surfaces eta_hat(r_hat, gamma_hat) for sigma_hat = 0.01, 1, 100"},
      {"fig6", "Eqs. 29-30 projections J_r(x), J_gamma(x) for sigma_hat = 0.01, 1, 100"},
      {"fig7", "Eqs. 31-32 minima of J_r and J_gamma against sigma_hat (1e-2 ... 1e2)"},
      {"fig8", "static target: Eq. 33 against t_hat for fixed offsets r_hat, gamma_hat"},
      {"fig9", "static target: rho_max (m) against time and settling time to 2 m"},
      {"fig10", "moving target: eta_hat_k of gvf, gvf_rad, rad for 3 sigma_hat x 4 separations"},
      {"fig11", "moving target: eta_hat_450 and 1 - eta_hat_450 against sigma_hat"},
      {"estimators",
       "beyond the paper: EKF and batch MLE in Monte Carlo against the CRLB "
       "(Table 1 set-up, 4 policies x sigma_hat 0.1, 1, 10)",
       25.0},
      {"info", "beyond the paper: the info policy against the best gvf/gvf_rad separations", 42.0},
  };
  return catalog;
}

bool is_artifact(const std::string& name) {
  const auto& catalog = artifact_catalog();
  return std::any_of(catalog.begin(), catalog.end(),
                     [&](const ArtifactInfo& info) { return info.name == name; });
}

std::vector<Artifact> compute_artifact(const std::string& name, const ReproduceOptions& options) {
  options.validate();
  auto only = [&](std::vector<Artifact> all) {
    std::vector<Artifact> kept;
    for (auto& artifact : all)
      if (artifact.name == name) kept.push_back(std::move(artifact));
    return kept;
  };
  if (name == "sec4") return {sec4_statements()};
  if (name == "fig5") return {fig5_surfaces(options)};
  if (name == "fig6") return {fig6_projections(options)};
  if (name == "fig7") return {fig7_minima(options)};
  if (name == "fig3" || name == "table1") return only(fig3_and_table1(options));
  if (name == "fig8") return fig8_static_offsets(options);
  if (name == "fig9") return fig9_uncertainty(options);
  if (name == "fig10") return fig10_moving_target(options);
  if (name == "fig11") return fig11_final_information(options);
  if (name == "estimators") return {estimator_efficiency(options)};
  if (name == "info") return info_policy_comparison(options);
  std::string allowed;
  for (const auto& info : artifact_catalog()) allowed += (allowed.empty() ? "" : ", ") + info.name;
  throw InputError("artifact", name, "one of " + allowed);
}

}  // namespace standoff::paper
