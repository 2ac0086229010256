// The paper's common set-up (Sec. II, V), the one copy the paper module's artifacts share:
// two aircraft at 20 m/s on a 300 m standoff, sampled every second for 450 s, with a 1° bearing
// noise. Internal to src/paper/ (the public scenario of Fig. 3 is paper::fig3_scenario()).
#pragma once

#include <cstddef>
#include <mutex>
#include <nlohmann/json.hpp>
#include <numbers>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "standoff/paper/artifacts.hpp"
#include "standoff/scenario.hpp"

namespace standoff::paper::setup {

// A scenario of the info comparison (info_artifacts.cpp; also the optimum's table): the target's
// and the wind's velocities, and how the team starts.
struct InfoCase {
  const char* name;
  const char* description;
  Eigen::Vector2d target_velocity_mps;
  Eigen::Vector2d wind_velocity_mps;
  bool table1_states;  // the printed initial states of Table 1 (else on the circle at 0°, 90°)
};
// Table 1, the fast target and the crosswind.
const std::vector<InfoCase>& dominance_cases();
// The case under `policy` with the paper's set-up: aircraft i of N on the standoff circle at
// θ_i = i·start_spacing with the field's heading there (Table 1: the printed initial states).
Scenario team_scenario(const InfoCase& info_case, const std::string& policy, double separation_rad,
                       int aircraft_count, double start_spacing_rad);

inline constexpr double kDegree = std::numbers::pi / 180.0;
inline constexpr double kStandoffM = 300.0;       // r_min
inline constexpr double kNominalSpeedMps = 20.0;  // the aircraft's nominal airspeed
inline constexpr double kStepS = 1.0;             // Δt
inline constexpr int kSteps = 450;                // t up to 450 s (t̂ = 30 > 6π for Sec. V.A)
inline constexpr double kBearingSigmaRad = 1.0 * kDegree;  // σ_θ

// The moving-target set-up above as the parameters record of an artifact's JSON (r_min, the
// default aircraft's speed and limits, Δt, the steps, the target model, J₀ of Eq. 36, σ_θ and
// σ_R = r_min σ_θ / σ̂); each artifact adds its own keys. Defined in moving_target_artifacts.cpp.
nlohmann::json moving_target_record();

// The progress of one artifact's computation, reported through ReproduceOptions (messages and
// the fraction done); safe to call from the worker threads of parallel_for (one call at a time).
class Progress {
 public:
  Progress(const ReproduceOptions& options, std::size_t total_items)
      : options_(options), total_(total_items) {}
  void message(const std::string& text) {
    if (!options_.progress) return;
    const std::lock_guard<std::mutex> lock(mutex_);
    options_.progress(text);
  }
  // One of the artifact's total_items items is done.
  void item_done() {
    if (!options_.fraction_done || total_ == 0) return;
    const std::lock_guard<std::mutex> lock(mutex_);
    ++done_;
    options_.fraction_done(static_cast<double>(done_) / static_cast<double>(total_));
  }

 private:
  const ReproduceOptions& options_;
  std::size_t total_;
  std::size_t done_ = 0;
  std::mutex mutex_;
};

}  // namespace standoff::paper::setup
