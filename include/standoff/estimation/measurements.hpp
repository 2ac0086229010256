#pragma once
// What the Monte Carlo study simulates: the true target and the measurements the team receives
// (docs/estimation.md, "Truth and measurements").
//
// Without process noise the aircraft fly the scenario's closed loop once (simulate(); the paper's
// policies use the true target state, Fact 1), and every run shares that path. With process
// noise each run flies its own closed loop around its own drawn target (Simulation with
// set_next_target()), as the policies' perfect state information implies. Per run:
//  - Truth. Without process noise the target is the scenario's (static, or constant velocity
//    from target.position_m/velocity_mps). With process noise the target is propagated as
//    x_{k+1} = Φ x_k + w_k, w_k ~ N(0, Q): for constant velocity the DWNA model w = Γ a with
//    a ~ N(0, σ_a² I₂), Γ = [T²/2 I₂; T I₂] (so Cov w = Q of the bound exactly); for the static
//    model a random walk w ~ N(0, σ_p² I₂). The aircraft steer on the drawn target (the run's
//    closed loop), and the posterior CRLB averages the measurement information over the runs'
//    truths and geometries (monte_carlo.hpp).
//  - Measurements at epochs k = 1..K (trajectory row k). Aircraft i measures only when the
//    target is in view (in_view(): slant range <= max_range_m and inside the field of regard,
//    from the drawn target's pose), and then with probability detection_probability (one
//    uniform per aircraft and epoch; all channels of a measurement arrive together). Each
//    measured channel (finite σ) gets independent Gaussian noise: range σ_R(s) = σ_R (s/r_ref)^p
//    at the true slant range s, bearing σ_θ (the measured bearing is wrapped to (−π, π]),
//    elevation σ_ε, range rate σ_ṙ (with the aircraft's ground velocity at the epoch).
//  - Nuisance parameters (a scenario with sensor biases or navigation errors,
//    docs/error-budget.md): per run each aircraft's bias per measured channel b ~ N(0, σ_b²) and
//    its navigation error e ~ N(0, diag(σ_h², σ_h², σ_v²)) (e = p̂ − p: navigated minus true),
//    Gauss–Markov when a correlation time is given (e_k = a e_{k−1} + w, a = exp(−T/τ),
//    Var w = σ²(1 − a²), e_0 from the stationary distribution). The sensor measures from the true
//    position p = p̂ − e and height ĥ − e_up and adds the bias; the Observation carries the
//    navigated p̂ and ĥ. Such a scenario never uses the shared nominal truth.
//  - Stream order per run, fixed so that every estimator sees the same measurements for the same
//    (seed, run): the initial-estimate draw (d normals), then per epoch the process noise (2
//    normals when active), then per aircraft one uniform and one normal per measured channel,
//    drawn whether or not the measurement arrives. With nuisance parameters: after the initial
//    estimate, per aircraft one normal per bias (measured channels with σ_b > 0, in channel
//    order) and one per navigation axis with σ > 0 (east, north, up); per epoch, before the
//    measurements, one normal per Gauss–Markov axis (aircraft order). Without them nothing is
//    drawn, so such scenarios keep their streams bit for bit.
#include <Eigen/Core>
#include <array>
#include <cstdint>
#include <memory>
#include <optional>
#include <random>
#include <span>
#include <vector>

#include "standoff/information/fisher.hpp"
#include "standoff/scenario.hpp"
#include "standoff/sensing/sensor_model.hpp"
#include "standoff/simulation.hpp"

