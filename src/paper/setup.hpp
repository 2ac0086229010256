// The paper's common set-up (Sec. II, V), the one copy the paper module's artifacts share:
// two aircraft at 20 m/s on a 300 m standoff, sampled every second for 450 s, with a 1° bearing
// noise. Internal to src/paper/ (the public scenario of Fig. 3 is paper::fig3_scenario()).
#pragma once

#include <nlohmann/json.hpp>
#include <numbers>

namespace standoff::paper::setup {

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

}  // namespace standoff::paper::setup
