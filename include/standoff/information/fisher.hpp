#pragma once
// Fisher information of range–bearing measurements over time (Sec. III, Eqs. 15–16, 34–36) and
// the posterior Cramér–Rao recursion with process noise:
//   J_k = (Φ J_{k-1}⁻¹ Φᵀ + Q)⁻¹ + Σ_i H_{k,i}ᵀ R⁻¹ H_{k,i}.
// Without Q this is J_k = Φ⁻ᵀ J_{k-1} Φ⁻¹ + M_k, computed without any inverse of J.
#include <Eigen/Core>
#include <optional>
#include <utility>
#include <vector>

#include "standoff/sensing/sensor_model.hpp"

namespace standoff {

enum class TargetModel {
  static_position,    // state [x, y], Φ = I₂
  constant_velocity,  // state [x, y, ẋ, ẏ], Φ of Eq. 34
};

// Number of target states of a model (2 or 4).
int state_dimension(TargetModel model);

// Relative geometry of every sensing epoch: row j holds epoch k = j + 1 (the target is first
// sensed at k = 1), column i aircraft i. range_m > 0 is the horizontal distance ρ; bearing_rad is
// θ_i = atan2(y_i − y_t, x_i − x_t), the polar angle of the aircraft seen from the target.
// height_m (Δh = h_aircraft − h_target) and heading_rad (the aircraft's ψ, for a field of regard)
// are optional: empty means Δh = 0 and no heading known.
struct SensingGeometry {
  SensingGeometry() = default;
  SensingGeometry(Eigen::MatrixXd range, Eigen::MatrixXd bearing, Eigen::MatrixXd height = {},
                  Eigen::MatrixXd heading = {})
      : range_m(std::move(range)),
        bearing_rad(std::move(bearing)),
        height_m(std::move(height)),
        heading_rad(std::move(heading)) {}

  Eigen::MatrixXd range_m;
  Eigen::MatrixXd bearing_rad;
  Eigen::MatrixXd height_m;     // empty or the shape of range_m
  Eigen::MatrixXd heading_rad;  // empty or the shape of range_m
  // v_a − v_t per epoch and aircraft (x and y components, m/s): empty or the shape of range_m;
  // only the channels that depend on the velocity (range rate) use them.
  Eigen::MatrixXd relative_velocity_x_mps, relative_velocity_y_mps;
  // Whether the terrain blocks the line of sight of aircraft i at row j ([terrain]): empty (none
  // blocked) or the shape of range_m; a blocked epoch is not measured (SensingPose::occluded).
  Eigen::Matrix<bool, Eigen::Dynamic, Eigen::Dynamic> occluded;
  int epochs() const { return static_cast<int>(range_m.rows()); }
  int aircraft() const { return static_cast<int>(range_m.cols()); }
  bool has_heights() const { return height_m.size() != 0; }
  bool has_headings() const { return heading_rad.size() != 0; }
  bool has_velocities() const { return relative_velocity_x_mps.size() != 0; }
  bool has_occlusion() const { return occluded.size() != 0 && occluded.any(); }
  // The pose of aircraft i at row j (Δh = 0 and ψ = 0 where the geometry has none).
  SensingPose pose(int row, int aircraft) const;
  void validate() const;  // same shapes, finite, range > 0
  // validate(), and InputError when the sensor's field of regard needs headings (or its range
  // rate the relative velocities) the geometry does not have.
  void validate_for(const SensorModel& sensor) const;
};

struct InformationOptions {
  TargetModel model = TargetModel::static_position;
  double step_s = 1.0;  // T_s of Eq. 34 (used by the constant-velocity model)
  // Prior J_0 = P_0⁻¹. Unset: the model's default — J_0 = 0 for the static model (Sec. V.A),
  // P_0 = diag(1000², 1000², 100², 100²) for the constant-velocity model (Eq. 36).
  std::optional<Eigen::MatrixXd> prior_covariance;
  // Process noise Q per step (state_dimension square, symmetric positive semidefinite).
  // Unset or zero: the deterministic recursion of the paper.
  std::optional<Eigen::MatrixXd> process_noise;

  void validate() const;                      // throws InputError naming the field
  Eigen::MatrixXd transition() const;         // Φ
  Eigen::MatrixXd prior_information() const;  // J_0 (zero matrix when there is no prior)
};

// InputError when the sensor measures a channel on the target velocity (range rate) and the
// model is the static one (which has no velocity to inform).
void check_velocity_channels(const SensorModel& sensor, TargetModel model);

// Φ of Eq. 34 (identity for the static model).
Eigen::MatrixXd transition_matrix(TargetModel model, double step_s);
// Default P_0 of Eq. 36: diag(p², p², v², v²) for the constant-velocity model.
Eigen::MatrixXd default_prior_covariance(double position_sigma_m = 1000.0,
                                         double velocity_sigma_mps = 100.0);

// J_1 … J_K for every epoch of the geometry (element j is J_{j+1}), by the direct recursion.
// Works for any number of aircraft, with or without process noise; stable for badly scaled
// problems (P_0 = diag(1000²,1000²,100²,100²) with σ_R of a few centimetres).
// Each step is InformationFilter::predict() then update() (information/filter.hpp): every
// channel of the sensor model, its limits and P_d included. No inverse of J is formed.
// Throws InputError (naming the field) for an invalid geometry, sensor or options.
std::vector<Eigen::MatrixXd> fisher_information(const SensingGeometry& geometry,
                                                const SensorModel& sensor,
                                                const InformationOptions& options);

// J_K only (no per-epoch storage).
Eigen::MatrixXd final_fisher_information(const SensingGeometry& geometry, const SensorModel& sensor,
                                         const InformationOptions& options);

// The information an "ideal" team collects: at every epoch measurement information
// (N/2)·w·I on the position, w = P_d (f_R/σ_R² + 1/(r_min² σ_θ²)) (docs/design.md: the
// normalisation of Eq. 37; f_R = (r_min/r_ref)^(−2p) for range-dependent noise, else 1; the
// ideal flies in the target's plane, so the elevation channel gives it nothing, and it always
// sees the target) — for N = 2 the two aircraft holding [r_min, r_min, π/2] (Eq. 22); for N
// aircraft evenly spaced at r_min, whose range and bearing directions sum to an isotropic matrix.
// Element j is J_{j+1}^ideal, with the same prior, model and process noise as `options`. For the
// static model without prior, det J_k^ideal = k² η_D* (Eq. 33). Domain: epochs >= 0, standoff_m
// finite and > 0. The ideal team's measurement information of one epoch, w·I₂ (as above).
Eigen::Matrix2d ideal_measurement_information(const SensorModel& sensor, double standoff_m,
                                              int aircraft = 2);

std::vector<Eigen::MatrixXd> ideal_fisher_information(int epochs, double standoff_m,
                                                      const SensorModel& sensor,
                                                      const InformationOptions& options,
                                                      int aircraft = 2);

}  // namespace standoff
