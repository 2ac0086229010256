// Sec. II and V.B (moving target): Fig. 3 and Table 1 (the policies' trajectories), Fig. 10
// (η̂_k against t̂) and Fig. 11 (η̂_450 against σ̂); beyond the paper, the estimators against
// the bound on the Table 1 set-up.
#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

#include "setup.hpp"
#include "standoff/error.hpp"
#include "standoff/estimation/monte_carlo.hpp"
#include "standoff/guidance/vector_field.hpp"
#include "standoff/information/basis.hpp"
#include "standoff/information/history.hpp"
#include "standoff/io/run_tables.hpp"
#include "standoff/paper/artifacts.hpp"
#include "standoff/parallel.hpp"
#include "standoff/policies/registry.hpp"
#include "standoff/simulation.hpp"

namespace standoff::paper {
namespace {

using setup::kBearingSigmaRad;
using setup::kDegree;
using setup::kNominalSpeedMps;
using setup::kStandoffM;
using setup::kSteps;
using setup::kStepS;
const std::vector<std::string> kPolicies = {"gvf", "gvf_rad", "rad"};

struct Table1Row {
  std::string policy;
  double min_gamma_deg, max_gamma_deg, max_r1_m, max_r2_m;
};

// Table 1 as printed, in the paper's row order (paper_facts.json: table1.rows).
std::vector<Table1Row> paper_table1() {
  const nlohmann::json& rows = paper_facts().at("table1").at("rows");
  std::vector<Table1Row> table;
  for (const std::string& policy : kPolicies) {
    const nlohmann::json& row = rows.at(policy);
    table.push_back({policy, row.at("min_gamma_deg").get<double>(),
                     row.at("max_gamma_deg").get<double>(), row.at("max_r1_m").get<double>(),
                     row.at("max_r2_m").get<double>()});
  }
  return table;
}

Scenario base_scenario(const std::string& policy, double separation_rad) {
  Scenario scenario;
  scenario.time.step_s = kStepS;
  scenario.time.steps = kSteps;
  scenario.target.position_m = {0.0, 0.0};
  scenario.target.velocity_mps = {10.0, 0.0};
  scenario.policy.name = policy;
  scenario.policy.standoff_m = kStandoffM;
  scenario.policy.separation_rad = separation_rad;
  scenario.estimation.target_model = TargetModel::constant_velocity;
  return scenario;
}

// Sec. V.B (docs/design.md): both aircraft on the standoff circle at θ₁ = 0, θ₂ = γ_des, with the
// vector field's headings at the nominal speed.
Scenario moving_target_scenario(const std::string& policy, double separation_rad) {
  Scenario scenario = base_scenario(policy, separation_rad);
  const Eigen::Vector2d relative_velocity =
      scenario.target.velocity_mps - scenario.wind_velocity_mps;
  for (double theta : {0.0, separation_rad}) {
    AircraftSpec aircraft;
    const Eigen::Vector2d offset = kStandoffM * Eigen::Vector2d(std::cos(theta), std::sin(theta));
    aircraft.position_m = scenario.target.position_m + offset;
    const auto field = evaluate_field(offset, relative_velocity, kNominalSpeedMps, kStandoffM);
    if (!field) throw InfeasibleError("Sec. V.B set-up: the target outruns the aircraft");
    aircraft.heading_rad = field->heading_rad;
    scenario.aircraft.push_back(aircraft);
  }
  return scenario;
}

nlohmann::json moving_setup_record() {
  // The gains every policy here runs with: the vector-field policies' defaults.
  const nlohmann::json gvf_defaults = resolve_policy_options(PolicyParameters{});
  nlohmann::json record = setup::moving_target_record();
  record["target_velocity_mps"] = {10.0, 0.0};
  record["heading_gain_per_s"] = gvf_defaults.at("heading_gain_per_s");
  record["phase_gain"] = gvf_defaults.at("phase_gain");
  record["eta_hat"] = "det J_k / det J_k^ideal (docs/design.md normalisation of Eq. 37)";
  return record;
}

}  // namespace

nlohmann::json setup::moving_target_record() {
  const AircraftSpec aircraft;  // the scenarios use the defaults: Sec. II's limits
  return {{"standoff_m", kStandoffM},
          {"nominal_speed_mps", aircraft.nominal_speed_mps},
          {"speed_limits_mps", {aircraft.limits.min_speed_mps, aircraft.limits.max_speed_mps}},
          {"turn_rate_limit_radps", aircraft.limits.turn_rate_limit_radps},
          {"step_s", kStepS},
          {"steps", kSteps},
          {"target_model", "constant_velocity"},
          {"prior_covariance", "diag(1000^2, 1000^2, 100^2, 100^2) (Eq. 36)"},
          {"bearing_sigma_deg", 1.0},
          {"range_sigma", "r_min*sigma_theta/sigma_hat"}};
}

// Fig. 3 / Table 1 (Sec. II): the printed initial states.
Scenario fig3_scenario(const std::string& policy) {
  Scenario scenario = base_scenario(policy, std::numbers::pi / 2.0);
  AircraftSpec first, second;
  first.position_m = {300.0, 0.0};
  first.heading_rad = 1.05;
  second.position_m = {0.0, 300.0};
  second.heading_rad = 3.14;
  scenario.aircraft = {first, second};
  return scenario;
}

namespace {
// The initial states of fig3_scenario() for the artifacts' JSON records.
nlohmann::json fig3_initial_states_record() {
  nlohmann::json states = nlohmann::json::array();
  for (const AircraftSpec& aircraft : fig3_scenario("gvf").aircraft) {
    states.push_back({{"position_m", {aircraft.position_m.x(), aircraft.position_m.y()}},
                      {"heading_rad", aircraft.heading_rad}});
  }
  return states;
}
}  // namespace

const nlohmann::json& paper_facts() {
  static const nlohmann::json facts = nlohmann::json::parse(
#include "paper_facts_json.inc"
  );
  return facts;
}

std::vector<Artifact> fig3_and_table1(const ReproduceOptions&) {
  Table trajectories;
  std::vector<std::string> policy_column;
  std::vector<double> min_gamma, max_gamma, max_r1, max_r2;
  std::vector<double> paper_min_gamma, paper_max_gamma, paper_max_r1, paper_max_r2;
  for (const Table1Row& paper : paper_table1()) {
    const Trajectory trajectory = simulate(fig3_scenario(paper.policy));
    const auto rows = static_cast<std::size_t>(trajectory.rows());
    std::vector<double> k(rows);
    for (std::size_t i = 0; i < rows; ++i) k[i] = static_cast<double>(i);
    Table part;
    part.add("policy", Table::TextColumn(rows, paper.policy))
        .add("k", k)
        .add("t_s", to_number_column(trajectory.time_s))
        .add("x1_m", to_number_column(trajectory.x_m.col(0)))
        .add("y1_m", to_number_column(trajectory.y_m.col(0)))
        .add("x2_m", to_number_column(trajectory.x_m.col(1)))
        .add("y2_m", to_number_column(trajectory.y_m.col(1)))
        .add("target_x_m", to_number_column(trajectory.target_x_m))
        .add("target_y_m", to_number_column(trajectory.target_y_m))
        .add("r1_m", to_number_column(trajectory.range_m.col(0)))
        .add("r2_m", to_number_column(trajectory.range_m.col(1)))
        .add("gamma_rad", to_number_column(trajectory.gamma_rad));
    trajectories.append(part);
    // Table 1 over 0–450 s including the start (docs/design.md).
    policy_column.emplace_back(paper.policy);
    min_gamma.push_back(trajectory.gamma_rad.minCoeff() / kDegree);
    max_gamma.push_back(trajectory.gamma_rad.maxCoeff() / kDegree);
    max_r1.push_back(trajectory.range_m.col(0).maxCoeff());
    max_r2.push_back(trajectory.range_m.col(1).maxCoeff());
    paper_min_gamma.push_back(paper.min_gamma_deg);
    paper_max_gamma.push_back(paper.max_gamma_deg);
    paper_max_r1.push_back(paper.max_r1_m);
    paper_max_r2.push_back(paper.max_r2_m);
  }
  nlohmann::json record = moving_setup_record();
  record["initial_states"] = fig3_initial_states_record();
  record["separation_deg"] = 90.0;
  Artifact fig3{"fig3", std::move(trajectories), record};
  fig3.parameters["description"] =
      "Fig. 3: trajectories of two aircraft tracking a target starting at the origin moving at "
      "[10, 0] m/s under gvf, gvf_rad and rad";
  Table table1;
  table1.add("policy", policy_column)
      .add("min_gamma_deg", min_gamma)
      .add("max_gamma_deg", max_gamma)
      .add("max_r1_m", max_r1)
      .add("max_r2_m", max_r2)
      .add("paper_min_gamma_deg", paper_min_gamma)
      .add("paper_max_gamma_deg", paper_max_gamma)
      .add("paper_max_r1_m", paper_max_r1)
      .add("paper_max_r2_m", paper_max_r2);
  Artifact table{"table1", std::move(table1), record};
  table.parameters["description"] =
      "Table 1: min/max phase separation and max ranges over 0-450 s including the start";
  return {std::move(fig3), std::move(table)};
}

std::vector<Artifact> fig10_moving_target(const ReproduceOptions& options) {
  const std::vector<double> sigma_hats = {1e-2, 1.0, 1e2};
  const std::vector<double> separations_deg = {0.0, 30.0, 60.0, 90.0};
  Table table;
  setup::Progress progress(options, kPolicies.size() * separations_deg.size());
  for (const std::string& policy : kPolicies) {
    for (double separation_deg : separations_deg) {
      progress.message(fmt::format("fig10: {} at separation {} deg", policy, separation_deg));
      const Scenario scenario = moving_target_scenario(policy, separation_deg * kDegree);
      const Trajectory trajectory = simulate(scenario);
      const SensingGeometry geometry = trajectory.sensing_geometry();
      const InformationOptions information = scenario.estimation.information_options(kStepS);
      for (double sigma_hat : sigma_hats) {
        const SensorModel sensor =
            SensorModel::from_sigma_hat(sigma_hat, kStandoffM, kBearingSigmaRad);
        const InformationHistory history =
            information_history(geometry, sensor, information, kStandoffM);
        const Table epochs = information_table(history, kStepS, kNominalSpeedMps, kStandoffM);
        const std::size_t n = epochs.rows();
        Table part;
        part.add("sigma_hat", Table::NumberColumn(n, sigma_hat))
            .add("policy", Table::TextColumn(n, policy))
            .add("separation_deg", Table::NumberColumn(n, separation_deg))
            .add("k", epochs.numbers("k"))
            .add("t_hat", epochs.numbers("t_hat"))
            .add("eta_hat", epochs.numbers("eta_hat"))
            .add("rho_max_m", epochs.numbers("rho_max_m"));
        table.append(part);
      }
      progress.item_done();
    }
  }
  nlohmann::json record = moving_setup_record();
  record["sigma_hat"] = sigma_hats;
  record["separation_deg"] = separations_deg;
  record["policies"] = kPolicies;
  record["initial_states"] =
      "both aircraft on the standoff circle at theta_1 = 0, theta_2 = separation, with the "
      "vector field's headings at the nominal speed";
  Artifact artifact{"fig10", std::move(table), record};
  artifact.parameters["description"] = "Fig. 10: eta_hat_k against t_hat for each policy";
  return {std::move(artifact)};
}

std::vector<Artifact> fig11_final_information(const ReproduceOptions& options) {
  const int n = options.sigma_points;
  Eigen::VectorXd sigma_hat(n);
  for (int i = 0; i < n; ++i) {
    sigma_hat[i] = i == 0 ? 1e-2 : i == n - 1 ? 1e2 : std::pow(10.0, -2.0 + 4.0 * i / (n - 1));
  }
  const std::vector<double> separations_deg = {0.0, 90.0};
  Table table;
  setup::Progress progress(options, kPolicies.size() * separations_deg.size());
  for (const std::string& policy : kPolicies) {
    for (double separation_deg : separations_deg) {
      progress.message(fmt::format("fig11: {} at separation {} deg", policy, separation_deg));
      const Scenario scenario = moving_target_scenario(policy, separation_deg * kDegree);
      const Trajectory trajectory = simulate(scenario);
      // One trajectory, every σ̂: the information basis (docs/design.md, fact 2), which holds only
      // for a policy whose trajectory does not depend on the sensor.
      if (find_policy(policy).depends_on_sensor) {
        throw InputError("policy.name", fmt::format("\"{}\"", policy),
                         "fig11 reuses one trajectory for every sigma_hat, which needs a policy "
                         "whose trajectory does not depend on the sensor");
      }
      const InformationBasis basis(trajectory.sensing_geometry(),
                                   scenario.estimation.information_options(kStepS));
      const Eigen::VectorXd eta =
          basis.eta_hat(basis.epochs(), sigma_hat, kStandoffM, kBearingSigmaRad);
      const auto rows = static_cast<std::size_t>(n);
      Table part;
      part.add("sigma_hat", to_number_column(sigma_hat))
          .add("policy", Table::TextColumn(rows, policy))
          .add("separation_deg", Table::NumberColumn(rows, separation_deg))
          .add("eta_hat", to_number_column(eta));
      table.append(part);
      progress.item_done();
    }
  }
  nlohmann::json record = moving_setup_record();
  record["sigma_hat"] = {{"first", 1e-2}, {"last", 1e2}, {"points", n}, {"spacing", "log"}};
  record["separation_deg"] = separations_deg;
  record["policies"] = kPolicies;
  record["epoch"] = kSteps;
  Artifact artifact{"fig11", std::move(table), record};
  artifact.parameters["description"] = "Fig. 11: eta_hat_450 against sigma_hat";
  return {std::move(artifact)};
}

}  // namespace standoff::paper

