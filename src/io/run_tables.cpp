#include "standoff/io/run_tables.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <numbers>

#include "standoff/error.hpp"
#include "standoff/geodesy/site.hpp"
#include "standoff/policies/policy.hpp"

namespace standoff {
Table trajectory_table(const Trajectory& trajectory, const SensorLimits& limits) {
  Table table;
  const int rows = trajectory.rows();
  std::vector<double> k(static_cast<std::size_t>(rows));
  for (int i = 0; i < rows; ++i) k[static_cast<std::size_t>(i)] = i;
  table.add("k", k).add("t_s", to_number_column(trajectory.time_s));
  for (int i = 0; i < trajectory.aircraft(); ++i) {
    const int n = i + 1;
    table.add(fmt::format("x{}_m", n), to_number_column(trajectory.x_m.col(i)))
        .add(fmt::format("y{}_m", n), to_number_column(trajectory.y_m.col(i)))
        .add(fmt::format("psi{}_rad", n), to_number_column(trajectory.heading_rad.col(i)))
        .add(fmt::format("speed{}_mps", n), to_number_column(trajectory.speed_mps.col(i)))
        .add(fmt::format("turn_rate{}_radps", n),
             to_number_column(trajectory.turn_rate_radps.col(i)))
        .add(fmt::format("placed{}", n), to_number_column(trajectory.placed.col(i).cast<double>()));
  }
  table.add("target_x_m", to_number_column(trajectory.target_x_m))
      .add("target_y_m", to_number_column(trajectory.target_y_m));
  for (int i = 0; i < trajectory.aircraft(); ++i) {
    table.add(fmt::format("r{}_m", i + 1), to_number_column(trajectory.range_m.col(i)))
        .add(fmt::format("theta{}_rad", i + 1), to_number_column(trajectory.theta_rad.col(i)));
  }
  if (trajectory.aircraft() == 2) table.add("gamma_rad", to_number_column(trajectory.gamma_rad));
  const Eigen::MatrixXd slant = trajectory.slant_range_m();
  const Eigen::Matrix<bool, Eigen::Dynamic, Eigen::Dynamic> measured = trajectory.measured(limits);
  for (int i = 0; i < trajectory.aircraft(); ++i) {
    table.add(fmt::format("slant_range{}_m", i + 1), to_number_column(slant.col(i)))
        .add(fmt::format("measured{}", i + 1), to_number_column(measured.col(i).cast<double>()));
  }
  if (trajectory.site) {
    // Geodetic positions (geodesy/site.hpp, geodetic_of_local()), shortest round-trip digits.
    const LocalFrame frame(*trajectory.site);
    const auto geodetic = [&](const Eigen::VectorXd& x, const Eigen::VectorXd& y,
                              std::string_view latitude, std::string_view longitude) {
      std::vector<double> lat(static_cast<std::size_t>(rows)), lon(lat.size());
      for (int row = 0; row < rows; ++row) {
        const GeodeticPosition g = geodetic_of_local(frame, x(row), y(row), 0.0);
        lat[static_cast<std::size_t>(row)] = g.latitude_deg;
        lon[static_cast<std::size_t>(row)] = g.longitude_deg;
      }
      table.add(std::string(latitude), lat).add(std::string(longitude), lon);
    };
    for (int i = 0; i < trajectory.aircraft(); ++i) {
      geodetic(trajectory.x_m.col(i), trajectory.y_m.col(i), fmt::format("lat{}_deg", i + 1),
               fmt::format("lon{}_deg", i + 1));
    }
    geodetic(trajectory.target_x_m, trajectory.target_y_m, "target_lat_deg", "target_lon_deg");
  }
  if (trajectory.has_terrain()) {
    for (int i = 0; i < trajectory.aircraft(); ++i) {
      table
          .add(fmt::format("height{}_m", i + 1),
               to_number_column(trajectory.terrain_aircraft_height_m.col(i)))
          .add(fmt::format("occluded{}", i + 1),
               to_number_column(trajectory.occluded.col(i).cast<double>()));
    }
    table.add("target_height_m", to_number_column(trajectory.terrain_target_height_m));
  }
  return table;
}

Table information_table(const InformationHistory& history, double step_s, double nominal_speed_mps,
                        double standoff_m) {
  std::vector<double> k, t_s, t_hat;
  for (int j = 0; j < history.epochs(); ++j) {
    const double epoch = history.epoch[j];
    k.push_back(epoch);
    t_s.push_back(epoch * step_s);
    t_hat.push_back(epoch * step_s * nominal_speed_mps / standoff_m);
  }
  Table table;
  table.add("k", k)
      .add("t_s", t_s)
      .add("t_hat", t_hat)
      .add("log_det_J", to_number_column(history.log_det))
      .add("eta_hat", to_number_column(history.eta_hat))
      .add("rho_max_m", to_number_column(history.rho_max_m))
      .add("a_position_m2", to_number_column(history.a_position_m2));
  if (history.hybrid) {
    // The noise-only ρ_max beside the bound of the scenario as given (docs/error-budget.md).
    table.add("rho_max_noise_only_m", to_number_column(history.rho_max_noise_only_m));
  }
  if (history.has_velocity) {
    table.add("a_velocity_m2ps2", to_number_column(history.a_velocity_m2ps2))
        .add("e_velocity_mps", to_number_column(history.e_velocity_mps));
  }
  if (history.position_covariance_m2.rows() == history.epochs()) {
    table.add("p_xx_m2", to_number_column(history.position_covariance_m2.col(0)))
        .add("p_xy_m2", to_number_column(history.position_covariance_m2.col(1)))
        .add("p_yy_m2", to_number_column(history.position_covariance_m2.col(2)));
  }
  return table;
}

std::vector<std::string> range_warnings(const Trajectory& trajectory, double standoff_m,
                                        double tolerance_m) {
  std::vector<std::string> messages;
  for (int i = 0; i < trajectory.aircraft(); ++i) {
    if (trajectory.rows() == 0) break;
    Eigen::Index row = 0;
    const double closest = trajectory.range_m.col(i).minCoeff(&row);
    if (comes_inside_standoff(closest + tolerance_m, standoff_m)) {
      messages.push_back(fmt::format(
          "aircraft[{}] came {:.3g} m inside the minimum standoff {} m: min range {:.2f} m at t = "
          "{} s (k = {}); the bound there is better than the standoff allows",
          i + 1, standoff_m - closest, format_value(standoff_m), closest,
          format_value(trajectory.time_s(row)), row));
    }
  }
  return messages;
}

nlohmann::json visibility_json(const Visibility& visibility) {
  nlohmann::json aircraft = nlohmann::json::array();
  for (int i = 0; i < visibility.aircraft(); ++i) {
    aircraft.push_back({{"measured_fraction", visibility.measured_fraction(i)},
                        {"in_view_epochs", visibility.in_view(i)},
                        {"beyond_max_range_epochs", visibility.beyond_max_range(i)},
                        {"outside_field_of_regard_epochs", visibility.outside_field_of_regard(i)},
                        {"expected_measured_epochs", visibility.expected_measured_epochs(i)}});
  }
  if (visibility.terrain) {
    for (int i = 0; i < visibility.aircraft(); ++i) {
      aircraft[static_cast<std::size_t>(i)]["occluded_by_terrain_epochs"] =
          visibility.occluded_by_terrain(i);
    }
  }
  return {{"epochs", visibility.epochs},
          {"detection_probability", visibility.detection_probability},
          {"team_measured_fraction", visibility.team_measured_fraction()},
          {"aircraft", aircraft}};
}

nlohmann::json flight_cost_json(std::span<const FlightCost> costs) {
  nlohmann::json aircraft = nlohmann::json::array();
  for (const FlightCost& cost : costs) {
    nlohmann::json entry = {{"duration_s", cost.duration_s},
                            {"turn_effort_rad2ps", cost.turn_effort_rad2ps},
                            {"speed_effort_mps", cost.speed_effort_mps},
                            {"turn_limit_fraction", cost.turn_limit_fraction},
                            {"min_speed_fraction", cost.min_speed_fraction},
                            {"max_speed_fraction", cost.max_speed_fraction}};
    if (cost.has_power) {
      entry["energy_j"] = cost.energy_j;
      entry["mean_power_w"] = cost.mean_power_w;
      entry["max_power_w"] = cost.max_power_w;
      entry["parasitic_energy_j"] = cost.parasitic_energy_j;
      entry["induced_energy_j"] = cost.induced_energy_j;
      entry["acceleration_energy_j"] = cost.acceleration_energy_j;
    } else {
      entry["power"] =
          "no power model ([[aircraft]] power = { mass_kg, wing_area_m2, cd0, oswald_efficiency, "
          "aspect_ratio, air_density_kgpm3, propulsive_efficiency }): effort only, no energy";
    }
    aircraft.push_back(entry);
  }
  return aircraft;
}

nlohmann::json run_summary(const Trajectory& trajectory, const InformationHistory& history) {
  nlohmann::json summary;
  constexpr double kDegreesPerRadian = 180.0 / std::numbers::pi;
  if (trajectory.aircraft() == 2 && trajectory.gamma_rad.size() > 0) {
    summary["min_gamma_deg"] = trajectory.gamma_rad.minCoeff() * kDegreesPerRadian;
    summary["max_gamma_deg"] = trajectory.gamma_rad.maxCoeff() * kDegreesPerRadian;
  }
  std::vector<double> min_range, max_range;
  for (int i = 0; i < trajectory.aircraft(); ++i) {
    min_range.push_back(trajectory.range_m.col(i).minCoeff());
    max_range.push_back(trajectory.range_m.col(i).maxCoeff());
  }
  summary["min_range_m"] = min_range;
  summary["max_range_m"] = max_range;
  summary["placed_steps"] = trajectory.placed.count();
  if (history.epochs() > 0) {
    const int last = history.epochs() - 1;
    summary["final_eta_hat"] = history.eta_hat[last];
    const double rho = history.rho_max_m[last];
    summary["final_rho_max_m"] = std::isfinite(rho) ? nlohmann::json(rho) : nlohmann::json("inf");
    summary["final_singular"] = static_cast<bool>(history.singular[last]);
  }
  return summary;
}

}  // namespace standoff
