#pragma once
// One function per artifact of the paper (Figs. 3, 5–11, Table 1 and the Sec. IV statements),
// each returning tables (CSV) with a JSON record of the parameters that made them.
#include <functional>
#include <nlohmann/json_fwd.hpp>
#include <string>
#include <vector>

#include "standoff/information/fisher.hpp"
#include "standoff/io/table.hpp"
#include "standoff/optimal/optimum.hpp"
#include "standoff/scenario.hpp"

namespace standoff::paper {

// Knobs of the reproduction; defaults are the paper's set-up (docs/design.md).
struct ReproduceOptions {
  int surface_points = 101;       // fig5: r̂ × γ̂ grid is surface_points²  (2 … 501)
  int curve_points = 201;         // fig6 x samples and fig7 σ̂ samples (≥ 2 … 100001)
  int sigma_points = 101;         // fig11 σ̂ samples (≥ 2 … 100001)
  int settling_grid_points = 21;  // fig9 settling grid per axis (2 … 401)
  // estimators: Monte Carlo runs per (policy, σ̂) of each EKF initialisation, and of the batch
  // MLE (O(k) per epoch, so ~50× the EKF's cost per run). Standard errors: docs/estimation.md.
  int estimator_runs = 1000;   // 10 … 1000000
  int mle_runs = 100;          // 10 … 1000000
  int info_sigma_points = 41;  // info_*: σ̂ samples of the info comparison (2 … 401)
  // Worker threads for the costly artifacts (estimators, info): 0 = the hardware's. Every
  // result is the same for any thread count (each item is computed alone and stored in order).
  int threads = 0;  // 0 … 256
  // Called with a short progress message for long computations (may be empty), and with the
  // fraction of the current artifact's work done (may be empty); one call at a time.
  std::function<void(const std::string&)> progress;
  std::function<void(double)> fraction_done;

  void validate() const;  // InputError naming the option (--surface-points, ...)
};

struct ArtifactInfo {
  std::string name;         // "fig5"
  std::string description;  // one line for --help
  // Its computation's typical CPU time at the default options (s, measured by
  // bench/reproduce_bench.cpp); only for the overall progress and time left of `reproduce`.
  double typical_cpu_s = 0.1;
};

// Sec. V.A set-up: aircraft 1 orbits a static target at r_min with angular step v T_s / r_min
// (θ₁ = k v T_s / r_min at epoch k = 1..epochs); aircraft 2 holds the rigid offset
// r₂ = r_min (1 + r̂), θ₂ = θ₁ + π/2 + γ̂ (docs/design.md). Throws InputError for r_min ≤ 0,
// speed ≤ 0, step ≤ 0, r̂ ≤ −1 or epochs < 1.
SensingGeometry fixed_offset_geometry(int epochs, double standoff_m, double speed_mps,
                                      double step_s, double r_hat, double gamma_hat_rad);

// The Fig. 3 / Table 1 scenario (Sec. II) under `policy`: aircraft at [300, 0] m heading
// 1.05 rad and [0, 300] m heading 3.14 rad, Sec. II's limits (15–25 m/s, nominal 20 m/s,
// |u₂| ≤ 0.2 rad/s), r_des = 300 m, γ_des = 90°, the target from the origin at [10, 0] m/s,
// T_s = 1 s, 450 steps, the constant-velocity model with Eq. 36's prior. The one definition of
// this scenario: examples/fig3_<policy>.toml are copies that tests/io check against it.
Scenario fig3_scenario(const std::string& policy);

// The paper's printed facts (Table 1's rows, the Sec. IV numbers, thresholds, captions): the
// project's one copy, python/standoff/paper_facts.json, compiled in.
const nlohmann::json& paper_facts();

// Every artifact, in report order.
const std::vector<ArtifactInfo>& artifact_catalog();
bool is_artifact(const std::string& name);

// Computes one artifact (some produce two tables, e.g. fig9 and fig9_settling).
// Throws InputError for an unknown name.
std::vector<Artifact> compute_artifact(const std::string& name, const ReproduceOptions& options);

// The individual artifacts.
Artifact sec4_statements();                               // crossings and threshold
Artifact fig5_surfaces(const ReproduceOptions& options);  // Eq. 28 surfaces
Artifact fig6_projections(const ReproduceOptions& options);
Artifact fig7_minima(const ReproduceOptions& options);
std::vector<Artifact> fig3_and_table1(const ReproduceOptions& options);
std::vector<Artifact> fig8_static_offsets(const ReproduceOptions& options);
std::vector<Artifact> fig9_uncertainty(const ReproduceOptions& options);
std::vector<Artifact> fig10_moving_target(const ReproduceOptions& options);
std::vector<Artifact> fig11_final_information(const ReproduceOptions& options);
// Beyond the paper: "Is the bound attained?" On the Table 1 set-up (Fig. 3's initial states) for
// each policy (gvf, gvf_rad, rad, ideal) and σ̂ ∈ {0.1, 1, 10}: the EKF (prior and measurement
// initialisation) and the batch MLE in Monte Carlo against the CRLB (estimation/), one row each:
// RMSE/√CRLB at k = 450 with its standard error, ANEES and its band, divergence, early epochs.
Artifact estimator_efficiency(const ReproduceOptions& options);
// Beyond the paper: the info policy against the best gvf / gvf_rad (docs/info-policy.md); three
// tables, info_dominance, info_sensors and info_ranges.
std::vector<Artifact> info_policy_comparison(const ReproduceOptions& options);
// Beyond the paper: each policy's criterion against the open-loop optimum (docs/optimum.md) on
// the info comparison's three scenarios (Table 1, fast target, crosswind) at σ̂ ∈ {0.1, 1, 10}:
// one row per scenario, σ̂ and policy with the gap in percent and a verdict. Not in the catalog
// of `reproduce` (nine optimisations); `standoff optimize --compare-policies` writes it.
// NotYetError without NLopt, NotConvergedError when an optimisation does not converge.
Artifact optimum_comparison(const OptimumOptions& options,
                            const std::function<void(const std::string&)>& progress = {});
// The gap of a policy's criterion to the optimum's, percent: 100 (1 − exp(policy − optimum)) for
// log det (the share of det J_opt missed), 100 (policy − optimum)/optimum for the bounds.
double optimum_gap_percent(OptimumCriterion criterion, double policy, double optimum);

}  // namespace standoff::paper
