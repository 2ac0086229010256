// The site's local frame against independent references: the origin maps to zero, a round
// trip returns the position, and small offsets agree with the meridian and prime-vertical radii
// of curvature of WGS-84 (closed forms, written out here independently of GeographicLib).
#include "standoff/geodesy/site.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "standoff/error.hpp"

namespace standoff {
namespace {

constexpr double wgs84_a_m = 6378137.0;
constexpr double wgs84_f = 1.0 / 298.257223563;

TEST(LocalFrame, OriginIsZeroAndRoundTripReturnsThePosition) {
  for (const Site site : {Site{0.0, 0.0, 0.0}, Site{60.0, 25.0, 120.0}, Site{-33.9, 179.99, 5.0}}) {
    const LocalFrame frame(site);
    const Eigen::Vector3d origin =
        frame.to_local({site.latitude_deg, site.longitude_deg, site.height_m});
    EXPECT_LT(origin.norm(), 1e-6) << site.latitude_deg;  // µm: double rounding of ECEF
    const Eigen::Vector3d point{1234.5, -678.9, 250.0};
    const GeodeticPosition geodetic = frame.to_geodetic(point);
    EXPECT_LT((frame.to_local(geodetic) - point).norm(), 1e-6);
  }
}

// 100 m north and east of a site at latitude φ: Δφ = 100/M, Δλ = 100/(N cos φ), to first order
// (second-order terms are ~(100 m / 6400 km)² relative, 1e-10 of the offset: below 1e-9°·R).
TEST(LocalFrame, SmallOffsetsFollowTheRadiiOfCurvature) {
  const double e2 = wgs84_f * (2.0 - wgs84_f);
  for (const double latitude_deg : {0.0, 45.0, 60.0}) {
    const double phi = latitude_deg * std::numbers::pi / 180.0;
    const double w = std::sqrt(1.0 - e2 * std::sin(phi) * std::sin(phi));
    const double meridian_m = wgs84_a_m * (1.0 - e2) / (w * w * w);
    const double prime_vertical_m = wgs84_a_m / w;
    const LocalFrame frame(Site{latitude_deg, 10.0, 0.0});
    const GeodeticPosition north = frame.to_geodetic({0.0, 100.0, 0.0});
    const GeodeticPosition east = frame.to_geodetic({100.0, 0.0, 0.0});
    const double degrees = 180.0 / std::numbers::pi;
    EXPECT_NEAR(north.latitude_deg - latitude_deg, 100.0 / meridian_m * degrees, 1e-9);
    EXPECT_NEAR(east.longitude_deg - 10.0, 100.0 / (prime_vertical_m * std::cos(phi)) * degrees,
                1e-9);
  }
}

TEST(Site, RefusesALatitudeBeyondThePoles) {
  EXPECT_THROW(Site({91.0, 0.0, 0.0}).validate(), InputError);
  EXPECT_THROW(LocalFrame(Site{0.0, NAN, 0.0}), InputError);
  try {
    Site{91.0, 0.0, 0.0}.validate();
  } catch (const InputError& error) {
    EXPECT_NE(std::string(error.what()).find("site.latitude_deg = 91"), std::string::npos)
        << error.what();
  }
}

}  // namespace
}  // namespace standoff
