// A tiny project that uses an installed standoff through find_package(standoff).
#include <standoff/standoff.hpp>

#include <cmath>
#include <cstdio>

int main() {
  standoff::RangeBearingSensor sensor;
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
  std::printf("standoff %s eta_d_star_ok %.6g\n", standoff::kVersion, closed);
  return 0;
}
