#pragma once
// The χ² distribution, for the ANEES consistency band (docs/estimation.md, "ANEES").
//
// Method: the CDF is the regularised lower incomplete gamma function P(ν/2, x/2), evaluated by
// its power series for x < a + 1 and by the Lentz continued fraction of Q = 1 − P otherwise
// (Numerical Recipes, 3rd ed., §6.2), each to a relative accuracy of 1e-15. The quantile starts
// from the Wilson–Hilferty approximation x ≈ ν (1 − 2/(9ν) + z √(2/(9ν)))³ (z the normal
// quantile, Acklam's rational approximation refined by one Halley step) and is refined by
// safeguarded Newton iterations on P(ν/2, x/2) = p (bisection whenever a step leaves the
// bracket), to a relative tolerance of 1e-13 in x. Tested against printed tables
// (tests/estimation/chi_square_test.cpp).
namespace standoff {

// P(a, x) = γ(a, x)/Γ(a), a > 0, x >= 0.
double regularized_lower_gamma(double a, double x);
// Pr(χ²_ν <= x). Domain: dof > 0; x < 0 gives 0.
double chi_square_cdf(double x, double dof);
// The standard normal quantile Φ⁻¹(p), p in (0, 1).
double normal_quantile(double p);
// x with Pr(χ²_ν <= x) = p. Domain: p in (0, 1), dof > 0 (InputError otherwise).
double chi_square_quantile(double p, double dof);

// The two-sided band of the ANEES (1/(N d)) Σ_runs eᵀP⁻¹e of a consistent estimator over N runs
// of a d-dimensional state: N d · ANEES ~ χ²_{N d}, so the band is
// [χ²_{Nd}((1 − c)/2), χ²_{Nd}((1 + c)/2)] / (N d). Domain: runs >= 1, dimension >= 1,
// coverage in (0, 1).
struct AneesBand {
  double lower = 0.0;
  double upper = 0.0;
};
AneesBand anees_band(long long runs, int dimension, double coverage = 0.95);

}  // namespace standoff