namespace standoff {

struct Estimate;  // estimators.hpp

// One arrived measurement of one aircraft, with what the estimator knows about the aircraft.
struct Observation {
  Eigen::Vector2d aircraft_position_m{0.0, 0.0};
  double height_m = 0.0;  // Δh = h_aircraft − h_target (known)
  // The aircraft's ground velocity at the epoch (known; Simulation::ground_velocity_mps()), m/s.
  Eigen::Vector2d aircraft_velocity_mps{0.0, 0.0};
  // One entry per channel in the order of h: [slant range m, bearing rad, elevation rad, range
  // rate m/s]; a channel that is not measured is NaN.
  ChannelVector value = ChannelVector::Zero();
  int aircraft = 0;  // which aircraft (0-based): the augmented estimators' nuisance slots
};

// The estimation problem of a scenario, built once and shared (read-only) by every run.
struct EstimationProblem {
  TargetModel model = TargetModel::constant_velocity;
  int dimension = 4;  // 2 or 4
  double step_s = 1.0;
  int epochs = 0;  // K: measurement epochs 1..K
  int aircraft = 0;
  // Rows: epochs 1..K (row j is epoch j + 1); columns: aircraft. The nominal path: every run's
  // without process noise; with it, each run flies its own (closed_loop).
  Eigen::MatrixXd aircraft_x_m, aircraft_y_m, aircraft_heading_rad;
  Eigen::MatrixXd aircraft_vx_mps, aircraft_vy_mps;  // ground velocity (Trajectory's)
  Eigen::VectorXd aircraft_altitude_m;
  double target_altitude_m = 0.0;
  // With [terrain]: Δh = h_aircraft − h_target of every epoch (a terrain-following aircraft, a
  // target on the ground) and whether the terrain blocked the line of sight, rows as above, from
  // the nominal trajectory; empty without terrain. The truth of every run is the nominal one
  // (a closed loop over terrain is refused), so these are every run's.
  Eigen::MatrixXd terrain_height_m;
  Eigen::Matrix<bool, Eigen::Dynamic, Eigen::Dynamic> occluded;
  // Δh of aircraft i at epoch k (1-based) and whether the terrain hid the target from it.
  double height_m(int epoch, int aircraft_index) const {
    return terrain_height_m.size() != 0 ? terrain_height_m(epoch - 1, aircraft_index)
                                        : aircraft_altitude_m(aircraft_index) - target_altitude_m;
  }
  bool occluded_at(int epoch, int aircraft_index) const {
    return occluded.size() != 0 && occluded(epoch - 1, aircraft_index);
  }
  Eigen::Vector4d initial_state = Eigen::Vector4d::Zero();  // [x, y, ẋ, ẏ] (velocity 0: static)
  SensorModel sensor;
  InformationOptions information;  // model, T_s, prior, Q (the bound's options)
  bool has_prior = false;          // a finite P₀ (always for constant velocity)
  Eigen::Matrix4d prior_covariance = Eigen::Matrix4d::Zero();   // top-left d×d used
  Eigen::Matrix4d prior_information = Eigen::Matrix4d::Zero();  // P₀⁻¹ (top-left d×d)
  double process_noise_sigma = 0.0;  // σ_a (m/s², constant velocity) or σ_p (m, static); 0: none
  bool has_process_noise() const { return process_noise_sigma > 0.0; }
  // Without process noise the truth is the same in every run: what each aircraft would measure
  // without noise at epoch k (row (k − 1) · aircraft + i), computed once and shared by all runs
  // (the same operations as per run, so the same bits).
  struct NominalView {
    double slant_range_m = 0.0;
    double bearing_rad = 0.0;
    double elevation_rad = 0.0;
    double range_sigma_m = 0.0;  // σ_R at the true slant range
    bool visible = false;        // range > 0 and in_view()
    // h_c and σ_c(s) of the channels after the three built-in ones (range rate), from their
    // plug-ins at the truth; entries 0..2 unused.
    std::array<double, channel_count> channel_value{};
    std::array<double, channel_count> channel_sigma{};
  };
  std::vector<NominalView> nominal_view;  // empty with process noise
  // The policy plans on the estimator's estimate (info with knowledge = "estimate"): each run
  // flies its own closed loop, steered by its own estimator (MeasurementSimulator::steer()).
  bool plans_on_estimate = false;
  // With process noise or an estimate-planning policy: each run re-simulates the scenario's
  // closed loop (around its drawn target, on its own estimate).
  bool closed_loop() const { return has_process_noise() || plans_on_estimate; }
  Scenario scenario;  // the validated scenario (for the per-run closed loop)
  // Sensor biases and navigation errors (docs/error-budget.md): drawn per run by the simulator;
  // the estimators that do not estimate them ignore them.
  NuisanceModel nuisance;
  bool has_nuisance() const { return !nuisance.empty(); }

