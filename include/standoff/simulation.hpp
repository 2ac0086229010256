#pragma once
// Closed-loop simulation of a team of aircraft orbiting a target under a coordination policy
// (Sec. II, Eqs. 1–13). For the paper's policies the trajectory does not depend on the sensor
// (docs/design.md, fact 1); a policy whose definition says depends_on_sensor gets the team's
// information, advanced by an InformationFilter inside the loop.
#include <Eigen/Core>
#include <functional>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "standoff/flight_cost.hpp"
#include "standoff/information/filter.hpp"
#include "standoff/information/history.hpp"
#include "standoff/kinematics.hpp"
#include "standoff/policies/policy.hpp"
#include "standoff/scenario.hpp"

namespace standoff {

// Per aircraft, how many of the run's epochs k = 1..K the sensor saw the target and why it did
// not at the others (docs/tables.md, "Visibility"). The geometric losses partition the epochs:
// an epoch is counted beyond max range when the slant range exceeds sensor.max_range_m, else
// outside the field of regard when the target's azimuth is outside it (view_loss()). The
// detection probability P_d loses no epoch for certain; of the epochs in view it drops an
// expected (1 − P_d) share, which the bound counts as expected information P_d·HᵀR⁻¹H.
struct Visibility {
  int epochs = 0;                               // K (row 0 is not sensed)
  Eigen::VectorXi in_view;                      // per aircraft: epochs in view (range and FoR)
  Eigen::VectorXi beyond_max_range;             // per aircraft: epochs lost to sensor.max_range_m
  Eigen::VectorXi outside_field_of_regard;      // per aircraft: epochs lost to the field of regard
  Eigen::VectorXi occluded_by_terrain;          // per aircraft: epochs the terrain hid the target
  double detection_probability = 1.0;           // the sensor's P_d
  bool terrain = false;  // the scenario has [terrain] (run.json then lists occluded epochs)

  int aircraft() const { return static_cast<int>(in_view.size()); }
  // in_view / K: the fraction of epochs the target was in view (0 when K = 0).
  double measured_fraction(int aircraft) const;
  // P_d · in_view: the expected number of epochs with a measurement.
  double expected_measured_epochs(int aircraft) const;
  // min over aircraft of measured_fraction(): what `recommend --min-measured-fraction` compares
  // (the aircraft that saw the least; a team with one blind aircraft counts as blind).
  double team_measured_fraction() const;
  // Counts one epoch of aircraft `aircraft` (resized by the caller to the team).
  void count(int aircraft, ViewLoss loss);
  // A visibility of `aircraft` aircraft and no epochs, for the given P_d.
  static Visibility empty(int aircraft, double detection_probability);
};

// One warning per aircraft that had the target out of view at some epochs, saying how many it is
// expected to measure and why not the others: lost to the max range, to the field of regard, and
// (P_d < 1) the expected loss of the epochs in view to P_d; P_d alone does not warn. When no
// aircraft had the target in view at any epoch, one more says the bound is the prior alone.
// `limits` gives the values named in the words.
std::vector<std::string> visibility_warnings(const Visibility& visibility,
                                             const SensorLimits& limits);

// One row per step k = 0..steps. Commands in row k are those applied over [k, k+1]; the last
// row holds what the policy would command next (not applied). Every range is horizontal.
struct Trajectory {
  double step_s = 1.0;
  Eigen::VectorXd time_s;                                             // k T_s
  Eigen::MatrixXd x_m, y_m, heading_rad, speed_mps, turn_rate_radps;  // rows k, cols aircraft
  Eigen::Matrix<bool, Eigen::Dynamic, Eigen::Dynamic> placed;         // placed by the policy
  Eigen::VectorXd target_x_m, target_y_m;
  Eigen::MatrixXd range_m, theta_rad;  // horizontal polar position of each aircraft from the target
  // Ground velocity of each aircraft at each row (Simulation::ground_velocity_mps()) and the
  // target's, m/s: what the range rate sees (v_a − v_t). Empty unless the scenario's sensor
  // measures the range rate.
  Eigen::MatrixXd ground_vx_mps, ground_vy_mps;
  Eigen::VectorXd target_vx_mps, target_vy_mps;
  Eigen::VectorXd gamma_rad;  // wrap(θ₂ − θ₁) in (−π, π]; empty unless 2 aircraft
  Eigen::VectorXd aircraft_altitude_m;  // per aircraft (constant)
  double target_altitude_m = 0.0;
  // With [terrain]: the heights of every row (a terrain-following aircraft, a target on the
  // ground) and whether the terrain blocked each aircraft's line of sight (rows × aircraft);
  // empty otherwise, and then the constant altitudes above hold.
  Eigen::MatrixXd terrain_aircraft_height_m;
  Eigen::VectorXd terrain_target_height_m;
  Eigen::Matrix<bool, Eigen::Dynamic, Eigen::Dynamic> occluded;
  std::optional<Site> site;  // the scenario's [site] (trajectory.csv then has latitudes)

