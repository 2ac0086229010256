// The closed loop (Simulation), simulate(), simulate_summary() and the trajectory's sensing
// geometry. Scenario::validate() and EstimationOptions::information_options() live in
// scenario.cpp.
#include "standoff/simulation.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cassert>
#include <cmath>
#include <functional>
#include <limits>
#include <memory>
#include <numbers>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "standoff/error.hpp"
#include "standoff/kinematics.hpp"
#include "standoff/policies/registry.hpp"

namespace standoff {

double Trajectory::height_m(int aircraft) const {
  return aircraft_altitude_m.size() == 0 ? -target_altitude_m
                                         : aircraft_altitude_m(aircraft) - target_altitude_m;
}

double Trajectory::height_m(int row, int aircraft) const {
  if (terrain_aircraft_height_m.size() == 0) return height_m(aircraft);
  return terrain_aircraft_height_m(row, aircraft) - terrain_target_height_m(row);
}

Eigen::MatrixXd Trajectory::slant_range_m() const {
  Eigen::MatrixXd slant(range_m.rows(), range_m.cols());
  for (Eigen::Index i = 0; i < range_m.cols(); ++i) {
    for (Eigen::Index k = 0; k < range_m.rows(); ++k) {
      const double height = height_m(static_cast<int>(k), static_cast<int>(i));
      slant(k, i) = standoff::slant_range_m(SensingPose{range_m(k, i), 0.0, height, 0.0});
    }
  }
  return slant;
}

SensingGeometry Trajectory::sensing_geometry() const {
  // Epochs k = 1..steps: row 0 (the initial state) is not sensed (docs/design.md).
  SensingGeometry geometry;
  const Eigen::Index epochs = std::max<Eigen::Index>(range_m.rows() - 1, 0);
  geometry.range_m = range_m.bottomRows(epochs);
  geometry.bearing_rad = theta_rad.bottomRows(epochs);
  geometry.heading_rad = heading_rad.bottomRows(epochs);
  if (ground_vx_mps.rows() == range_m.rows() && target_vx_mps.size() == range_m.rows()) {
    geometry.relative_velocity_x_mps =
        ground_vx_mps.bottomRows(epochs).colwise() - target_vx_mps.tail(epochs);
    geometry.relative_velocity_y_mps =
        ground_vy_mps.bottomRows(epochs).colwise() - target_vy_mps.tail(epochs);
  }
  if (has_terrain()) {
    geometry.occluded = occluded.bottomRows(epochs);
    geometry.height_m.resize(epochs, aircraft());
    for (int i = 0; i < aircraft(); ++i) {
      for (Eigen::Index j = 0; j < epochs; ++j) {
        geometry.height_m(j, i) = height_m(static_cast<int>(j + 1), i);
      }
    }
    return geometry;
  }
  bool any_height = false;
  for (int i = 0; i < aircraft(); ++i) any_height = any_height || height_m(i) != 0.0;
  if (any_height) {
    geometry.height_m.resize(epochs, aircraft());
    for (int i = 0; i < aircraft(); ++i) geometry.height_m.col(i).setConstant(height_m(i));
  }
  return geometry;
}

double Visibility::measured_fraction(int aircraft) const {
  return epochs > 0 ? double(in_view(aircraft)) / double(epochs) : 0.0;
}

double Visibility::expected_measured_epochs(int aircraft) const {
  return detection_probability * double(in_view(aircraft));
}

double Visibility::team_measured_fraction() const {
  double fraction = aircraft() > 0 ? 1.0 : 0.0;
  for (int i = 0; i < aircraft(); ++i) fraction = std::min(fraction, measured_fraction(i));
  return fraction;
}

void Visibility::count(int aircraft, ViewLoss loss) {
  switch (loss) {
    case ViewLoss::none:
      ++in_view(aircraft);
      break;
    case ViewLoss::max_range:
      ++beyond_max_range(aircraft);
      break;
    case ViewLoss::field_of_regard:
      ++outside_field_of_regard(aircraft);
      break;
    case ViewLoss::terrain:
      ++occluded_by_terrain(aircraft);
      break;
  }
}

Visibility Visibility::empty(int aircraft, double detection_probability) {
  Visibility visibility;
  visibility.in_view.setZero(aircraft);
  visibility.beyond_max_range.setZero(aircraft);
  visibility.outside_field_of_regard.setZero(aircraft);
  visibility.occluded_by_terrain.setZero(aircraft);
  visibility.detection_probability = detection_probability;
  return visibility;
}

Visibility Trajectory::visibility(const SensorLimits& limits) const {
  Visibility visibility = Visibility::empty(aircraft(), limits.detection_probability);
  visibility.epochs = std::max(0, rows() - 1);
  visibility.terrain = has_terrain();
  for (int i = 0; i < aircraft(); ++i) {
    for (int k = 1; k < rows(); ++k) {  // row 0 is not sensed
      SensingPose pose{range_m(k, i), theta_rad(k, i), height_m(k, i), heading_rad(k, i)};
      pose.occluded = has_terrain() && occluded(k, i);
      visibility.count(i, view_loss(limits, pose));
    }
  }
  return visibility;
}

std::vector<std::string> visibility_warnings(const Visibility& visibility,
                                             const SensorLimits& limits) {
  std::vector<std::string> messages;
  if (visibility.epochs <= 0) return messages;
  const double probability = visibility.detection_probability;
  const auto count = [](double epochs) { return format_value(std::round(epochs * 1000) / 1000); };
  for (int i = 0; i < visibility.aircraft(); ++i) {
    // P_d alone does not warn: the user set it, the headline states it, and the bound counts its
    // expected loss; a limit that hides the target is what goes unnoticed.
    if (visibility.in_view(i) >= visibility.epochs) continue;
    const double expected = visibility.expected_measured_epochs(i);
    std::vector<std::string> causes;
    if (visibility.beyond_max_range(i) > 0) {
      causes.push_back(fmt::format("{} to the max range (slant range > sensor.max_range_m = {} m)",
                                   visibility.beyond_max_range(i),
                                   format_value(limits.max_range_m)));
    }
    if (visibility.outside_field_of_regard(i) > 0 && limits.field_of_regard_rad) {
      constexpr double kDegree = 180.0 / std::numbers::pi;
      causes.push_back(fmt::format(
          "{} to the field of regard (sensor.field_of_regard_deg = [{}, {}])",
          visibility.outside_field_of_regard(i),
          format_value((*limits.field_of_regard_rad)[0] * kDegree),
          format_value((*limits.field_of_regard_rad)[1] * kDegree)));
    }
    if (visibility.occluded_by_terrain.size() != 0 && visibility.occluded_by_terrain(i) > 0) {
      causes.push_back(fmt::format("{} to the terrain (the line of sight crosses the ground of "
                                   "terrain.elevation_file)",
                                   visibility.occluded_by_terrain(i)));
    }
    if (probability < 1.0 && visibility.in_view(i) > 0) {
      causes.push_back(fmt::format(
          "an expected {} of the {} in view to the detection probability "
          "(sensor.detection_probability = {})",
          count((1.0 - probability) * visibility.in_view(i)), visibility.in_view(i),
          format_value(probability)));
    }
    std::string why;
    for (const std::string& cause : causes) why += (why.empty() ? "" : ", ") + cause;
    messages.push_back(fmt::format(
        "aircraft[{}] {} the target at {:.3g} % of the {} epochs ({} of {}): lost {}; the bound "
        "has no information from it while the target is out of view",
        i + 1, probability < 1.0 ? "is expected to measure" : "measured",
        100.0 * expected / visibility.epochs, visibility.epochs, count(expected),
        visibility.epochs, why));
  }
  if (visibility.aircraft() > 0 && visibility.in_view.sum() == 0) {
    messages.push_back(fmt::format(
        "no aircraft had the target in view at any of the {} epochs: the team measured nothing "
        "and the bound is the prior alone (a blind sensor; check {} against the geometry)",
        visibility.epochs,
        visibility.terrain
            ? "sensor.max_range_m, sensor.field_of_regard_deg and the terrain"
            : "sensor.max_range_m and sensor.field_of_regard_deg"));
  }
  return messages;
}

Eigen::Matrix<bool, Eigen::Dynamic, Eigen::Dynamic> Trajectory::measured(
    const SensorLimits& limits) const {
  Eigen::Matrix<bool, Eigen::Dynamic, Eigen::Dynamic> seen(range_m.rows(), range_m.cols());
  for (Eigen::Index i = 0; i < range_m.cols(); ++i) {
    for (Eigen::Index k = 0; k < range_m.rows(); ++k) {
      SensingPose pose{range_m(k, i), theta_rad(k, i),
                       height_m(static_cast<int>(k), static_cast<int>(i)), heading_rad(k, i)};
      pose.occluded = has_terrain() && occluded(k, i);
      // Row 0 is not sensed (the first measurement is at k = 1).
      seen(k, i) = k > 0 && in_view(limits, pose);
    }
  }
  return seen;
}

// ---- the closed loop ----------------------------------------------------------------------------

Simulation::Simulation(const Scenario& scenario) : scenario_(scenario) {
  scenario_.validate();
  if (scenario_.terrain && !scenario_.terrain->grid) {
    throw InputError("terrain.elevation_file", scenario_.terrain->elevation_file,
                     "has not been loaded: read the scenario with the scenario readers, or set "
                     "terrain.grid from load_elevation()");
  }
  const int count = static_cast<int>(scenario_.aircraft.size());
  policy_ = make_policy(scenario_.policy, scenario_.time.step_s, count);
  if (find_policy(scenario_.policy.name).depends_on_sensor) {
    filter_ = std::make_unique<InformationFilter>(scenario_.information_options());
  }
  states_.resize(static_cast<std::size_t>(count));
  arrival_speed_mps_.resize(static_cast<std::size_t>(count));
  velocity_needed_ = scenario_.sensor.measures_velocity();
  for (int i = 0; i < count; ++i) {
    states_[i].position_m = scenario_.aircraft[i].position_m;
    states_[i].heading_rad = wrap_angle_rad(scenario_.aircraft[i].heading_rad);
    arrival_speed_mps_[static_cast<std::size_t>(i)] = scenario_.aircraft[i].nominal_speed_mps;
  }
  commands_.resize(states_.size());
  poses_.resize(states_.size());
  placed_.reset(new bool[states_.size()]);
  context_.step_s = scenario_.time.step_s;
  context_.target_velocity_mps = scenario_.target.velocity_mps;
  context_.wind_velocity_mps = scenario_.wind_velocity_mps;
  context_.aircraft = scenario_.aircraft;
  context_.sensor = &scenario_.sensor;
  context_.target_altitude_m = scenario_.target.altitude_m;
  terrain_ = scenario_.elevation();
  context_.terrain = terrain_;
  context_.target_on_ground = scenario_.target.on_ground;
  context_.information = filter_.get();
  needs_estimate_ = policy_->plans_on_estimate();
  step_ = 0;
  compute_row();
}

Simulation::~Simulation() = default;

double Simulation::ground_m(const Eigen::Vector2d& position_m, std::string_view who) const {
  const double ground = terrain_->height_m(position_m.x(), position_m.y());
  if (std::isnan(ground)) {
    const LocalArea area = terrain_->area();
    throw InputError(
        "terrain.elevation_file", scenario_.terrain->elevation_file,
        fmt::format("{} reached local ({:.0f}, {:.0f}) m at t = {} s, outside the elevation "
                    "grid loaded for the run (x in [{:.0f}, {:.0f}] m, y in [{:.0f}, {:.0f}] m): "
                    "the run left the area Scenario::terrain_area() predicted; shorten "
                    "time.steps or move the starts closer to the target",
                    who, position_m.x(), position_m.y(), format_value(time_s()), area.x_min_m,
                    area.x_max_m, area.y_min_m, area.y_max_m));
  }
  return ground;
}

double Simulation::aircraft_height_m(int aircraft) const {
  const AircraftSpec& spec = scenario_.aircraft[static_cast<std::size_t>(aircraft)];
  if (spec.altitude_reference == AltitudeReference::site) return spec.altitude_m;
  return spec.altitude_m +
         ground_m(states_[static_cast<std::size_t>(aircraft)].position_m,
                  fmt::format("aircraft[{}]", aircraft + 1));
}

double Simulation::target_height_m() const {
  if (!scenario_.target.on_ground) return scenario_.target.altitude_m;
  return ground_m(context_.target_position_m, "the target");
}

SensingPose Simulation::pose(int aircraft) const {
  const AircraftState& state = states_[static_cast<std::size_t>(aircraft)];
  const Eigen::Vector2d relative = state.position_m - context_.target_position_m;
  SensingPose pose;
  pose.range_m = relative.norm();
  pose.bearing_rad = std::atan2(relative.y(), relative.x());
  if (terrain_ != nullptr) {
    const double sensor_height_m = aircraft_height_m(aircraft);
    const double target_height = target_height_m();
    // The aircraft's own ground is checked too: the segment's ends must lie on the grid.
    ground_m(state.position_m, fmt::format("aircraft[{}]", aircraft + 1));
    pose.height_m = sensor_height_m - target_height;
    pose.occluded = !terrain_->line_of_sight(
        Eigen::Vector3d(state.position_m.x(), state.position_m.y(), sensor_height_m),
        Eigen::Vector3d(context_.target_position_m.x(), context_.target_position_m.y(),
                        target_height));
  } else {
    pose.height_m = scenario_.aircraft[static_cast<std::size_t>(aircraft)].altitude_m -
                    scenario_.target.altitude_m;
  }
  pose.heading_rad = state.heading_rad;
  // Only a channel on the velocity (range rate) reads it: no trigonometry for the others.
  if (velocity_needed_) {
    pose.relative_velocity_mps = ground_velocity_mps(aircraft) - context_.target_velocity_mps;
  }
  return pose;
}

Eigen::Vector2d Simulation::ground_velocity_mps(int aircraft) const {
  const AircraftState& state = states_[static_cast<std::size_t>(aircraft)];
  return arrival_speed_mps_[static_cast<std::size_t>(aircraft)] *
             Eigen::Vector2d(std::cos(state.heading_rad), std::sin(state.heading_rad)) +
         context_.wind_velocity_mps;
}

void Simulation::compute_row() {
  context_.step = step_;
  // The target moves at constant velocity, p_t(k) = p_t(0) + k T_s v_t, unless the caller moves
  // it (set_next_target()).
  context_.target_position_m =
      external_target_
          ? external_target_position_m_
          : Eigen::Vector2d(scenario_.target.position_m +
                            (step_ * scenario_.time.step_s) * scenario_.target.velocity_mps);
  const std::size_t count = states_.size();
  std::fill(placed_.get(), placed_.get() + count, false);
  policy_->place(context_, states_, std::span<bool>(placed_.get(), count));
  if (filter_ && step_ > 0) {
    // The measurements of row k (after placement), so that the policy commands from J_k.
    for (std::size_t i = 0; i < count; ++i) poses_[i] = pose(static_cast<int>(i));
    filter_->step(scenario_.sensor, poses_);
  }
  commands_ready_ = false;
  if (needs_estimate_) return;  // set_target_estimate() computes the commands
  policy_->command(context_, states_, commands_);
  commands_ready_ = true;
  for (std::size_t i = 0; i < count; ++i) {
    assert(states_[i].position_m.allFinite() && std::isfinite(states_[i].heading_rad));
    assert(std::isfinite(commands_[i].speed_mps) && std::isfinite(commands_[i].turn_rate_radps));
  }
}

void Simulation::set_target_estimate(const TargetEstimate& estimate) {
  if (!needs_estimate_) {
    throw std::logic_error(
        "Simulation::set_target_estimate: the policy does not plan on an "
        "estimate");
  }
  estimate_ = estimate;
  context_.estimate = &estimate_;
  policy_->command(context_, states_, commands_);
  commands_ready_ = true;
}

bool Simulation::advance() {
  if (step_ >= scenario_.time.steps) return false;  // the last row's commands are not applied
  if (!commands_ready_) {
    throw std::logic_error(
        "Simulation::advance: the row's commands wait for "
        "set_target_estimate() (the policy plans on an estimate)");
  }
  for (std::size_t i = 0; i < states_.size(); ++i) {
    states_[i] =
        propagate(states_[i], commands_[i], scenario_.wind_velocity_mps, scenario_.time.step_s);
    arrival_speed_mps_[i] = commands_[i].speed_mps;
  }
  ++step_;
  compute_row();
  return true;
}

void Simulation::set_next_target(const Eigen::Vector2d& position_m,
                                 const Eigen::Vector2d& velocity_mps) {
  external_target_ = true;
  external_target_position_m_ = position_m;
  context_.target_velocity_mps = velocity_mps;
}

// ---- stored and streamed runs -------------------------------------------------------------------

namespace {

// simulate() and simulate_summary() have no estimator to close the loop of a policy that plans
// on an estimate.
void refuse_estimate_loop(const Simulation& run) {
  if (!run.needs_estimate()) return;
  throw InputError(
      "policy.knowledge", "\"estimate\"",
      "plans on an estimator in the loop, which this run has not: fly it with "
      "standoff simulate (one realisation, --seed), standoff montecarlo, "
      "simulate_estimated() in C++ or standoff.simulate(scenario, seed=...) in Python");
}

}  // namespace

Trajectory simulate(const Scenario& scenario) {
  Simulation run(scenario);
  refuse_estimate_loop(run);
  return record_trajectory(run, [&run] { return run.advance(); });
}

void Trajectory::resize_motion(int row_count, int aircraft_count) {
  time_s.resize(row_count);
  for (Eigen::MatrixXd* matrix :
       {&x_m, &y_m, &heading_rad, &speed_mps, &turn_rate_radps, &range_m, &theta_rad}) {
    matrix->resize(row_count, aircraft_count);
  }
}

Trajectory record_trajectory(const Simulation& run, const std::function<bool()>& advance) {
  const Scenario& scenario = run.scenario();
  const int count = static_cast<int>(scenario.aircraft.size());
  const int rows = scenario.time.steps + 1;

  Trajectory trajectory;
  trajectory.step_s = scenario.time.step_s;
  trajectory.resize_motion(rows, count);
  // The velocities only for a sensor that measures the range rate (they cost a sine and a
  // cosine per row and aircraft).
  const bool velocities = scenario.sensor.measures_velocity();
  if (velocities) {
    trajectory.ground_vx_mps.resize(rows, count);
    trajectory.ground_vy_mps.resize(rows, count);
    trajectory.target_vx_mps.resize(rows);
    trajectory.target_vy_mps.resize(rows);
  }
  trajectory.placed.setConstant(rows, count, false);
  trajectory.target_x_m.resize(rows);
  trajectory.target_y_m.resize(rows);
  if (count == 2) trajectory.gamma_rad.resize(rows);
  trajectory.aircraft_altitude_m.resize(count);
  for (int i = 0; i < count; ++i)
    trajectory.aircraft_altitude_m(i) = scenario.aircraft[i].altitude_m;
  trajectory.target_altitude_m = scenario.target.altitude_m;
  trajectory.site = scenario.site;
  const bool terrain = scenario.elevation() != nullptr;
  if (terrain) {
    trajectory.terrain_aircraft_height_m.resize(rows, count);
    trajectory.terrain_target_height_m.resize(rows);
    trajectory.occluded.setConstant(rows, count, false);
  }

  do {
    const int k = run.step();
    trajectory.time_s(k) = run.time_s();
    trajectory.target_x_m(k) = run.target_position_m().x();
    trajectory.target_y_m(k) = run.target_position_m().y();
    if (velocities) {
      trajectory.target_vx_mps(k) = run.target_velocity_mps().x();
      trajectory.target_vy_mps(k) = run.target_velocity_mps().y();
    }
    const std::span<const AircraftState> states = run.states();
    const std::span<const AircraftCommand> commands = run.commands();
    const std::span<const bool> placed = run.placed();
    for (int i = 0; i < count; ++i) {
      const AircraftState& state = states[i];
      trajectory.x_m(k, i) = state.position_m.x();
      trajectory.y_m(k, i) = state.position_m.y();
      trajectory.heading_rad(k, i) = state.heading_rad;
      trajectory.speed_mps(k, i) = commands[i].speed_mps;
      trajectory.turn_rate_radps(k, i) = commands[i].turn_rate_radps;
      trajectory.placed(k, i) = placed[i];
      const Eigen::Vector2d relative = state.position_m - run.target_position_m();
      trajectory.range_m(k, i) = relative.norm();
      trajectory.theta_rad(k, i) = std::atan2(relative.y(), relative.x());
      if (terrain) {
        trajectory.terrain_aircraft_height_m(k, i) = run.aircraft_height_m(i);
        trajectory.occluded(k, i) = run.pose(i).occluded;
      }
      if (velocities) {
        const Eigen::Vector2d ground_velocity = run.ground_velocity_mps(i);
        trajectory.ground_vx_mps(k, i) = ground_velocity.x();
        trajectory.ground_vy_mps(k, i) = ground_velocity.y();
      }
    }
    if (terrain) trajectory.terrain_target_height_m(k) = run.target_height_m();
    if (count == 2) {
      trajectory.gamma_rad(k) =
          wrap_angle_rad(trajectory.theta_rad(k, 1) - trajectory.theta_rad(k, 0));
    }
  } while (advance());
  return trajectory;
}

InformationHistory scenario_information(const Scenario& scenario, const Trajectory& trajectory) {
  return information_history(trajectory.sensing_geometry(), scenario.sensor,
                             scenario.information_options(), scenario.policy.standoff_m,
                             scenario.nuisance);
}

std::vector<FlightCost> trajectory_flight_cost(const Scenario& scenario,
                                               const Trajectory& trajectory) {
  return flight_costs(scenario.aircraft, trajectory.speed_mps, trajectory.turn_rate_radps,
                      trajectory.step_s);
}

RunSummary simulate_summary(const Scenario& scenario) {
  Simulation run(scenario);
  refuse_estimate_loop(run);
  const int count = static_cast<int>(scenario.aircraft.size());
  const InformationOptions options = scenario.information_options();
  InformationFilter team(options);
  InformationFilter ideal(options);
  // The bound of the scenario as given when it has nuisance parameters (η̂ stays noise-only).
  std::optional<HybridInformationFilter> hybrid;
  if (!scenario.nuisance.empty()) hybrid.emplace(options, scenario.sensor, scenario.nuisance, count);
  const Eigen::Matrix2d ideal_measurement =
      ideal_measurement_information(scenario.sensor, scenario.policy.standoff_m, count);
  RunSummary summary;
  summary.steps = scenario.time.steps;
  summary.min_range_m.setConstant(count, std::numeric_limits<double>::infinity());
  summary.max_range_m.setConstant(count, 0.0);
  summary.min_range_t_s.setZero(count);
  summary.measured_epochs.setZero(count);
  summary.visibility = Visibility::empty(count, scenario.sensor.limits.detection_probability);
  summary.visibility.epochs = scenario.time.steps;
  summary.visibility.terrain = scenario.elevation() != nullptr;
  summary.min_gamma_rad = std::numeric_limits<double>::infinity();
  summary.max_gamma_rad = -std::numeric_limits<double>::infinity();
  std::vector<SensingPose> poses(static_cast<std::size_t>(count));
  FlightCostAccumulator flight_cost(scenario.aircraft, scenario.time.step_s);
  do {
    if (run.step() < run.steps()) flight_cost.add(run.commands());  // the last row's is not flown
    for (int i = 0; i < count; ++i) {
      poses[static_cast<std::size_t>(i)] = run.pose(i);
      const double range = poses[static_cast<std::size_t>(i)].range_m;
      if (range < summary.min_range_m(i)) {
        summary.min_range_m(i) = range;
        summary.min_range_t_s(i) = run.time_s();
      }
      summary.max_range_m(i) = std::max(summary.max_range_m(i), range);
      if (run.placed()[static_cast<std::size_t>(i)]) ++summary.placed_steps;
    }
    if (count == 2) {
      const double gamma = wrap_angle_rad(poses[1].bearing_rad - poses[0].bearing_rad);
      summary.min_gamma_rad = std::min(summary.min_gamma_rad, gamma);
      summary.max_gamma_rad = std::max(summary.max_gamma_rad, gamma);
    }
    if (run.step() > 0) {
      for (int i = 0; i < count; ++i) {
        const ViewLoss loss = view_loss(scenario.sensor.limits, poses[static_cast<std::size_t>(i)]);
        summary.visibility.count(i, loss);
        if (loss == ViewLoss::none) summary.measured_epochs(i) += 1.0;
      }
      team.step(scenario.sensor, poses);
      if (hybrid) hybrid->step(scenario.sensor, poses);
      ideal.predict();
      ideal.add_position_information(ideal_measurement);
    }
  } while (run.advance());
  if (count != 2) summary.min_gamma_rad = summary.max_gamma_rad = 0.0;
  summary.flight_cost = flight_cost.result();
  summary.final_criteria = team.criteria();
  summary.final_log_det = summary.final_criteria.log_det;
  summary.final_noise_only_criteria = summary.final_criteria;
  summary.hybrid = hybrid.has_value();
  if (hybrid) {
    summary.final_criteria = hybrid->criteria();
    summary.final_target_information = hybrid->target_information();
  } else {
    summary.final_target_information = team.information();
  }
  summary.final_eta_hat =
      summary.final_criteria.singular
          ? 0.0
          : std::exp(summary.final_criteria.log_det - log_determinant(ideal.information()));
  return summary;
}

}  // namespace standoff