  // From a validated scenario and its simulated trajectory (the nominal path).
  static EstimationProblem from_scenario(const Scenario& scenario, const Trajectory& trajectory);
  // For a closed-loop scenario (process noise or an estimate-planning policy) without a nominal
  // path: every run flies its own. InputError when the scenario is not closed-loop.
  static EstimationProblem from_scenario(const Scenario& scenario);
};

// Whether the scenario's policy plans on an estimate of the target (Policy::plans_on_estimate():
// info with knowledge = "estimate"), so that its trajectory needs an estimator in the loop.
bool plans_on_estimate(const Scenario& scenario);

// The per-run simulation of truth and measurements (one per thread; reused across runs). It
// owns the run's random stream, so nothing random outlives a run.
class MeasurementSimulator {
 public:
  explicit MeasurementSimulator(const EstimationProblem& problem);
  ~MeasurementSimulator();
  MeasurementSimulator(const MeasurementSimulator&) = delete;
  MeasurementSimulator& operator=(const MeasurementSimulator&) = delete;
  // Starts run `run` of a study seeded with `seed` (random.hpp): truth at k = 0, a fresh
  // engine and a fresh normal distribution (its cached spare value must not cross runs), and
  // for a closed-loop problem a fresh Simulation at row 0.
  void reset(std::uint64_t seed, std::uint64_t run);
  // The initial estimate x̂₀ = x₀ + L w, P₀ = L Lᵀ (Cholesky), w ~ N(0, I_d); zero velocity
  // for the static model. Without a prior it still draws d normals (keeping the stream order)
  // and returns x₀. Call once, right after reset().
  Eigen::Vector4d draw_initial_estimate();
  // Advances the truth to epoch k (called for k = 1, 2, ... in order), then (closed loop) the
  // run's aircraft to row k steering on it, and writes the arrived measurements into `out`
  // (cleared first). May throw InfeasibleError from the closed loop.
  void advance(int k, std::vector<Observation>& out);
  // Σ_i of sensing/'s measurement_information() at the current truth, epoch k (visibility and
  // P_d included): what the posterior CRLB averages when the truth is random.
  Eigen::Matrix2d truth_information(int k) const;
  // The true state [x, y, ẋ, ẏ] at the current epoch.
  const Eigen::Vector4d& truth() const { return truth_; }
  // For an estimate-planning policy: hands the run's loop the estimator's estimate at epoch k
  // (k = 0: right after draw_initial_estimate() and the estimator's reset; then after each
  // advance(k) and the estimator's process(k)), which computes the row's commands. Mean and
  // information P⁻¹ of the estimate; while the estimator has none (measurement initialisation
  // before its first fix) the initial estimate moved at its own velocity, with zero information.
  // Does nothing for any other problem.
  void steer(const Estimate& estimate, int k);
  // The run's closed loop at its current row (nullptr without a closed loop).
  const Simulation* loop() const { return loop_.get(); }
  // The run's drawn nuisance (zero without it): bias of aircraft i on channel c, in the
  // channel's unit; navigation error e_i = p̂_i − p_i [east, north, up] at the current epoch, m.
  double bias(int i, int c) const {
    return bias_[static_cast<std::size_t>(i)][static_cast<std::size_t>(c)];
  }
  const Eigen::Vector3d& navigation_error(int i) const {
    return navigation_[static_cast<std::size_t>(i)];
  }

 private:
  double normal() { return normal_(engine_); }
  void draw_nuisance();         // the run's biases and e_0 (after the initial estimate)
  void propagate_navigation();  // e_k = a e_{k−1} + w for the Gauss–Markov axes
  // Position and heading of aircraft i at epoch k (the run's loop, else the nominal path).
  Eigen::Vector2d aircraft_position_m(int k, int i) const;
  Eigen::Vector2d aircraft_velocity_mps(int k, int i) const;  // ground velocity
  double aircraft_heading_rad(int k, int i) const;
  double uniform() { return static_cast<double>(engine_() >> 11) * 0x1.0p-53; }
  const EstimationProblem& problem_;
  std::mt19937_64 engine_;
  std::normal_distribution<double> normal_;
  Eigen::Vector4d truth_ = Eigen::Vector4d::Zero();
  Eigen::Vector4d initial_estimate_ = Eigen::Vector4d::Zero();
  TargetEstimate steering_;  // scratch of steer()
  Eigen::Matrix4d prior_factor_ = Eigen::Matrix4d::Zero();
  std::array<bool, channel_count> measured_{};
  std::array<double, channel_count> sigma_{};
  bool plugin_channels_ = false;      // a channel after the three built-in ones is measured
  std::unique_ptr<Simulation> loop_;  // closed loop only
  std::uint64_t run_ = 0;
  // Nuisance (problem.has_nuisance()): per aircraft.
  std::vector<std::array<double, channel_count>> bias_;
  std::vector<Eigen::Vector3d> navigation_;
  std::vector<Eigen::Vector3d> navigation_sigma_;  // σ per axis (0: none)
  std::vector<double> navigation_decay_;           // a = exp(−T/τ) (1: constant)
};

}  // namespace standoff
