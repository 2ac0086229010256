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

// The plane's horizontal positions: geodetic_of_local() inverts local_of_geodetic() (to the
// 1e-9 m it converges to), its height is the one given, and a point's latitude/longitude is
// that of the ENU point at the site's height (so its ENU up there is the surface's, which
// lies −ρ²/(2R) below the tangent plane to first order).
TEST(LocalPlane, GeodeticOfLocalInvertsLocalOfGeodeticFarFromTheSite) {
  for (const Site site : {Site{0.0, 0.0, 0.0}, Site{60.0, 25.0, 150.0}, Site{-16.5, 179.995, 20.0}}) {
    const LocalFrame frame(site);
    for (const Eigen::Vector2d& point : {Eigen::Vector2d(0.0, 0.0), Eigen::Vector2d(1500.0, -800.0),
                                        Eigen::Vector2d(-40000.0, 25000.0),
                                        Eigen::Vector2d(90000.0, 120000.0)}) {
      const GeodeticPosition g = geodetic_of_local(frame, point.x(), point.y(), 432.0);
      EXPECT_EQ(g.height_m, 432.0);
      const Eigen::Vector2d back = local_of_geodetic(frame, g.latitude_deg, g.longitude_deg);
      EXPECT_LT((back - point).norm(), 2e-9) << point.transpose();
      const Eigen::Vector3d enu =
          frame.to_local({g.latitude_deg, g.longitude_deg, site.height_m});
      const double rho = point.norm();
      // The surface's drop below the tangent plane: ρ²/(2R) within 1 % (R between the WGS-84
      // radii of curvature, 6.33e6 to 6.40e6 m).
      if (rho > 0.0) {
        EXPECT_GT(-enu.z(), rho * rho / (2.0 * 6.40e6) * 0.99);
        EXPECT_LT(-enu.z(), rho * rho / (2.0 * 6.33e6) * 1.01);
      }
    }
  }
}

}  // namespace
}  // namespace standoff
