// The map writers (io/map_export.hpp): rings (closed, counter-clockwise, on the ellipse, the
// inscribed polygon's area in closed form), the chi-square scale against the estimation module's
// independent quantile, UTC arithmetic against dates counted by hand, XML escaping, and each
// format's structure (lon/lat order, closed rings, the CZML document packet). The GDAL/OGR
// readback and the comparison with pyproj are python/tests/test_maps.py.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <Eigen/Dense>

#include <cmath>
#include <numbers>
#include <string>
#include <vector>

#include "standoff/error.hpp"
#include "standoff/estimation/chi_square.hpp"
#include "standoff/io/map_export.hpp"

namespace standoff {
namespace {

using ::testing::HasSubstr;
using ::testing::Not;

double shoelace_area(const std::vector<Eigen::Vector2d>& ring) {
  double twice = 0.0;
  for (std::size_t j = 0; j + 1 < ring.size(); ++j) {
    twice += ring[j].x() * ring[j + 1].y() - ring[j + 1].x() * ring[j].y();
  }
  return 0.5 * twice;
}

TEST(MapRings, AreClosedCounterClockwiseOnTheEllipseWithTheInscribedArea) {
  Eigen::Matrix2d covariance;
  covariance << 9.0, 2.5, 2.5, 4.0;  // tilted, axes 3.15 and 1.72 m
  const Eigen::Vector2d centre(120.0, -40.0);
  for (const int vertices : {8, 72, 360}) {
    for (const double scale : {1.0, std::sqrt(5.991464547107979)}) {
      const auto ring = ellipse_ring_m(centre, covariance, scale, vertices);
      ASSERT_EQ(ring.size(), static_cast<std::size_t>(vertices) + 1);
      EXPECT_EQ(ring.front(), ring.back()) << "a closed ring repeats its first position";
      // Every vertex lies on (p − c)ᵀ P⁻¹ (p − c) = scale².
      const Eigen::Matrix2d inverse = covariance.inverse();
      for (const Eigen::Vector2d& p : ring) {
        EXPECT_NEAR((p - centre).dot(inverse * (p - centre)), scale * scale, 1e-12 * scale * scale);
      }
      // The affine image of the regular n-gon inscribed in the unit circle: its area is
      // (n/2) sin(2π/n) · a·b, with a·b = scale² √det P; positive means counter-clockwise.
      const double expected = 0.5 * vertices * std::sin(2.0 * std::numbers::pi / vertices) *
                              scale * scale * std::sqrt(covariance.determinant());
      EXPECT_NEAR(shoelace_area(ring), expected, 1e-12 * expected);
    }
  }
  // A circle: radius r everywhere.
  const auto circle = ellipse_ring_m(Eigen::Vector2d::Zero(), 400.0 * 400.0 * Eigen::Matrix2d::Identity(), 1.0, 72);
  for (const Eigen::Vector2d& p : circle) EXPECT_NEAR(p.norm(), 400.0, 1e-9);
  EXPECT_THROW(ellipse_ring_m(centre, covariance, 1.0, 2), InputError);
  Eigen::Matrix2d singular = covariance;
  singular(0, 0) = std::numeric_limits<double>::infinity();
  EXPECT_THROW(ellipse_ring_m(centre, singular, 1.0, 72), InputError);
}

TEST(MapRings, NinetyFivePercentScaleIsTheChiSquareQuantileOfTwoDegrees) {
  // chi_square_quantile (estimation/) inverts the regularised gamma function numerically; the
  // closed form −2 ln(1 − p) must agree with it.
  for (const double p : {0.3934693402873666, 0.5, 0.95, 0.99}) {
    EXPECT_NEAR(chi2_2dof_quantile(p), chi_square_quantile(p, 2.0), 1e-12) << p;
  }
  EXPECT_NEAR(chi2_2dof_quantile(0.95), 5.991, 5e-4);
  EXPECT_NEAR(chi2_2dof_quantile(1.0 - std::exp(-0.5)), 1.0, 1e-14);  // the 1σ ellipse's mass
  EXPECT_THROW(chi2_2dof_quantile(1.0), InputError);
}

TEST(MapTimes, AddSecondsToAUtcStartAcrossDaysLeapDaysAndFractions) {
  const std::string start = "2000-01-01T00:00:00Z";
  EXPECT_EQ(utc_after(start, 0.0), "2000-01-01T00:00:00Z");
  EXPECT_EQ(utc_after(start, 61.0), "2000-01-01T00:01:01Z");
  EXPECT_EQ(utc_after(start, 59.0 * 86400.0), "2000-02-29T00:00:00Z");  // 2000 is a leap year
  EXPECT_EQ(utc_after(start, 366.0 * 86400.0), "2001-01-01T00:00:00Z");
  EXPECT_EQ(utc_after(start, 0.25), "2000-01-01T00:00:00.25Z");
  EXPECT_EQ(utc_after(start, -1.0), "1999-12-31T23:59:59Z");
  EXPECT_EQ(utc_after("2024-06-01T09:30:00.5Z", 0.5), "2024-06-01T09:30:01Z");
  EXPECT_EQ(utc_after("2023-12-31T23:59:59Z", 1.0), "2024-01-01T00:00:00Z");
  for (const char* bad : {"2024-06-01 09:30:00Z", "2024-06-01T09:30:00", "2023-02-29T00:00:00Z",
                          "2024-13-01T00:00:00Z", "2024-06-01T24:00:00Z", "yesterday"}) {
    try {
      utc_after(bad, 0.0);
      ADD_FAILURE() << bad << " was accepted";
    } catch (const InputError& error) {
      EXPECT_THAT(error.what(), HasSubstr("start_utc")) << bad;
    }
  }
}

TEST(MapKml, EscapesMarkupInEveryText) {
  EXPECT_EQ(xml_escape("a <b> & \"c\" 'd'"), "a &lt;b&gt; &amp; &quot;c&quot; &apos;d&apos;");
  EXPECT_EQ(xml_escape(std::string("bell\x07")), "bell ");  // no control characters in XML 1.0
  EXPECT_EQ(xml_escape("2 °, ρ"), "2 °, ρ");                  // UTF-8 passes through
}

TEST(MapGeodetic, PlacesThePlanesPointAtTheSitesHeightWhateverItsOwnHeight) {
  // The [site] convention: (x, y) are the ENU east and north of the geodetic position taken to
  // the site's height; the point's own height does not move it.
  for (const Site& site : {Site{0.0, -78.5, 2800.0}, Site{60.0, 5.3, 0.0}, Site{-33.9, 151.2, 40.0}}) {
    const LocalFrame frame(site);
    for (const Eigen::Vector2d& xy : {Eigen::Vector2d(0.0, 0.0), Eigen::Vector2d(400.0, -250.0),
                                     Eigen::Vector2d(-30000.0, 52000.0)}) {
      const GeodeticPosition low = geodetic_of_local(frame, xy.x(), xy.y(), 0.0);
      const GeodeticPosition high = geodetic_of_local(frame, xy.x(), xy.y(), 5000.0);
      EXPECT_EQ(low.latitude_deg, high.latitude_deg);
      EXPECT_EQ(high.height_m, 5000.0);
      const Eigen::Vector3d back =
          frame.to_local({low.latitude_deg, low.longitude_deg, site.height_m});
      EXPECT_NEAR((back.head<2>() - xy).norm(), 0.0, 1e-8) << xy.transpose();
    }
    const GeodeticPosition origin = geodetic_of_local(frame, 0.0, 0.0, site.height_m);
    EXPECT_NEAR(origin.latitude_deg, site.latitude_deg, 1e-12);
    EXPECT_NEAR(origin.longitude_deg, site.longitude_deg, 1e-12);
  }
}

// A small run: two aircraft on circles about a moving target, a site at 10° N 100° E.
MapRun small_run(bool moving_target = true) {
  MapRun run;
  run.name = "pair <over> the 'ridge' & valley";
  run.site = {10.0, 100.0, 50.0};
  run.standoff_m = 300.0;
  for (int i = 0; i < 2; ++i) {
    MapTrack track;
    track.name = "aircraft " + std::to_string(i + 1);
    for (int k = 0; k <= 120; ++k) {
      const double theta = 0.05 * k + i * std::numbers::pi / 2.0;
      track.t_s.push_back(k);
      track.position_m.emplace_back(300.0 * std::cos(theta) + (moving_target ? 5.0 * k : 0.0),
                               300.0 * std::sin(theta), 500.0);
    }
    track.numbers.push_back({"min_range_m", 299.5});
    run.aircraft.push_back(track);
  }
  run.target.name = "target";
  for (int k = 0; k <= 120; ++k) {
    run.target.t_s.push_back(k);
    run.target.position_m.emplace_back(moving_target ? 5.0 * k : 0.0, 0.0, 0.0);
  }
  for (const int k : {60, 120}) {
    MapEpoch epoch;
    epoch.t_s = k;
    epoch.target_position_m = run.target.position_m[static_cast<std::size_t>(k)];
    epoch.covariance_m2 << 4.0, 1.0, 1.0, 2.0;
    epoch.eta_hat = 0.8;
    epoch.rho_max_m = 2.1;
    run.epochs.push_back(epoch);
  }
  run.numbers = {{"final_eta_hat", 0.8}, {"final_rho_max_m", std::numeric_limits<double>::infinity()}};
  return run;
}

TEST(MapGeojson, IsAFeatureCollectionInLonLatOrderWithClosedCounterClockwiseRings) {
  const nlohmann::json map = nlohmann::json::parse(map_geojson(small_run()));
  EXPECT_EQ(map["type"], "FeatureCollection");
  const auto& features = map["features"];
  // 2 tracks, the target's path, a circle per epoch (moving target), 2 ellipses per epoch, the
  // summary point.
  ASSERT_EQ(features.size(), 2u + 1u + 2u + 4u + 1u);
  EXPECT_EQ(features[0]["geometry"]["type"], "LineString");
  EXPECT_EQ(features[2]["properties"]["kind"], "target_path");
  EXPECT_EQ(features[2]["geometry"]["type"], "LineString");
  // Lon/lat order: the site is at 100° E, 10° N, so the first number is near 100.
  const auto& first = features[0]["geometry"]["coordinates"][0];
  EXPECT_NEAR(first[0].get<double>(), 100.0, 0.01);
  EXPECT_NEAR(first[1].get<double>(), 10.0, 0.01);
  EXPECT_EQ(first[2].get<double>(), 500.0);  // the height itself, not the site's plus it
  EXPECT_EQ(features[0]["properties"]["t_s"].size(), 121u);
  int ellipses = 0;
  for (const auto& feature : features) {
    if (feature["geometry"]["type"] != "Polygon") continue;
    const auto& ring = feature["geometry"]["coordinates"][0];
    ASSERT_EQ(ring.size(), 73u);
    EXPECT_EQ(ring.front(), ring.back());
    // Counter-clockwise in (lon, lat) (RFC 7946 §3.1.6: exterior rings counter-clockwise).
    double twice = 0.0;
    for (std::size_t j = 0; j + 1 < ring.size(); ++j) {
      twice += ring[j][0].get<double>() * ring[j + 1][1].get<double>() -
               ring[j + 1][0].get<double>() * ring[j][1].get<double>();
    }
    EXPECT_GT(twice, 0.0);
    if (feature["properties"]["kind"] == "bound_ellipse") ++ellipses;
  }
  EXPECT_EQ(ellipses, 4);
  const auto& summary = features.back()["properties"];
  EXPECT_EQ(summary["kind"], "run_summary");
  EXPECT_EQ(summary["final_rho_max_m"], "inf");  // non-finite numbers as run.json writes them
  EXPECT_EQ(summary["name"], "pair <over> the 'ridge' & valley");
}

TEST(MapGeojson, AStaticTargetIsAPointWithOneCircle) {
  const nlohmann::json map = nlohmann::json::parse(map_geojson(small_run(false)));
  ASSERT_EQ(map["features"].size(), 2u + 1u + 1u + 4u + 1u);
  EXPECT_EQ(map["features"][2]["geometry"]["type"], "Point");
  EXPECT_EQ(map["features"][3]["properties"]["kind"], "standoff_circle");
}

TEST(MapKml, HasTracksWithWhenEscapedNamesAndNumbersInExtendedData) {
  const std::string kml = map_kml(small_run());
  EXPECT_THAT(kml, HasSubstr("xmlns:gx=\"http://www.google.com/kml/ext/2.2\""));
  EXPECT_THAT(kml, HasSubstr("<name>pair &lt;over&gt; the &apos;ridge&apos; &amp; valley</name>"));
  EXPECT_THAT(kml, Not(HasSubstr("<over>")));
  EXPECT_THAT(kml, HasSubstr("<when>2000-01-01T00:02:00Z</when>"));
  EXPECT_THAT(kml, HasSubstr("<Data name=\"eta_hat\"><value>0.8</value></Data>"));
  EXPECT_THAT(kml, HasSubstr("<TimeSpan><begin>2000-01-01T00:01:00Z</begin>"));
  std::size_t tracks = 0;
  for (std::size_t at = kml.find("<gx:Track>"); at != std::string::npos;
       at = kml.find("<gx:Track>", at + 1)) {
    ++tracks;
  }
  EXPECT_EQ(tracks, 3u);  // two aircraft and the moving target
  // "lon lat height" in gx:coord, lon first.
  EXPECT_THAT(kml, HasSubstr("<gx:coord>100.00"));
}

TEST(MapCzml, StartsWithTheDocumentPacketAndTagsPositionsWithTimes) {
  const nlohmann::json czml = nlohmann::json::parse(map_czml(small_run()));
  ASSERT_TRUE(czml.is_array());
  EXPECT_EQ(czml[0]["id"], "document");
  EXPECT_EQ(czml[0]["version"], "1.0");
  EXPECT_EQ(czml[0]["clock"]["interval"], "2000-01-01T00:00:00Z/2000-01-01T00:02:00Z");
  const auto& aircraft = czml[1];
  EXPECT_EQ(aircraft["id"], "aircraft1");
  EXPECT_EQ(aircraft["position"]["epoch"], "2000-01-01T00:00:00Z");
  const auto& values = aircraft["position"]["cartographicDegrees"];
  ASSERT_EQ(values.size(), 4u * 121u);
  EXPECT_EQ(values[4 * 7].get<double>(), 7.0);  // [t, lon, lat, height] per sample
  EXPECT_NEAR(values[4 * 7 + 1].get<double>(), 100.0, 0.01);
  int polygons = 0;
  for (const auto& packet : czml) {
    if (!packet.contains("polygon")) continue;
    ++polygons;
    EXPECT_EQ(packet["polygon"]["positions"]["cartographicDegrees"].size(), 3u * 72u);
    EXPECT_TRUE(packet.contains("availability"));
  }
  EXPECT_EQ(polygons, 2 + 4);
}

TEST(MapRun, RefusesARunAcrossTheAntimeridianAsNotYetBuilt) {
  MapRun run = small_run();
  run.site.longitude_deg = 179.9999;  // a few hundred metres east crosses 180°
  EXPECT_THROW(map_geojson(run), NotYetError);
}

TEST(MapRun, FromTablesNeedsTheSite) {
  Table trajectory;
  trajectory.add("k", Table::NumberColumn{0, 1}).add("t_s", Table::NumberColumn{0, 1});
  trajectory.add("x1_m", Table::NumberColumn{300, 299}).add("y1_m", Table::NumberColumn{0, 20});
  trajectory.add("target_x_m", Table::NumberColumn{0, 0}).add("target_y_m", Table::NumberColumn{0, 0});
  Table information;
  information.add("k", Table::NumberColumn{1}).add("t_s", Table::NumberColumn{1});
  information.add("p_xx_m2", Table::NumberColumn{4}).add("p_xy_m2", Table::NumberColumn{0});
  information.add("p_yy_m2", Table::NumberColumn{1}).add("eta_hat", Table::NumberColumn{0.5});
  information.add("rho_max_m", Table::NumberColumn{2});
  nlohmann::json run = {{"scenario", {{"aircraft", {{{"altitude_m", 100.0}}}},
                                      {"target", {{"altitude_m", 0.0}}},
                                      {"policy", {{"standoff_m", 300.0}}}}},
                        {"summary", {{"final_eta_hat", 0.5}, {"minimum_standoff_m", 250.0}}}};
  try {
    map_run_from_tables(run, trajectory, information);
    ADD_FAILURE() << "a run without a site was accepted";
  } catch (const InputError& error) {
    EXPECT_THAT(error.what(), HasSubstr("the run has no [site]: add [site] latitude_deg"));
  }
  run["scenario"]["site"] = {{"latitude_deg", 60.0}, {"longitude_deg", 5.0}};
  const MapRun map = map_run_from_tables(run, trajectory, information);
  EXPECT_EQ(map.site.latitude_deg, 60.0);
  EXPECT_EQ(map.standoff_m, 250.0);  // the summary's minimum standoff
  ASSERT_EQ(map.aircraft.size(), 1u);
  EXPECT_EQ(map.aircraft[0].position_m[1], Eigen::Vector3d(299, 20, 100));
  ASSERT_EQ(map.epochs.size(), 1u);  // the last epoch, always
  EXPECT_EQ(map.epochs[0].covariance_m2(0, 0), 4.0);
  MapExportOptions bad;
  bad.ellipse_every_s = -1.0;
  EXPECT_THROW(map_run_from_tables(run, trajectory, information, bad), InputError);
}

TEST(MapRun, ChoosesAnEpochAtEachMultipleOfTheIntervalAndTheLast) {
  Table trajectory, information;
  Table::NumberColumn k, t, x, zero, p, eta;
  for (int row = 0; row <= 250; ++row) {
    k.push_back(row);
    t.push_back(0.5 * row);  // T_s = 0.5 s: multiples of 60 s at k = 120, 240
    x.push_back(300.0);
    zero.push_back(0.0);
  }
  trajectory.add("k", k).add("t_s", t).add("x1_m", x).add("y1_m", zero);
  trajectory.add("target_x_m", zero).add("target_y_m", zero);
  Table::NumberColumn ek(k.begin() + 1, k.end()), et(t.begin() + 1, t.end());
  p.assign(ek.size(), 1.0);
  eta.assign(ek.size(), 0.5);
  information.add("k", ek).add("t_s", et).add("p_xx_m2", p).add("p_yy_m2", p);
  information.add("p_xy_m2", Table::NumberColumn(ek.size(), 0.0)).add("eta_hat", eta);
  information.add("rho_max_m", p);
  const nlohmann::json run = {{"scenario", {{"site", {{"latitude_deg", 0.0}, {"longitude_deg", 0.0}}}}}};
  const MapRun map = map_run_from_tables(run, trajectory, information);
  ASSERT_EQ(map.epochs.size(), 3u);
  EXPECT_EQ(map.epochs[0].t_s, 60.0);
  EXPECT_EQ(map.epochs[1].t_s, 120.0);
  EXPECT_EQ(map.epochs[2].t_s, 125.0);
  MapExportOptions last_only;
  last_only.ellipse_every_s = 0.0;
  EXPECT_EQ(map_run_from_tables(run, trajectory, information, last_only).epochs.size(), 1u);
}

TEST(MapRun, ReadsTheCsvTablesStandoffWrites) {
  Table table;
  table.add("k", Table::NumberColumn{0, 1}).add("v", Table::NumberColumn{0.1, std::nan("")});
  table.add("w", Table::NumberColumn{std::numeric_limits<double>::infinity(), -2.5e-300});
  const Table read = parse_number_csv(table.to_csv(), "test.csv");
  EXPECT_EQ(read.names(), table.names());
  EXPECT_EQ(read.numbers("v")[0], 0.1);
  EXPECT_TRUE(std::isnan(read.numbers("v")[1]));
  EXPECT_EQ(read.numbers("w")[0], std::numeric_limits<double>::infinity());
  EXPECT_EQ(read.numbers("w")[1], -2.5e-300);
  EXPECT_THROW(parse_number_csv("a,b\n1\n", "x.csv"), InputError);
  EXPECT_THROW(parse_number_csv("a\nfoo\n", "x.csv"), InputError);
}

}  // namespace
}  // namespace standoff
