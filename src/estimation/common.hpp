#pragma once
// Internal helpers shared by the estimators (not installed).
#include <Eigen/Core>
#include <array>
#include <cmath>
#include <memory>

#include "standoff/estimation/estimators.hpp"
#include "standoff/kinematics.hpp"

namespace standoff::detail {

// The noise of each channel as the estimators model it: σ_R(ŝ) = σ_R (ŝ/r_ref)^p at the
// *estimated* slant range ŝ (the truth is not known to an estimator), σ_θ, σ_ε.
struct ChannelNoise {
  explicit ChannelNoise(const SensorModel& sensor)
      : sigma{sensor.range_sigma_m, sensor.bearing_sigma_rad, sensor.elevation_sigma_rad},
        exponent(sensor.limits.range_sigma_exponent),
        reference_m(sensor.limits.range_sigma_reference_m) {}
  double sigma_at(int channel, double slant_m) const {
    if (channel != 0 || exponent == 0.0) return sigma[channel];
    return sigma[0] * std::pow(slant_m / reference_m, exponent);
  }
  std::array<double, 3> sigma;
  double exponent;
  double reference_m;
};

// Innovation z_c − h_c, with the bearing difference wrapped to (−π, π].
inline double innovation(int channel, double measured, double predicted) {
  const double difference = measured - predicted;
  return channel == 1 ? wrap_angle_rad(difference) : difference;
}

// Φ and Q of the problem as fixed-size matrices.
template <int D>
Eigen::Matrix<double, D, D> transition(const EstimationProblem& problem) {
  Eigen::Matrix<double, D, D> phi = Eigen::Matrix<double, D, D>::Identity();
  if constexpr (D == 4) phi.template topRightCorner<2, 2>().diagonal().setConstant(problem.step_s);
  return phi;
}
template <int D>
Eigen::Matrix<double, D, D> process_noise(const EstimationProblem& problem) {
  if (problem.information.process_noise) {
    return Eigen::Matrix<double, D, D>(*problem.information.process_noise);
  }
  return Eigen::Matrix<double, D, D>::Zero();
}

std::unique_ptr<Estimator> make_ekf(const EstimationProblem& problem,
                                    const EstimatorSettings& settings);
std::unique_ptr<Estimator> make_ukf(const EstimationProblem& problem,
                                    const EstimatorSettings& settings);
std::unique_ptr<Estimator> make_mle(const EstimationProblem& problem,
                                    const EstimatorSettings& settings);

}  // namespace standoff::detail
