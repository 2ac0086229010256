// Beyond the paper: the information-seeking policy μ_info (docs/info-policy.md) against the
// paper's flyable policies. Three tables:
//  - info_dominance: η̂_450 of info against the best μ_gvf and μ_gvf_rad over γ_des ∈ {0°, 5°, …,
//    180°}, for σ̂ in logspace(−2, 2, n), on the Table 1 scenario, a fast target and a crosswind;
//  - info_sensors: bearings-only and range-only pairs (the separation info settles on against the
//    90° of Sec. III) and teams of 3 and 4 against μ_gvf at 360°/N;
//  - info_ranges: the minimum horizontal range of every aircraft in every info run.
// μ_info's trajectory depends on the sensor, so it is simulated once per σ̂; the paper's policies
// are simulated once per γ_des and evaluated for every σ̂ through the information basis.
#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <numbers>

#include "setup.hpp"
#include "standoff/error.hpp"
#include "standoff/guidance/vector_field.hpp"
#include "standoff/information/basis.hpp"
#include "standoff/information/history.hpp"
#include "standoff/io/run_tables.hpp"
#include "standoff/paper/artifacts.hpp"
#include "standoff/parallel.hpp"
#include "standoff/policies/registry.hpp"
#include "standoff/simulation.hpp"

namespace standoff::paper {
namespace setup {

const std::vector<InfoCase>& dominance_cases() {
  static const std::vector<InfoCase> cases = {
      {"table1",
       "Table 1: target [10, 0] m/s, no wind, the printed initial states",
       {10.0, 0.0},
       {0.0, 0.0},
       true},
      {"fast_target",
       "fast target: [15, 0] m/s, no wind, aircraft 15-25 m/s",
       {15.0, 0.0},
       {0.0, 0.0},
       false},
      {"crosswind",
       "crosswind: target [10, 0] m/s, wind [0, -10] m/s (from the north)",
       {10.0, 0.0},
       {0.0, -10.0},
       false},
  };
  return cases;
}

// Aircraft i of N on the standoff circle at θ_i = i·spacing, with the field's heading there.
Scenario team_scenario(const InfoCase& info_case, const std::string& policy, double separation_rad,
                       int aircraft_count, double start_spacing_rad) {
  Scenario scenario;
  scenario.time.step_s = kStepS;
  scenario.time.steps = kSteps;
  scenario.target.velocity_mps = info_case.target_velocity_mps;
  scenario.wind_velocity_mps = info_case.wind_velocity_mps;
  scenario.policy.name = policy;
  scenario.policy.standoff_m = kStandoffM;
  scenario.policy.separation_rad = separation_rad;
  scenario.estimation.target_model = TargetModel::constant_velocity;
  if (info_case.table1_states && aircraft_count == 2) {
    scenario.aircraft = fig3_scenario(policy).aircraft;  // the printed initial states
    return scenario;
  }
  const Eigen::Vector2d drift = info_case.target_velocity_mps - info_case.wind_velocity_mps;
  for (int i = 0; i < aircraft_count; ++i) {
    AircraftSpec aircraft;
    const double theta = i * start_spacing_rad;
    const Eigen::Vector2d offset = kStandoffM * Eigen::Vector2d(std::cos(theta), std::sin(theta));
    aircraft.position_m = offset;
    const auto field = evaluate_field(offset, drift, aircraft.nominal_speed_mps, kStandoffM);
    if (!field) throw InfeasibleError("info set-up: the target outruns the aircraft");
    aircraft.heading_rad = field->heading_rad;
    scenario.aircraft.push_back(aircraft);
  }
  return scenario;
}

}  // namespace setup

namespace {

using setup::kBearingSigmaRad;
using setup::kDegree;
using setup::kStandoffM;
using setup::kSteps;
using setup::kStepS;
constexpr int kSeparationStepDeg = 5;

using setup::dominance_cases;
using setup::InfoCase;
using setup::team_scenario;

Eigen::VectorXd log_sigma_hats(int n) {
  Eigen::VectorXd sigma_hat(n);
  for (int i = 0; i < n; ++i) {
    sigma_hat[i] = i == 0 ? 1e-2 : i == n - 1 ? 1e2 : std::pow(10.0, -2.0 + 4.0 * i / (n - 1));
  }
  return sigma_hat;
}

// η̂ at the last epoch and the ranges of one simulated scenario (its own sensor).
struct InfoRun {
  double eta_hat = 0.0;
  Eigen::VectorXd min_range_m;  // per aircraft, rows 0..K
  double settled_separation_deg = std::numeric_limits<double>::quiet_NaN();  // 2 aircraft
  double settled_range_m = 0.0;  // mean horizontal range over the second half, both aircraft
};

InfoRun run_info(const Scenario& scenario) {
  const Trajectory trajectory = simulate(scenario);
  const InformationHistory history = scenario_information(scenario, trajectory);
  InfoRun run;
  run.eta_hat = history.eta_hat[history.eta_hat.size() - 1];
  run.min_range_m = trajectory.range_m.colwise().minCoeff().transpose();
  const int rows = trajectory.rows();
  const int half = rows / 2;
  run.settled_range_m = trajectory.range_m.bottomRows(rows - half).mean();
  if (trajectory.aircraft() == 2) {
    run.settled_separation_deg = trajectory.gamma_rad.tail(rows - half).cwiseAbs().mean() / kDegree;
  }
  return run;
}

// Per σ̂, the best η̂_450 of a paper policy over γ_des ∈ {0°, 5°, …, 180°} and that γ_des.
struct BestOf {
  Eigen::VectorXd eta_hat;
  Eigen::VectorXd separation_deg;
  Eigen::VectorXd feasible_separations;  // how many γ_des ran (an outrun target stops a run)
};

BestOf best_over_separations(const InfoCase& info_case, const std::string& policy,
                             const Eigen::VectorXd& sigma_hat) {
  BestOf best;
  best.eta_hat.setConstant(sigma_hat.size(), -std::numeric_limits<double>::infinity());
  best.separation_deg.setConstant(sigma_hat.size(), std::numeric_limits<double>::quiet_NaN());
  best.feasible_separations.setZero(sigma_hat.size());
  for (int separation_deg = 0; separation_deg <= 180; separation_deg += kSeparationStepDeg) {
    const Scenario scenario =
        team_scenario(info_case, policy, separation_deg * kDegree, 2, std::numbers::pi / 2.0);
    Trajectory trajectory;
    try {
      trajectory = simulate(scenario);
    } catch (const InfeasibleError&) {
      continue;  // e.g. the phase law asks for a speed at which the target outruns the field
    }
    const InformationBasis basis(trajectory.sensing_geometry(),
                                 scenario.estimation.information_options(kStepS));
    const Eigen::VectorXd eta =
        basis.eta_hat(basis.epochs(), sigma_hat, kStandoffM, kBearingSigmaRad);
    best.feasible_separations.array() += 1.0;
    for (Eigen::Index i = 0; i < sigma_hat.size(); ++i) {
      if (eta[i] > best.eta_hat[i]) {
        best.eta_hat[i] = eta[i];
        best.separation_deg[i] = separation_deg;
      }
    }
  }
  return best;
}

nlohmann::json info_setup_record(const ReproduceOptions& options) {
  PolicyParameters info;
  info.name = "info";
  nlohmann::json record = setup::moving_target_record();
  record["info_options"] = resolve_policy_options(info);
  record["paper_policy_options"] = resolve_policy_options(PolicyParameters{});
  record["info_sigma_points"] = options.info_sigma_points;
  record["eta_hat"] = "det J_450 / det J_450^ideal (docs/design.md normalisation of Eq. 37)";
  return record;
}

void add_range_rows(Table& ranges, const std::string& scenario, const std::string& sensor,
                    double sigma_hat, const InfoRun& run) {
  const auto count = static_cast<std::size_t>(run.min_range_m.size());
  std::vector<double> aircraft(count), range(count), margin(count);
  for (std::size_t i = 0; i < count; ++i) {
    aircraft[i] = static_cast<double>(i + 1);
    range[i] = run.min_range_m[static_cast<Eigen::Index>(i)];
    margin[i] = range[i] - kStandoffM;
  }
  Table part;
  part.add("scenario", Table::TextColumn(count, scenario))
      .add("sensor", Table::TextColumn(count, sensor))
      .add("sigma_hat", Table::NumberColumn(count, sigma_hat))
      .add("aircraft", aircraft)
      .add("min_range_m", range)
      .add("min_range_minus_standoff_m", margin);
  ranges.append(part);
}

}  // namespace

std::vector<Artifact> info_policy_comparison(const ReproduceOptions& options) {
  const Eigen::VectorXd sigma_hat = log_sigma_hats(options.info_sigma_points);
  const auto n = static_cast<std::size_t>(sigma_hat.size());
  const std::vector<InfoCase>& cases = dominance_cases();
  Table dominance, sensors, ranges;

  // Pure sensors (two aircraft, Table 1 scenario) and larger teams (evenly spaced start), each
  // against μ_gvf at the closed-form separation: 90° for two, 360°/N for N.
  struct SensorCase {
    const char* name;
    int aircraft;
    double sigma_hat;  // 0: bearings only; inf: range only
  };
  const double inf = std::numeric_limits<double>::infinity();
  const std::vector<SensorCase> sensor_cases = {
      {"bearings_only", 2, 0.0}, {"range_only", 2, inf}, {"team3", 3, 0.1}, {"team3", 3, 1.0},
      {"team3", 3, 10.0},        {"team4", 4, 0.1},      {"team4", 4, 1.0}, {"team4", 4, 10.0},
  };
  const InfoCase& table1 = cases.front();
  const auto sensor_of = [&](const SensorCase& sensor_case) {
    return std::isinf(sensor_case.sigma_hat)
               ? SensorModel(
                     SensorModel::from_sigma_hat(1.0, kStandoffM, kBearingSigmaRad).range_sigma_m,
                     inf)
               : SensorModel::from_sigma_hat(sensor_case.sigma_hat, kStandoffM, kBearingSigmaRad);
  };
  const auto sensor_separation = [](const SensorCase& sensor_case) {
    const double spacing = 2.0 * std::numbers::pi / sensor_case.aircraft;
    return sensor_case.aircraft == 2 ? std::numbers::pi / 2.0 : spacing;
  };

  // Every simulation of the comparison is an independent job, run on options.threads threads
  // and stored in its own slot; the tables are assembled afterwards in a fixed order, so they
  // do not depend on the thread count. The costly jobs (three- and four-aircraft teams) first.
  const std::size_t case_count = cases.size(), sensor_count = sensor_cases.size();
  std::vector<BestOf> best_gvf(case_count), best_gvf_rad(case_count);
  std::vector<InfoRun> info_runs(case_count * n), sensor_info(sensor_count),
      sensor_gvf(sensor_count);
  std::vector<std::function<void()>> jobs;
  // One sensor case under `policy` (info, or gvf at the closed-form separation).
  const auto sensor_run = [&](std::size_t s, const char* policy) {
    const SensorCase& sensor_case = sensor_cases[s];
    const double spacing = 2.0 * std::numbers::pi / sensor_case.aircraft;
    Scenario scenario = team_scenario(table1, policy, sensor_separation(sensor_case),
                                      sensor_case.aircraft, spacing);
    scenario.sensor = sensor_of(sensor_case);
    return run_info(scenario);
  };
  for (std::size_t s = sensor_count; s-- > 0;) {
    jobs.emplace_back([&, s] { sensor_info[s] = sensor_run(s, "info"); });
    jobs.emplace_back([&, s] { sensor_gvf[s] = sensor_run(s, "gvf"); });
  }
  for (std::size_t c = 0; c < case_count; ++c) {
    jobs.emplace_back([&, c] { best_gvf[c] = best_over_separations(cases[c], "gvf", sigma_hat); });
    jobs.emplace_back(
        [&, c] { best_gvf_rad[c] = best_over_separations(cases[c], "gvf_rad", sigma_hat); });
    for (std::size_t i = 0; i < n; ++i) {
      jobs.emplace_back([&, c, i] {
        Scenario scenario =
            team_scenario(cases[c], "info", std::numbers::pi / 2.0, 2, std::numbers::pi / 2.0);
        scenario.sensor = SensorModel::from_sigma_hat(sigma_hat[static_cast<Eigen::Index>(i)],
                                                      kStandoffM, kBearingSigmaRad);
        info_runs[c * n + i] = run_info(scenario);
      });
    }
  }
  setup::Progress progress(options, jobs.size());
  progress.message(fmt::format(
      "info: {} simulations (3 scenarios: gvf and gvf_rad over 37 separations, info at {} "
      "sigma_hat; {} sensor and team cases) on {} thread(s)",
      jobs.size(), n, sensor_count, resolve_thread_count(options.threads)));
  parallel_for(jobs.size(), options.threads, [&](std::size_t j) {
    jobs[j]();
    progress.item_done();
  });

  for (std::size_t c = 0; c < case_count; ++c) {
    const InfoCase& info_case = cases[c];
    const BestOf& gvf = best_gvf[c];
    const BestOf& gvf_rad = best_gvf_rad[c];
    std::vector<double> info_eta(n), info_min_range(n), info_separation(n);
    for (std::size_t i = 0; i < n; ++i) {
      const InfoRun& run = info_runs[c * n + i];
      info_eta[i] = run.eta_hat;
      info_min_range[i] = run.min_range_m.minCoeff();
      info_separation[i] = run.settled_separation_deg;
      add_range_rows(ranges, info_case.name, "sigma_hat", sigma_hat[static_cast<Eigen::Index>(i)],
                     run);
    }
    std::vector<double> best_paper(n), margin(n);
    std::vector<std::string> best_policy(n);
    for (std::size_t i = 0; i < n; ++i) {
      const auto e = static_cast<Eigen::Index>(i);
      const bool rad_wins = gvf_rad.eta_hat[e] > gvf.eta_hat[e];
      best_paper[i] = rad_wins ? gvf_rad.eta_hat[e] : gvf.eta_hat[e];
      best_policy[i] = rad_wins ? "gvf_rad" : "gvf";
      margin[i] = info_eta[i] - best_paper[i];
    }
    Table part;
    part.add("scenario", Table::TextColumn(n, info_case.name))
        .add("sigma_hat", to_number_column(sigma_hat))
        .add("eta_hat_info", info_eta)
        .add("eta_hat_best_gvf", to_number_column(gvf.eta_hat))
        .add("best_gvf_separation_deg", to_number_column(gvf.separation_deg))
        .add("eta_hat_best_gvf_rad", to_number_column(gvf_rad.eta_hat))
        .add("best_gvf_rad_separation_deg", to_number_column(gvf_rad.separation_deg))
        .add("gvf_feasible_separations", to_number_column(gvf.feasible_separations))
        .add("gvf_rad_feasible_separations", to_number_column(gvf_rad.feasible_separations))
        .add("best_paper_policy", best_policy)
        .add("eta_hat_best_paper", best_paper)
        .add("info_margin", margin)
        .add("info_settled_separation_deg", info_separation)
        .add("info_min_range_m", info_min_range);
    dominance.append(part);
  }

  std::vector<std::string> names, sensor_names;
  std::vector<double> aircraft_counts, sigma_column, info_eta, gvf_eta, gvf_separation,
      info_separation, closed_separation, settled_range, min_range;
  for (std::size_t s = 0; s < sensor_count; ++s) {
    const SensorCase& sensor_case = sensor_cases[s];
    const double separation = sensor_separation(sensor_case);
    const InfoRun& run = sensor_info[s];
    const InfoRun& baseline = sensor_gvf[s];
    const std::string sensor_name = sensor_case.sigma_hat == 0.0        ? "bearings_only"
                                    : std::isinf(sensor_case.sigma_hat) ? "range_only"
                                                                        : "sigma_hat";
    names.emplace_back(sensor_case.name);
    sensor_names.push_back(sensor_name);
    aircraft_counts.push_back(sensor_case.aircraft);
    sigma_column.push_back(sensor_case.sigma_hat);
    info_eta.push_back(run.eta_hat);
    gvf_eta.push_back(baseline.eta_hat);
    gvf_separation.push_back(separation / kDegree);
    info_separation.push_back(run.settled_separation_deg);
    closed_separation.push_back(
        sensor_case.aircraft == 2 ? 90.0 : std::numeric_limits<double>::quiet_NaN());
    settled_range.push_back(run.settled_range_m);
    min_range.push_back(run.min_range_m.minCoeff());
    add_range_rows(ranges, sensor_case.name, sensor_name, sensor_case.sigma_hat, run);
  }
  sensors.add("scenario", names)
      .add("sensor", sensor_names)
      .add("aircraft", aircraft_counts)
      .add("sigma_hat", sigma_column)
      .add("eta_hat_info", info_eta)
      .add("eta_hat_gvf", gvf_eta)
      .add("gvf_separation_deg", gvf_separation)
      .add("info_settled_separation_deg", info_separation)
      .add("closed_form_separation_deg", closed_separation)
      .add("info_settled_range_m", settled_range)
      .add("info_min_range_m", min_range);

  nlohmann::json record = info_setup_record(options);
  nlohmann::json case_records = nlohmann::json::array();
  for (const InfoCase& info_case : cases) {
    case_records.push_back(
        {{"name", info_case.name},
         {"description", info_case.description},
         {"target_velocity_mps",
          {info_case.target_velocity_mps.x(), info_case.target_velocity_mps.y()}},
         {"wind_velocity_mps", {info_case.wind_velocity_mps.x(), info_case.wind_velocity_mps.y()}},
         {"initial_states", info_case.table1_states
                                ? "Table 1's printed states"
                                : "on the standoff circle at 0 and 90 deg, field "
                                  "headings at the nominal speed"}});
  }
  record["scenarios"] = case_records;
  record["sigma_hat"] = {{"first", 1e-2}, {"last", 1e2}, {"points", n}, {"spacing", "log"}};
  record["paper_separations_deg"] = {{"first", 0}, {"last", 180}, {"step", kSeparationStepDeg}};
  Artifact dominance_artifact{"info_dominance", std::move(dominance), record};
  dominance_artifact.parameters["description"] =
      "info against the best gvf and gvf_rad over gamma_des in {0, 5, ..., 180} deg: eta_hat_450 "
      "against sigma_hat on three scenarios";
  nlohmann::json sensor_record = info_setup_record(options);
  sensor_record["scenario"] =
      "target [10, 0] m/s, no wind; 2 aircraft from Table 1's states, N aircraft from the standoff "
      "circle at 360/N deg spacing";
  sensor_record["settled"] = "mean |gamma| and mean range over rows 225..450";
  Artifact sensor_artifact{"info_sensors", std::move(sensors), sensor_record};
  sensor_artifact.parameters["description"] =
      "info with pure sensors (separation against the 90 deg closed form) and teams of 3 and 4 "
      "against gvf at 360/N";
  nlohmann::json range_record = info_setup_record(options);
  range_record["constraint"] = "horizontal range >= standoff_m - 1 m at every row";
  Artifact range_artifact{"info_ranges", std::move(ranges), range_record};
  range_artifact.parameters["description"] =
      "minimum horizontal range of each aircraft in every info run";
  return {std::move(dominance_artifact), std::move(sensor_artifact), std::move(range_artifact)};
}

}  // namespace standoff::paper
