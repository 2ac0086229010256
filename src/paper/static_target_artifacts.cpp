// Sec. V.A (static target, Φ = I, J₀ = 0): Fig. 8 (Eq. 33 against t̂) and Fig. 9 (ρ_max and the
// settling time to 2 m) for rigid offsets of the second aircraft.
#include <fmt/format.h>

#include <cmath>
#include <numbers>

#include "setup.hpp"
#include "standoff/error.hpp"
#include "standoff/information/history.hpp"
#include "standoff/io/run_tables.hpp"
#include "standoff/paper/artifacts.hpp"

namespace standoff::paper {
namespace {

// The paper's set-up of Sec. V.A (setup.hpp), and Fig. 9's range noise and settling threshold.
using setup::kBearingSigmaRad;
using setup::kStandoffM;
using setup::kStepS;
constexpr double kSpeedMps = setup::kNominalSpeedMps;
constexpr int kEpochs = setup::kSteps;  // t̂ up to 30 > 6π
constexpr double kFig9RangeSigmaM = 52.35;
constexpr double kSettlingThresholdM = 2.0;

struct Offset {
  std::string sweep;  // "r_hat" | "gamma_hat"
  double r_hat;
  double gamma_hat_rad;
};

std::vector<Offset> paper_offsets() {
  std::vector<Offset> offsets;
  for (double r : {0.0, 0.25, 0.5, 1.0, 2.0}) offsets.push_back({"r_hat", r, 0.0});
  for (int eighth = 0; eighth <= 4; ++eighth) {
    offsets.push_back({"gamma_hat", 0.0, eighth * std::numbers::pi / 8.0});
  }
  return offsets;
}

InformationOptions static_options() {
  InformationOptions options;
  options.model = TargetModel::static_position;
  options.step_s = kStepS;
  return options;  // no prior: J₀ = 0 (Sec. V.A)
}

nlohmann::json setup_record() {
  return {{"standoff_m", kStandoffM},
          {"speed_mps", kSpeedMps},
          {"step_s", kStepS},
          {"epochs", kEpochs},
          {"target_model", "static"},
          {"prior", "none (J_0 = 0)"},
          {"geometry",
           "aircraft 1 orbits at r_min with angular step v*T_s/r_min; aircraft 2 "
           "at r_min*(1 + r_hat), theta_1 + pi/2 + gamma_hat"}};
}

}  // namespace

SensingGeometry fixed_offset_geometry(int epochs, double standoff_m, double speed_mps,
                                      double step_s, double r_hat, double gamma_hat_rad) {
  if (!(epochs >= 1)) throw InputError("epochs", std::to_string(epochs), "must be >= 1");
  if (!(standoff_m > 0) || !std::isfinite(standoff_m))
    throw InputError("standoff_m", format_value(standoff_m), "must be finite and > 0");
  if (!(speed_mps > 0) || !std::isfinite(speed_mps))
    throw InputError("speed_mps", format_value(speed_mps), "must be finite and > 0");
  if (!(step_s > 0) || !std::isfinite(step_s))
    throw InputError("step_s", format_value(step_s), "must be finite and > 0");
  if (!(r_hat > -1.0) || !std::isfinite(r_hat))
    throw InputError("r_hat", format_value(r_hat), "must be finite and > -1");
  if (!std::isfinite(gamma_hat_rad))
    throw InputError("gamma_hat_rad", format_value(gamma_hat_rad), "must be finite");
  SensingGeometry geometry;
  geometry.range_m.resize(epochs, 2);
  geometry.bearing_rad.resize(epochs, 2);
  const double angular_step_rad = speed_mps * step_s / standoff_m;
  for (int j = 0; j < epochs; ++j) {
    const double theta1 = (j + 1) * angular_step_rad;
    geometry.range_m(j, 0) = standoff_m;
    geometry.range_m(j, 1) = standoff_m * (1.0 + r_hat);
    geometry.bearing_rad(j, 0) = theta1;
    geometry.bearing_rad(j, 1) = theta1 + std::numbers::pi / 2.0 + gamma_hat_rad;
  }
  return geometry;
}

std::vector<Artifact> fig8_static_offsets(const ReproduceOptions&) {
  Table table;
  const InformationOptions options = static_options();
  for (double sigma_hat : {0.01, 1.0, 100.0}) {
    const SensorModel sensor = SensorModel::from_sigma_hat(sigma_hat, kStandoffM, kBearingSigmaRad);
    for (const Offset& offset : paper_offsets()) {
      const SensingGeometry geometry = fixed_offset_geometry(kEpochs, kStandoffM, kSpeedMps, kStepS,
                                                             offset.r_hat, offset.gamma_hat_rad);
      const InformationHistory history =
          information_history(geometry, sensor, options, kStandoffM);  // Eq. 33
      const Table epochs = information_table(history, kStepS, kSpeedMps, kStandoffM);
      const std::size_t n = epochs.rows();
      Table part;
      part.add("sigma_hat", Table::NumberColumn(n, sigma_hat))
          .add("sweep", Table::TextColumn(n, offset.sweep))
          .add("r_hat", Table::NumberColumn(n, offset.r_hat))
          .add("gamma_hat_rad", Table::NumberColumn(n, offset.gamma_hat_rad))
          .add("k", epochs.numbers("k"))
          .add("t_hat", epochs.numbers("t_hat"))
          .add("eta_hat", epochs.numbers("eta_hat"));
      table.append(part);
    }
  }
  Artifact artifact{"fig8", std::move(table), setup_record()};
  artifact.parameters["description"] =
      "Eq. 33: eta_hat_k = det J_k / (k^2 eta_D*) against t_hat = k*T_s*v/r_min";
  artifact.parameters["sigma_hat"] = {0.01, 1.0, 100.0};
  artifact.parameters["bearing_sigma_deg"] = 1.0;
  artifact.parameters["range_sigma"] = "r_min*sigma_theta/sigma_hat";
  return {std::move(artifact)};
}

std::vector<Artifact> fig9_uncertainty(const ReproduceOptions& reproduce) {
  const InformationOptions options = static_options();
  SensorModel sensor;
  sensor.range_sigma_m = kFig9RangeSigmaM;
  sensor.bearing_sigma_rad = kBearingSigmaRad;

  Table curves;
  for (const Offset& offset : paper_offsets()) {
    const SensingGeometry geometry = fixed_offset_geometry(kEpochs, kStandoffM, kSpeedMps, kStepS,
                                                           offset.r_hat, offset.gamma_hat_rad);
    const InformationHistory history = information_history(geometry, sensor, options, kStandoffM);
    const Table epochs = information_table(history, kStepS, kSpeedMps, kStandoffM);
    const std::size_t n = epochs.rows();
    Table part;
    part.add("sweep", Table::TextColumn(n, offset.sweep))
        .add("r_hat", Table::NumberColumn(n, offset.r_hat))
        .add("gamma_hat_rad", Table::NumberColumn(n, offset.gamma_hat_rad))
        .add("k", epochs.numbers("k"))
        .add("t_s", epochs.numbers("t_s"))
        .add("t_hat", epochs.numbers("t_hat"))
        .add("rho_max_m", epochs.numbers("rho_max_m"));
    curves.append(part);
  }

  // Settling time: first epoch with ρ_max ≤ 2 m. For a static target J_k only grows, so ρ_max
  // never rises again once below the threshold. The paper's Fig. 9b is the two one-offset
  // sweeps (r̂ at γ̂ = 0, γ̂ at r̂ = 0); the combined r̂ × γ̂ grid goes beyond it.
  const int n = reproduce.settling_grid_points;
  std::vector<std::string> sweep_column;
  std::vector<double> r_column, gamma_column, settling_column, settled_column;
  auto add_point = [&](const std::string& sweep, double r_hat, double gamma_hat) {
    const SensingGeometry geometry =
        fixed_offset_geometry(kEpochs, kStandoffM, kSpeedMps, kStepS, r_hat, gamma_hat);
    const InformationHistory history = information_history(geometry, sensor, options, kStandoffM);
    double settling = std::nan("");
    for (int e = 0; e < history.epochs(); ++e) {
      if (history.rho_max_m[e] <= kSettlingThresholdM) {
        settling = history.epoch[e] * kStepS;
        break;
      }
    }
    sweep_column.push_back(sweep);
    r_column.push_back(r_hat);
    gamma_column.push_back(gamma_hat);
    settling_column.push_back(settling);
    settled_column.push_back(std::isnan(settling) ? 0.0 : 1.0);
  };
  auto r_at = [&](int i) { return 2.0 * i / (n - 1); };
  auto gamma_at = [&](int j) { return (std::numbers::pi / 2.0) * j / (n - 1); };
  for (int i = 0; i < n; ++i) add_point("r_hat", r_at(i), 0.0);
  for (int j = 0; j < n; ++j) add_point("gamma_hat", 0.0, gamma_at(j));
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) add_point("grid", r_at(i), gamma_at(j));
  Table settling;
  settling.add("sweep", sweep_column)
      .add("r_hat", r_column)
      .add("gamma_hat_rad", gamma_column)
      .add("settling_time_s", settling_column)
      .add("settled", settled_column);

  nlohmann::json record = setup_record();
  record["range_sigma_m"] = kFig9RangeSigmaM;
  record["bearing_sigma_deg"] = 1.0;
  record["sigma_hat"] = sensor.sigma_hat(kStandoffM);
  Artifact curves_artifact{"fig9", std::move(curves), record};
  curves_artifact.parameters["description"] =
      "rho_max = sqrt(largest eigenvalue of J_k^-1) against time for fixed offsets";
  Artifact settling_artifact{"fig9_settling", std::move(settling), record};
  settling_artifact.parameters["description"] =
      "settling time: first epoch (s) with rho_max <= 2 m; nan (settled = 0) if never within "
      "the horizon. sweep = r_hat (gamma_hat = 0) and gamma_hat (r_hat = 0) are the paper's "
      "Fig. 9b; sweep = grid is the combined r_hat x gamma_hat grid (beyond the paper)";
  settling_artifact.parameters["threshold_m"] = kSettlingThresholdM;
  settling_artifact.parameters["grid"] = {{"r_hat", {0.0, 2.0, n}},
                                          {"gamma_hat_rad", {0.0, std::numbers::pi / 2.0, n}}};
  return {std::move(curves_artifact), std::move(settling_artifact)};
}

}  // namespace standoff::paper
