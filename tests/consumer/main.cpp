// A tiny project that uses an installed standoff through find_package(standoff): it touches
// each layer (closed forms, scenario parsing, simulation, information, tables) so that a missing
// link dependency of the installed library shows up here.
#include <cmath>
#include <cstdio>
#include <standoff/standoff.hpp>

int main() {
  standoff::SensorModel sensor;
  sensor.range_sigma_m = 10.0;
  sensor.bearing_sigma_rad = 0.01;
  // Eq. 23 against Eq. 21 at the optimal configuration of Eq. 22.
  const auto best = standoff::optimal_configuration(300.0);
  const double direct = standoff::eta_d(best.r1_m, best.r2_m, best.gamma_rad, sensor);
  const double closed = standoff::eta_d_star(300.0, sensor);
  if (std::abs(direct - closed) > 1e-12 * closed) {
    std::printf("mismatch %.17g %.17g\n", direct, closed);
    return 1;
  }
  const standoff::Scenario scenario = standoff::parse_scenario_toml(R"(
[time]
step_s = 1.0
steps = 20
[target]
position_m = [0, 0]
velocity_mps = [5, 0]
[[aircraft]]
position_m = [300, 0]
heading_rad = 1.5
[policy]
name = "gvf"
standoff_m = 300
separation_deg = 0
)",
                                                                    "consumer");
  const standoff::Trajectory trajectory = standoff::simulate(scenario);
  const standoff::InformationHistory history = standoff::scenario_information(scenario, trajectory);
  const std::string csv = standoff::trajectory_table(trajectory).to_csv();
  if (history.epochs() != 20 || csv.empty() || !(history.eta_hat[19] > 0.0)) {
    std::printf("simulation check failed\n");
    return 1;
  }
  std::printf("standoff %s eta_d_star_ok %.6g eta_hat_20 %.4f\n", standoff::kVersion, closed,
              history.eta_hat[19]);
  return 0;
}
