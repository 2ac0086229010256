#pragma once
// Orbit-coordination policies (Sec. II): μ_gvf, μ_rad, μ_gvf_rad, μ_ideal, chosen by name.
#include <cmath>
#include <string>

namespace standoff {

struct PolicyParameters {
  std::string name = "gvf";              // "gvf" | "rad" | "gvf_rad" | "ideal"
  double standoff_m = 300.0;             // r_des (= r_min of Sec. III) > 0
  double separation_rad = M_PI / 2.0;    // γ_des
  double heading_gain_per_s = 1.0;       // k_a of Eq. 8 (DESIGN.md)
  double phase_gain = 0.01275;           // k_p of Eq. 9 (DESIGN.md calibration)
};

}  // namespace standoff