  int rows() const { return static_cast<int>(time_s.size()); }
  // Sizes time_s and the per-aircraft motion matrices (x, y, heading, speed, turn rate, range,
  // θ) for `rows` rows of `aircraft` aircraft, values unset: what every producer fills.
  void resize_motion(int rows, int aircraft);
  int aircraft() const { return static_cast<int>(x_m.cols()); }
  // Height of aircraft i above the target, Δh_i = h_i − h_t (without terrain: every row's).
  double height_m(int aircraft) const;
  // Δh of aircraft i at row k (the terrain's heights when the scenario has them).
  double height_m(int row, int aircraft) const;
  bool has_terrain() const { return occluded.size() != 0; }
  // √(r² + Δh²) per row and aircraft.
  Eigen::MatrixXd slant_range_m() const;
  // Sensing geometry of epochs k = 1..steps (row 0, the initial state, is not sensed), with the
  // heights and headings the measurement model needs.
  SensingGeometry sensing_geometry() const;
  // Whether aircraft i sees the target at row k (max range and field of regard; P_d aside).
  Eigen::Matrix<bool, Eigen::Dynamic, Eigen::Dynamic> measured(const SensorLimits& limits) const;
  // The epochs k = 1..K each aircraft saw the target, and why not at the others.
  Visibility visibility(const SensorLimits& limits) const;
};

// The closed loop, one step at a time, keeping only the current states (O(aircraft) memory).
// simulate() and simulate_summary() are loops over it.
//
//   Simulation run(scenario);
//   do { ... run.states(), run.commands(), run.placed(), run.target_position_m() ... }
//   while (run.advance());
class Simulation {
 public:
  // Validates the scenario (InputError / InfeasibleError) and computes row 0.
  explicit Simulation(const Scenario& scenario);
  ~Simulation();
  Simulation(const Simulation&) = delete;
  Simulation& operator=(const Simulation&) = delete;

  int step() const { return step_; }  // k of the current row
  int steps() const { return scenario_.time.steps; }
  double time_s() const { return step_ * scenario_.time.step_s; }
  const Scenario& scenario() const { return scenario_; }
  std::span<const AircraftState> states() const { return states_; }
  std::span<const AircraftCommand> commands() const { return commands_; }
  std::span<const bool> placed() const { return {placed_.get(), states_.size()}; }
  const Eigen::Vector2d& target_position_m() const { return context_.target_position_m; }
  // The pose of aircraft i seen from the target at the current row. Its relative velocity
  // v_a − v_t (set only when the sensor measures the range rate, else 0) uses the aircraft's ground
  // velocity at the epoch: the airspeed it flew into the row (the previous row's command; row 0:
  // its nominal speed) along its heading at the row, plus the wind.
  SensingPose pose(int aircraft) const;
  // That ground velocity of aircraft i at the current row, m/s.
  Eigen::Vector2d ground_velocity_mps(int aircraft) const;
  const Eigen::Vector2d& target_velocity_mps() const { return context_.target_velocity_mps; }
  // Heights at the current row: aircraft i's (altitude_m, above the ground below it when it
  // follows the terrain) and the target's (the ground's when on_ground, else its altitude_m).
  // A terrain query outside the loaded grid throws InputError naming terrain.elevation_file.
  double aircraft_height_m(int aircraft) const;
  double target_height_m() const;
  // The information filter inside the loop (J_k of rows 1..k), or nullptr when the policy does
  // not depend on the sensor.
  const InformationFilter* information() const { return filter_.get(); }

  // True when the policy plans on an estimate of the target (info with knowledge = "estimate",
  // Policy::plans_on_estimate()): then no row's commands (row 0 included) are computed until the
  // loop's owner calls set_target_estimate() with its estimator's estimate after that row's
  // measurements, and advance() before that throws std::logic_error. simulate() and
  // simulate_summary() have no estimator and refuse such a scenario (InputError naming
  // policy.knowledge); simulate_estimated() (estimation/monte_carlo.hpp) and the Monte Carlo
  // study fly it.
  bool needs_estimate() const { return needs_estimate_; }
  // Hands the policy the estimate at the current row and computes the row's commands (only for a
  // policy that plans on an estimate; std::logic_error otherwise).
  void set_target_estimate(const TargetEstimate& estimate);

