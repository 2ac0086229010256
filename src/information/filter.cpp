#include "standoff/information/filter.hpp"

#include <fmt/format.h>

#include "recursion.hpp"
#include "standoff/error.hpp"

namespace standoff {

InformationFilter::InformationFilter(const InformationOptions& options) : options_(options) {
  options_.validate();
  dimension_ = state_dimension(options_.model);
  information_.topLeftCorner(dimension_, dimension_) = options_.prior_information();
  if (options_.process_noise) {
    if (dimension_ == 2) {
      const detail::ProcessNoiseFactor<2> factor =
          detail::factor_process_noise<2>(*options_.process_noise);
      noise_active_ = factor.active;
      noise_factor_.topLeftCorner<2, 2>() = factor.g;
    } else {
      const detail::ProcessNoiseFactor<4> factor =
          detail::factor_process_noise<4>(*options_.process_noise);
      noise_active_ = factor.active;
      noise_factor_ = factor.g;
    }
  }
}

void InformationFilter::predict() {
  if (dimension_ == 2) {
    detail::ProcessNoiseFactor<2> noise;
    noise.active = noise_active_;
    noise.g = noise_factor_.topLeftCorner<2, 2>();
    information_.topLeftCorner<2, 2>() = detail::predict<2>(
        detail::Square<2>(information_.topLeftCorner<2, 2>()), options_.step_s, noise);
  } else {
    detail::ProcessNoiseFactor<4> noise;
    noise.active = noise_active_;
    noise.g = noise_factor_;
    information_ = detail::predict<4>(information_, options_.step_s, noise);
  }
  ++epoch_;
}

void InformationFilter::add_position_information(const Eigen::Matrix2d& information) {
  if (!information.allFinite()) {
    throw InputError("information", "a matrix with a non-finite entry", "must be finite");
  }
  information_.topLeftCorner<2, 2>() += information;
}

void InformationFilter::update(const SensorModel& sensor, std::span<const SensingPose> poses) {
  information_.topLeftCorner<2, 2>() +=
      detail::epoch_information(detail::pose_channels(sensor.limits, poses), sensor.weights());
  if (sensor.measures_velocity()) {
    check_velocity_channels(sensor, options_.model);
    for (const SensingPose& pose : poses) {
      information_ += velocity_channel_information(sensor, pose);
    }
  }
}

void InformationFilter::set_information(const Eigen::MatrixXd& information) {
  if (information.rows() != dimension_ || information.cols() != dimension_) {
    throw InputError("information",
                     fmt::format("{}x{} matrix", information.rows(), information.cols()),
                     fmt::format("must be {0}x{0} (the state dimension)", dimension_));
  }
  if (!information.allFinite() || information != information.transpose()) {
    throw InputError("information", "a non-finite or asymmetric matrix",
                     "must be finite and exactly symmetric");
  }
  information_.topLeftCorner(dimension_, dimension_) = information;
}

Eigen::MatrixXd InformationFilter::information() const {
  return information_.topLeftCorner(dimension_, dimension_);
}

Criteria InformationFilter::criteria() const { return evaluate_criteria(information()); }

}  // namespace standoff
