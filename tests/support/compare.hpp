#pragma once
// The one matrix comparator of the test suite (STYLE.md, item 4): on failure it prints both
// matrices and the element-wise delta.
#include <gtest/gtest.h>

#include <Eigen/Core>
#include <cmath>
#include <sstream>

namespace standoff::testing {

enum class Compare { absolute, relative };

// relative: |a − b| ≤ tolerance · max(1, max|b|) element-wise, i.e. relative to the scale of the
// expected matrix; absolute: |a − b| ≤ tolerance.
template <typename A, typename B>
::testing::AssertionResult MatricesNear(const Eigen::MatrixBase<A>& actual,
                                        const Eigen::MatrixBase<B>& expected, double tolerance,
                                        Compare mode = Compare::relative) {
  if (actual.rows() != expected.rows() || actual.cols() != expected.cols()) {
    return ::testing::AssertionFailure() << "shape " << actual.rows() << "x" << actual.cols()
                                         << " vs " << expected.rows() << "x" << expected.cols();
  }
  const Eigen::MatrixXd a = actual.template cast<double>();
  const Eigen::MatrixXd b = expected.template cast<double>();
  const Eigen::MatrixXd delta = a - b;
  const double scale = mode == Compare::relative ? std::max(1.0, b.cwiseAbs().maxCoeff()) : 1.0;
  const double worst = delta.cwiseAbs().maxCoeff();
  if (std::isfinite(worst) && worst <= tolerance * scale) return ::testing::AssertionSuccess();
  std::ostringstream message;
  message.precision(17);
  message << "max |delta| = " << worst << " > " << tolerance * scale << "\nactual:\n"
          << a << "\nexpected:\n"
          << b << "\ndelta:\n"
          << delta;
  return ::testing::AssertionFailure() << message.str();
}

}  // namespace standoff::testing
