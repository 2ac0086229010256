// The χ² quantiles of the ANEES band against an independent implementation: SciPy 1.10's
// scipy.stats.chi2.ppf / cdf (Cephes), whose values agree with printed tables (Abramowitz &
// Stegun Table 26.8, e.g. χ²₁₀(0.975) = 20.483, χ²₁₀₀(0.025) = 74.222) to every printed digit.
#include "standoff/estimation/chi_square.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "standoff/error.hpp"

namespace standoff {
namespace {

struct Case {
  double p, dof, expected;
};

TEST(ChiSquare, QuantilesMatchReferenceValues) {
  // Relative tolerance 1e-10: the iteration stops at 1e-13 in x; the CDF's own accuracy
  // (~1e-15 relative in P, amplified by p/(x f(x)) <= ~1e3 in the tails used) bounds the rest.
  const Case cases[] = {
      {0.95, 1, 3.841458820694124},     {0.025, 10, 3.2469727802368413},
      {0.975, 10, 20.483177350807388},  {0.025, 100, 74.22192747492373},
      {0.975, 100, 129.5611971858366},  {0.5, 4, 3.3566939800333224},
      {0.025, 8000, 7753.98169654498},  {0.975, 8000, 8249.806847110303},
      {0.025, 4e6, 3994458.2792516043}, {0.975, 4e6, 4005545.5093600205},
      {0.999, 3, 16.26623619623813},    {1e-6, 2, 2.0000010000006676e-06},
  };
  for (const Case& c : cases) {
    EXPECT_NEAR(chi_square_quantile(c.p, c.dof), c.expected, 1e-10 * c.expected)
        << "p = " << c.p << ", dof = " << c.dof;
  }
}

TEST(ChiSquare, TwoDegreesOfFreedomIsExponential) {
  // χ²₂ is exponential with mean 2: quantile −2 log(1 − p) in closed form.
  for (double p : {0.01, 0.2, 0.5, 0.9, 0.975}) {
    EXPECT_NEAR(chi_square_quantile(p, 2.0), -2.0 * std::log1p(-p), 1e-12);
    EXPECT_NEAR(chi_square_cdf(-2.0 * std::log1p(-p), 2.0), p, 1e-14);
  }
}

TEST(ChiSquare, CdfMatchesReference) {
  EXPECT_NEAR(chi_square_cdf(3.0, 5.0), 0.3000141641213724, 1e-14);
  EXPECT_NEAR(chi_square_cdf(150.0, 100.0), 0.9990960679576459, 1e-14);
  EXPECT_EQ(chi_square_cdf(-1.0, 3.0), 0.0);
}

TEST(ChiSquare, NormalQuantile) {
  EXPECT_NEAR(normal_quantile(0.975), 1.959963984540054, 1e-14);
  EXPECT_NEAR(normal_quantile(1e-8), -5.612001244174789, 1e-12);
  EXPECT_NEAR(normal_quantile(0.5), 0.0, 1e-15);
}

TEST(ChiSquare, AneesBandIsTheScaledQuantiles) {
  // N = 25 runs of a 4-state: N d = 100 degrees of freedom.
  const AneesBand band = anees_band(25, 4);
  EXPECT_NEAR(band.lower, 74.22192747492373 / 100.0, 1e-12);
  EXPECT_NEAR(band.upper, 129.5611971858366 / 100.0, 1e-12);
  // To first order the band is 1 ± z √(2/(N d)) (z = 1.96); at 10⁶ runs of a 4-state the
  // next term, (2/3)(z² − 1)/(N d), is 5e-7.
  const AneesBand big = anees_band(1'000'000, 4);
  EXPECT_NEAR(big.upper - 1.0, 1.959963984540054 * std::sqrt(2.0 / 4e6), 1e-5);
  EXPECT_THROW(anees_band(0, 4), InputError);
  EXPECT_THROW(chi_square_quantile(1.0, 4.0), InputError);
  EXPECT_THROW(chi_square_quantile(0.5, 0.0), InputError);
}

}  // namespace
}  // namespace standoff
