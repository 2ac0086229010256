#include "standoff/estimation/chi_square.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "standoff/error.hpp"

namespace standoff {
namespace {

constexpr double kRelativeAccuracy = 1e-15;
constexpr int kMaxTerms = 100'000'000;  // the series and fraction need O(√a) terms

// log(x^a e^{-x} / Γ(a)), the common prefactor of the series and the fraction.
double log_prefactor(double a, double x) { return a * std::log(x) - x - std::lgamma(a); }

// P(a, x) by its series, for x < a + 1.
double lower_series(double a, double x) {
  double term = 1.0 / a, sum = term, denominator = a;
  for (int n = 0; n < kMaxTerms; ++n) {
    denominator += 1.0;
    term *= x / denominator;
    sum += term;
    if (std::abs(term) < std::abs(sum) * kRelativeAccuracy) break;
  }
  return sum * std::exp(log_prefactor(a, x));
}

// Q(a, x) = 1 − P(a, x) by the modified Lentz continued fraction, for x >= a + 1.
double upper_fraction(double a, double x) {
  constexpr double tiny = std::numeric_limits<double>::min() / kRelativeAccuracy;
  double b = x + 1.0 - a, c = 1.0 / tiny, d = 1.0 / b, h = d;
  for (int i = 1; i < kMaxTerms; ++i) {
    const double an = -i * (i - a);
    b += 2.0;
    d = an * d + b;
    if (std::abs(d) < tiny) d = tiny;
    c = b + an / c;
    if (std::abs(c) < tiny) c = tiny;
    d = 1.0 / d;
    const double delta = d * c;
    h *= delta;
    if (std::abs(delta - 1.0) < kRelativeAccuracy) break;
  }
  return std::exp(log_prefactor(a, x)) * h;
}

}  // namespace

double regularized_lower_gamma(double a, double x) {
  if (!(a > 0.0) || !std::isfinite(a)) {
    throw InputError("a", format_value(a), "must be finite and > 0");
  }
  if (std::isnan(x)) return x;
  if (x <= 0.0) return 0.0;
  if (std::isinf(x)) return 1.0;
  return x < a + 1.0 ? lower_series(a, x) : 1.0 - upper_fraction(a, x);
}

double chi_square_cdf(double x, double dof) {
  if (!(dof > 0.0) || !std::isfinite(dof)) {
    throw InputError("dof", format_value(dof), "must be finite and > 0");
  }
  return regularized_lower_gamma(0.5 * dof, 0.5 * x);
}

// Acklam's rational approximation (relative error < 1.15e-9), then one Halley step on erfc.
double normal_quantile(double p) {
  if (!(p > 0.0 && p < 1.0)) {
    throw InputError("p", format_value(p), "must be in (0, 1)");
  }
  static constexpr double a[] = {-3.969683028665376e+01, 2.209460984245205e+02,
                                 -2.759285104469687e+02, 1.383577518672690e+02,
                                 -3.066479806614716e+01, 2.506628277459239e+00};
  static constexpr double b[] = {-5.447609879822406e+01, 1.615858368580409e+02,
                                 -1.556989798598866e+02, 6.680131188771972e+01,
                                 -1.328068155288572e+01};
  static constexpr double c[] = {-7.784894002430293e-03, -3.223964580411365e-01,
                                 -2.400758277161838e+00, -2.549732539343734e+00,
                                 4.374664141464968e+00,  2.938163982698783e+00};
  static constexpr double d[] = {7.784695709041462e-03, 3.224671290700398e-01,
                                 2.445134137142996e+00, 3.754408661907416e+00};
  constexpr double low = 0.02425;
  double x = 0.0;
  if (p < low || p > 1.0 - low) {
    const double q = std::sqrt(-2.0 * std::log(p < low ? p : 1.0 - p));
    x = (((((c[0] * q + c[1]) * q + c[2]) * q + c[3]) * q + c[4]) * q + c[5]) /
        ((((d[0] * q + d[1]) * q + d[2]) * q + d[3]) * q + 1.0);
    if (p > 1.0 - low) x = -x;
  } else {
    const double q = p - 0.5, r = q * q;
    x = (((((a[0] * r + a[1]) * r + a[2]) * r + a[3]) * r + a[4]) * r + a[5]) * q /
        (((((b[0] * r + b[1]) * r + b[2]) * r + b[3]) * r + b[4]) * r + 1.0);
  }
  const double e = 0.5 * std::erfc(-x / std::sqrt(2.0)) - p;
  const double u = e * std::sqrt(2.0 * M_PI) * std::exp(0.5 * x * x);
  return x - u / (1.0 + 0.5 * x * u);
}

double chi_square_quantile(double p, double dof) {
  if (!(p > 0.0 && p < 1.0)) {
    throw InputError("p", format_value(p), "must be in (0, 1)");
  }
  if (!(dof > 0.0) || !std::isfinite(dof)) {
    throw InputError("dof", format_value(dof), "must be finite and > 0");
  }
  const double z = normal_quantile(p);
  const double w = 2.0 / (9.0 * dof);
  double x = dof * std::pow(std::max(1.0 - w + z * std::sqrt(w), 1e-3), 3);
  // Bracket [lo, hi] with F(lo) <= p <= F(hi).
  double lo = 0.0, hi = std::max(x, 1.0);
  while (chi_square_cdf(hi, dof) < p) hi *= 2.0;
  const double half = 0.5 * dof;
  for (int iteration = 0; iteration < 200; ++iteration) {
    const double f = chi_square_cdf(x, dof) - p;
    if (f < 0.0) lo = std::max(lo, x);
    if (f > 0.0) hi = std::min(hi, x);
    // density of χ²_ν at x: exp((ν/2 − 1) log(x/2) − x/2 − lgamma(ν/2)) / 2
    const double density =
        x > 0.0 ? 0.5 * std::exp((half - 1.0) * std::log(0.5 * x) - 0.5 * x - std::lgamma(half))
                : 0.0;
    double next = density > 0.0 ? x - f / density : 0.5 * (lo + hi);
    if (!(next > lo && next < hi)) next = 0.5 * (lo + hi);
    const bool done = std::abs(next - x) <= 1e-13 * std::max(x, 1e-300);
    x = next;
    if (done || hi - lo <= 1e-15 * hi) break;
  }
  return x;
}

AneesBand anees_band(long long runs, int dimension, double coverage) {
  if (runs < 1) throw InputError("runs", std::to_string(runs), "must be >= 1");
  if (dimension < 1) throw InputError("dimension", std::to_string(dimension), "must be >= 1");
  if (!(coverage > 0.0 && coverage < 1.0)) {
    throw InputError("coverage", format_value(coverage), "must be in (0, 1)");
  }
  const double dof = static_cast<double>(runs) * dimension;
  return {chi_square_quantile(0.5 * (1.0 - coverage), dof) / dof,
          chi_square_quantile(0.5 * (1.0 + coverage), dof) / dof};
}

}  // namespace standoff