  // Applies the current commands, moves to row k+1 and computes its commands. Returns false (and
  // does nothing) once the last row has been reached.
  bool advance();
  // Replaces the scenario's constant-velocity target for the next row and every later one: the
  // next advance() places and commands the aircraft for a target at `position_m` moving at
  // `velocity_mps` (perfect state information, as the policies assume), and the target stays
  // there until the next call. For a target drawn at random: the Monte Carlo study with process
  // noise flies each run's closed loop around that run's target (docs/estimation.md).
  void set_next_target(const Eigen::Vector2d& position_m, const Eigen::Vector2d& velocity_mps);

 private:
  void compute_row();
  double ground_m(const Eigen::Vector2d& position_m, std::string_view who) const;
  Scenario scenario_;
  const ElevationGrid* terrain_ = nullptr;
  std::unique_ptr<Policy> policy_;
  std::unique_ptr<InformationFilter> filter_;
  std::vector<AircraftState> states_;
  std::vector<AircraftCommand> commands_;
  std::vector<double> arrival_speed_mps_;  // the airspeed flown into the current row
  bool velocity_needed_ = false;           // the sensor measures the range rate
  std::vector<SensingPose> poses_;
  std::unique_ptr<bool[]> placed_;
  PolicyContext context_;
  int step_ = 0;
  bool needs_estimate_ = false;  // the policy plans on set_target_estimate()'s estimate
  bool commands_ready_ = false;  // the current row's commands are computed
  TargetEstimate estimate_;
  bool external_target_ = false;  // set_next_target() was called
  Eigen::Vector2d external_target_position_m_ = Eigen::Vector2d::Zero();
};

// Runs the scenario and stores every row. Throws InputError for an invalid scenario and
// InfeasibleError (naming the step, the speeds and the scenario keys) when the policy has no
// solution, e.g. a target with wind as fast as the aircraft's commanded speed.
Trajectory simulate(const Scenario& scenario);

// Stores the rows of a closed loop that its owner advances: records the current row, then
// another after every call of `advance` that returns true (it must move `run` by one row, e.g.
// run.advance(), or an owner's step that also hands the policy an estimate). simulate() is
// record_trajectory(run, [&] { return run.advance(); }).
Trajectory record_trajectory(const Simulation& run, const std::function<bool()>& advance);

// Per aircraft, the effort, power and energy of the trajectory's commands (flight_cost.hpp; the
// scenario's aircraft give the limits and the power models).
std::vector<FlightCost> trajectory_flight_cost(const Scenario& scenario,
                                               const Trajectory& trajectory);

// The information history of a simulated scenario (its sensor and estimation options).
InformationHistory scenario_information(const Scenario& scenario, const Trajectory& trajectory);

// What a run leaves when only its criteria are wanted: computed by streaming (simulate_summary),
// in O(aircraft + state²) memory whatever the number of steps.
struct RunSummary {
  int steps = 0;
  Criteria final_criteria;     // of J_K (with nuisance parameters: of the hybrid J_eff)
  double final_eta_hat = 0.0;  // η̂_K (noise only, the paper's definition)
  double final_log_det = 0.0;  // log det J_K (noise only)
  Criteria final_noise_only_criteria;       // of the noise-only J_K (= final_criteria without)
  bool hybrid = false;                       // the scenario has nuisance parameters
  Eigen::MatrixXd final_target_information;  // the J whose criteria are final_criteria
  Eigen::VectorXd min_range_m, max_range_m;         // per aircraft, horizontal, over rows 0..K
  Eigen::VectorXd min_range_t_s;                    // per aircraft: first time of min_range_m
  Eigen::VectorXd measured_epochs;                  // per aircraft: epochs in view
  Visibility visibility;                            // the same epochs, and why not at the others
  double min_gamma_rad = 0.0, max_gamma_rad = 0.0;  // 2 aircraft only (else 0)
  int placed_steps = 0;                             // rows in which the policy placed an aircraft
  std::vector<FlightCost> flight_cost;              // per aircraft: effort, power, energy
};

// Simulates and computes the information epoch by epoch without storing the trajectory. Its
// final criteria equal scenario_information(simulate(scenario)) at the last epoch.
RunSummary simulate_summary(const Scenario& scenario);

}  // namespace standoff
