// Artifacts of Sec. IV: the closed forms of Eqs. 28–32 sampled on grids (Figs. 5–7) and the
// paper's two quantitative statements about them.
#include <cmath>
#include <numbers>

#include "standoff/analysis/sensitivity.hpp"
#include "standoff/paper/artifacts.hpp"

namespace standoff::paper {
namespace {

const std::vector<double> kSurfaceSigmaHat = {0.01, 1.0, 100.0};

std::vector<double> linspace(double first, double last, int count) {
  std::vector<double> values(static_cast<std::size_t>(count));
  for (int i = 0; i < count; ++i) {
    values[static_cast<std::size_t>(i)] =
        i == count - 1 ? last : first + (last - first) * i / (count - 1);
  }
  return values;
}

std::vector<double> logspace(double first, double last, int count) {
  std::vector<double> values = linspace(std::log10(first), std::log10(last), count);
  for (double& v : values) v = std::pow(10.0, v);
  values.front() = first;
  values.back() = last;
  return values;
}

}  // namespace

Artifact sec4_statements() {
  std::vector<std::string> quantity;
  std::vector<double> sigma_hat, value, paper_value;
  for (double s : {0.01, 0.1}) {
    const std::vector<double> crossings = j_crossings(s);
    const std::vector<double> paper = {1.1, 1.8};
    for (std::size_t i = 0; i < crossings.size(); ++i) {
      quantity.emplace_back("crossing");
      sigma_hat.push_back(s);
      value.push_back(crossings[i]);
      paper_value.push_back(i < paper.size() ? paper[i] : std::nan(""));
    }
  }
  quantity.emplace_back("phase_range_threshold");
  sigma_hat.push_back(std::nan(""));
  value.push_back(phase_versus_range_threshold());
  paper_value.push_back(2.0);

  Artifact artifact{"sec4", {}, {}};
  artifact.table.add("quantity", quantity)
      .add("sigma_hat", sigma_hat)
      .add("value", value)
      .add("paper_value", paper_value);
  artifact.parameters["description"] =
      "Sec. IV: x in (0, pi] where J_gamma(x) = J_r(x) (Eqs. 29-30) for sigma_hat = 0.01 and 0.1; "
      "the sigma_hat below which min J_gamma > min J_r (Eqs. 31-32)";
  artifact.parameters["paper"] = {{"crossings", "approximately 1.1 < x < 1.8"},
                                  {"threshold", "sigma_hat <= 2"}};
  return artifact;
}

Artifact fig5_surfaces(const ReproduceOptions& options) {
  const int n = options.surface_points;
  const std::vector<double> r_hat = linspace(0.0, 2.0, n);
  const std::vector<double> gamma_hat = linspace(0.0, std::numbers::pi, n);
  std::vector<double> sigma_column, r_column, gamma_column, eta_column;
  const std::size_t total = kSurfaceSigmaHat.size() * static_cast<std::size_t>(n) * n;
  for (auto* column : {&sigma_column, &r_column, &gamma_column, &eta_column})
    column->reserve(total);
  for (double s : kSurfaceSigmaHat) {
    for (double r : r_hat) {
      for (double g : gamma_hat) {
        sigma_column.push_back(s);
        r_column.push_back(r);
        gamma_column.push_back(g);
        eta_column.push_back(eta_hat_d(r, g, s));  // Eq. 28
      }
    }
  }
  Artifact artifact{"fig5", {}, {}};
  artifact.table.add("sigma_hat", sigma_column)
      .add("r_hat", r_column)
      .add("gamma_hat_rad", gamma_column)
      .add("eta_hat", eta_column);
  artifact.parameters["description"] = "Eq. 28: eta_hat_D(r_hat, gamma_hat; sigma_hat)";
  artifact.parameters["sigma_hat"] = kSurfaceSigmaHat;
  artifact.parameters["r_hat"] = {{"first", 0.0}, {"last", 2.0}, {"points", n}};
  artifact.parameters["gamma_hat_rad"] = {
      {"first", 0.0}, {"last", std::numbers::pi}, {"points", n}};
  return artifact;
}

Artifact fig6_projections(const ReproduceOptions& options) {
  const std::vector<double> x = linspace(0.0, std::numbers::pi, options.curve_points);
  std::vector<double> sigma_column, x_column, j_r_column, j_gamma_column;
  for (double s : kSurfaceSigmaHat) {
    for (double value : x) {
      sigma_column.push_back(s);
      x_column.push_back(value);
      j_r_column.push_back(j_r(value, s));          // Eq. 29
      j_gamma_column.push_back(j_gamma(value, s));  // Eq. 30
    }
  }
  Artifact artifact{"fig6", {}, {}};
  artifact.table.add("sigma_hat", sigma_column)
      .add("x", x_column)
      .add("J_r", j_r_column)
      .add("J_gamma", j_gamma_column);
  artifact.parameters["description"] =
      "Eqs. 29-30: J_r(r_hat = x) and J_gamma(gamma_hat = x rad), x in [0, pi]";
  artifact.parameters["sigma_hat"] = kSurfaceSigmaHat;
  artifact.parameters["x"] = {
      {"first", 0.0}, {"last", std::numbers::pi}, {"points", options.curve_points}};
  return artifact;
}

Artifact fig7_minima(const ReproduceOptions& options) {
  const std::vector<double> sigma_hat = logspace(1e-2, 1e2, options.curve_points);
  std::vector<double> j_r_min_column, j_gamma_min_column;
  for (double s : sigma_hat) {
    j_r_min_column.push_back(j_r_min(s));          // Eq. 31
    j_gamma_min_column.push_back(j_gamma_min(s));  // Eq. 32
  }
  Artifact artifact{"fig7", {}, {}};
  artifact.table.add("sigma_hat", sigma_hat)
      .add("J_r_min", j_r_min_column)
      .add("J_gamma_min", j_gamma_min_column);
  artifact.parameters["description"] = "Eqs. 31-32: minima of J_r and J_gamma against sigma_hat";
  artifact.parameters["sigma_hat"] = {
      {"first", 1e-2}, {"last", 1e2}, {"points", options.curve_points}, {"spacing", "log"}};
  return artifact;
}

}  // namespace standoff::paper
