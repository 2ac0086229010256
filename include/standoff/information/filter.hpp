#pragma once
// The step-wise information filter: it carries the Fisher information J_k of the target state and
// advances one epoch at a time (Sec. III, Eqs. 15–16 and 34; the posterior Cramér–Rao recursion
// with process noise):
//   predict():  J ← (Φ J⁻¹ Φᵀ + Q)⁻¹
//   update():   J ← J + Σ_i H_iᵀ R_i⁻¹ H_i   (every aircraft's measurement at this epoch)
// Memory is O(state²) whatever the number of epochs. No inverse of J is ever formed:
//  - Φ part: Ĵ = Φ⁻ᵀ J Φ⁻¹, exact (Φ⁻¹ is Eq. 34 with T_s → −T_s), exactly symmetric.
//  - Q part (only when Q ≠ 0): with Ĵ = F Fᵀ (pivoted LDLᵀ, F = Pᵀ L D^{1/2}; Ĵ may be singular)
//    and Q = G Gᵀ,  (Ĵ⁻¹ + Q)⁻¹ = F (I + Fᵀ Q F)⁻¹ Fᵀ = Y Yᵀ,  Y = F K⁻ᵀ,  K Kᵀ = I + (GᵀF)ᵀ(GᵀF),
//    positive semidefinite by construction (a Gram matrix), whatever the conditioning of Ĵ.
// This is what simulate() runs inside the closed loop when a policy needs the information, and
// what fisher_information() and the history functions run after a trajectory.
#include <Eigen/Core>
#include <span>

#include "standoff/information/criteria.hpp"
#include "standoff/information/fisher.hpp"
#include "standoff/sensing/sensor_model.hpp"

namespace standoff {

class InformationFilter {
 public:
  // J_0 = the prior of `options` (0 for the static model without prior). Validates the options.
  explicit InformationFilter(const InformationOptions& options);

  int dimension() const { return dimension_; }  // 2 or 4
  int epoch() const { return epoch_; }          // number of predict() calls so far (k)
  const InformationOptions& options() const { return options_; }

  // J ← (Φ J⁻¹ Φᵀ + Q)⁻¹, and k ← k + 1.
  void predict();
  // J ← J + M on the position block (M symmetric positive semidefinite, 2×2).
  void add_position_information(const Eigen::Matrix2d& information);
  // J ← J + Σ_i H_iᵀ R⁻¹ H_i for one measurement per pose (one per aircraft), every channel of
  // the sensor with its limits and P_d.
  void update(const SensorModel& sensor, std::span<const SensingPose> poses);
  // predict() then update().
  void step(const SensorModel& sensor, std::span<const SensingPose> poses) {
    predict();
    update(sensor, poses);
  }

  // Replaces J_k (e.g. an information from elsewhere, or a test's matrix): dimension² symmetric,
  // finite. InputError otherwise. The epoch count is kept.
  void set_information(const Eigen::MatrixXd& information);

  // J_k (dimension² copy).
  Eigen::MatrixXd information() const;
  // The criteria of J_k (criteria.hpp).
  Criteria criteria() const;

 private:
  InformationOptions options_;
  int dimension_ = 2;
  int epoch_ = 0;
  bool noise_active_ = false;
  Eigen::Matrix4d information_ = Eigen::Matrix4d::Zero();   // top-left dimension² block used
  Eigen::Matrix4d noise_factor_ = Eigen::Matrix4d::Zero();  // G with Q = G Gᵀ (top-left block)
};

}  // namespace standoff