namespace standoff::paper {
namespace {

// "Settled": from an epoch on, RMSE_pos/√CRLB_pos stays below this plus 3 of its Monte Carlo
// standard errors (so that sampling noise of a small study does not count as a shortfall).
constexpr double kSettledRatio = 1.1;
constexpr std::uint64_t kEstimatorSeed = 1;

struct EstimatorCase {
  const char* name;  // a registered estimator
  Initialisation init;
  bool mle;  // uses ReproduceOptions::mle_runs
};

// The epochs at which the batch MLE (O(k) per solve) is solved and scored: every epoch to 50,
// then every 10th to 450 (the report's k = 10, 50 and 450 among them), 90 of 450 and a ninth of
// the cost. Up to k = 50, where a range-dominated run may still sit in a mirror solution, the
// MLE is solved exactly as at every epoch; later solves start from the solution 10 epochs back
// and stop at the same Gauss–Newton tolerance. Its settled_k is the first of these epochs, and
// its ANEES band is counted over them. The EKF rows score every epoch.
std::vector<int> mle_scored_epochs() {
  std::vector<int> epochs;
  for (int k = 1; k <= setup::kSteps; k += k < 50 ? 1 : 10) epochs.push_back(k);
  return epochs;
}

}  // namespace

Artifact estimator_efficiency(const ReproduceOptions& options) {
  const std::vector<std::string> policies = {"gvf", "gvf_rad", "rad", "ideal"};
  const std::vector<double> sigma_hats = {0.1, 1.0, 10.0};
  const std::vector<EstimatorCase> cases = {
      {"ekf", Initialisation::prior, false},
      {"ekf", Initialisation::measurements, false},
      {"mle", Initialisation::measurements, true},
  };
  std::vector<std::string> policy_column, estimator_column, init_column;
  std::vector<double> sigma_column, runs, k_final, rmse_position, rmse_position_se, crlb_position,
      position_ratio, position_ratio_se, rmse_velocity, crlb_velocity, velocity_ratio, anees,
      anees_lower, anees_upper, outside_band, diverged_final, ever_diverged, ratio_k10, ratio_k50,
      settled_k, scored;
  // The 36 Monte Carlo studies are independent: run them on options.threads threads (each
  // study on one; the MLE's, the costliest, first), store each in its slot, and assemble the
  // rows in a fixed order, so the table does not depend on the thread count.
  struct Study {
    std::string policy;
    double sigma_hat;
    EstimatorCase estimator;
  };
  std::vector<Study> studies;
  for (const std::string& policy : policies)
    for (double sigma_hat : sigma_hats)
      for (const EstimatorCase& c : cases) studies.push_back({policy, sigma_hat, c});
  std::vector<std::size_t> order(studies.size());
  for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
  std::stable_partition(order.begin(), order.end(),
                        [&](std::size_t i) { return studies[i].estimator.mle; });
  std::vector<MonteCarloResult> results(studies.size());
  setup::Progress progress(options, studies.size());
  progress.message(
      fmt::format("estimators: {} Monte Carlo studies ({} EKF runs, {} MLE runs each) "
                  "on {} thread(s)",
                  studies.size(), options.estimator_runs, options.mle_runs,
                  resolve_thread_count(options.threads)));
  parallel_for(order.size(), options.threads, [&](std::size_t j) {
    const Study& study = studies[order[j]];
    Scenario scenario = fig3_scenario(study.policy);
    scenario.sensor = SensorModel::from_sigma_hat(study.sigma_hat, kStandoffM, kBearingSigmaRad);
    MonteCarloOptions mc;
    mc.runs = study.estimator.mle ? options.mle_runs : options.estimator_runs;
    mc.seed = kEstimatorSeed;  // the same draws for every estimator: common random numbers
    mc.estimator.name = study.estimator.name;
    mc.estimator.init = study.estimator.init;
    if (study.estimator.mle) mc.evaluated_epochs = mle_scored_epochs();
    results[order[j]] = run_monte_carlo(scenario, mc);
    progress.item_done();
  });
  for (std::size_t index = 0; index < studies.size(); ++index) {
    const std::string& policy = studies[index].policy;
    const double sigma_hat = studies[index].sigma_hat;
    const EstimatorCase& c = studies[index].estimator;
    const MonteCarloResult& r = results[index];
    const long long run_count = c.mle ? options.mle_runs : options.estimator_runs;
    const Eigen::Index last = r.epoch.size() - 1;
    const Eigen::VectorXd ratio = r.rmse_position_m.cwiseQuotient(r.crlb_position_m);
    // The row of epoch k (or of the last scored epoch before it).
    const auto row_of = [&](int k) {
      Eigen::Index row = 0;
      while (row < last && r.epoch(row + 1) <= k) ++row;
      return row;
    };
    Eigen::Index settled = last + 1;
    while (settled > 0 &&
           ratio(settled - 1) <= kSettledRatio + 3.0 * r.rmse_position_se_m(settled - 1) /
                                                     r.crlb_position_m(settled - 1)) {
      --settled;
    }
    int outside = 0;
    for (Eigen::Index j = 0; j <= last; ++j) {
      outside += !(r.anees(j) >= r.anees_lower_95(j) && r.anees(j) <= r.anees_upper_95(j));
    }
    policy_column.push_back(policy);
    sigma_column.push_back(sigma_hat);
    estimator_column.emplace_back(c.name);
    init_column.emplace_back(initialisation_name(c.init));
    runs.push_back(static_cast<double>(run_count));
    k_final.push_back(r.epoch(last));
    rmse_position.push_back(r.rmse_position_m(last));
    rmse_position_se.push_back(r.rmse_position_se_m(last));
    crlb_position.push_back(r.crlb_position_m(last));
    position_ratio.push_back(ratio(last));
    position_ratio_se.push_back(r.rmse_position_se_m(last) / r.crlb_position_m(last));
    rmse_velocity.push_back(r.rmse_velocity_mps(last));
    crlb_velocity.push_back(r.crlb_velocity_mps(last));
    velocity_ratio.push_back(r.rmse_velocity_mps(last) / r.crlb_velocity_mps(last));
    anees.push_back(r.anees(last));
    anees_lower.push_back(r.anees_lower_95(last));
    anees_upper.push_back(r.anees_upper_95(last));
    outside_band.push_back(outside);
    scored.push_back(static_cast<double>(r.epoch.size()));
    diverged_final.push_back(static_cast<double>(r.runs_diverged_final));
    ever_diverged.push_back(static_cast<double>(r.runs_ever_diverged));
    ratio_k10.push_back(ratio(row_of(10)));
    ratio_k50.push_back(ratio(row_of(50)));
    settled_k.push_back(settled <= last ? static_cast<double>(r.epoch(settled))
                                        : std::numeric_limits<double>::quiet_NaN());
  }
  Table table;
  table.add("policy", policy_column)
      .add("sigma_hat", sigma_column)
      .add("estimator", estimator_column)
      .add("init", init_column)
      .add("runs", runs)
      .add("k", k_final)
      .add("rmse_position_m", rmse_position)
      .add("rmse_position_se_m", rmse_position_se)
      .add("crlb_position_m", crlb_position)
      .add("position_ratio", position_ratio)
      .add("position_ratio_se", position_ratio_se)
      .add("rmse_velocity_mps", rmse_velocity)
      .add("crlb_velocity_mps", crlb_velocity)
      .add("velocity_ratio", velocity_ratio)
      .add("anees", anees)
      .add("anees_lower_95", anees_lower)
      .add("anees_upper_95", anees_upper)
      .add("epochs_anees_outside_band", outside_band)
      .add("runs_diverged_final", diverged_final)
      .add("runs_ever_diverged", ever_diverged)
      .add("position_ratio_k10", ratio_k10)
      .add("position_ratio_k50", ratio_k50)
      .add("settled_k", settled_k)
      .add("epochs_scored", scored);
  nlohmann::json record = moving_setup_record();
  record["initial_states"] = fig3_initial_states_record();
  record["separation_deg"] = 90.0;
  record["policies"] = policies;
  record["sigma_hat"] = sigma_hats;
  record["seed"] = kEstimatorSeed;
  record["runs"] = {{"ekf", options.estimator_runs}, {"mle", options.mle_runs}};
  record["estimators"] = {
      {"ekf",
       "covariance form, Joseph update, sequential scalar channels linearised at the "
       "predicted state; init prior (x0 drawn from P0) or measurements (first fixes)"},
      {"mle",
       "Gauss-Newton with step halving over epochs 1..k, warm-started; measurement "
       "init"}};
  record["divergence"] = "position error > 5 sqrt(trace CRLB_pos,k), or not finite";
  record["epochs_scored"] = {
      {"ekf", "every epoch 1..450"},
      {"mle", "every epoch to 50, then every 10th to 450 (the MLE is solved only there)"}};
  record["settled_k"] = fmt::format(
      "first epoch from which RMSE_pos / sqrt(CRLB_pos) stays <= {} + 3 standard errors (nan: "
      "never)",
      kSettledRatio);
  record["position_ratio_se"] =
      "Monte Carlo standard error of RMSE/sqrt(CRLB) (delta method, docs/estimation.md)";
  Artifact artifact{"estimators", std::move(table), record};
  artifact.parameters["description"] =
      "Is the bound attained? EKF (prior and measurement init) and batch MLE against the CRLB "
      "on the Table 1 set-up";
  return artifact;
}

}  // namespace standoff::paper
