// The explorer's stand-ins for the library's GeographicLib and GDAL parts (src/geodesy/site.cpp,
// src/terrain/gdal_loader.cpp), which the WebAssembly build does not compile: a scenario with a
// [site] or [terrain] is refused with NotYetError (exit 3 in the CLI's terms), never run in a
// flat frame that pretends to be the place.
#include "standoff/error.hpp"
#include "standoff/geodesy/site.hpp"
#include "standoff/terrain/elevation.hpp"

namespace standoff {

namespace {
[[noreturn]] void unavailable() {
  throw NotYetError(
      "site: geodetic positions ([site]) and terrain ([terrain]) are not available in the "
      "explorer; run the scenario with standoff simulate");
}
}  // namespace

void Site::validate() const { unavailable(); }
LocalFrame::LocalFrame(const Site& site) : site_(site) { unavailable(); }
Eigen::Vector3d LocalFrame::to_local(const GeodeticPosition&) const { unavailable(); }
GeodeticPosition LocalFrame::to_geodetic(const Eigen::Vector3d&) const { unavailable(); }
GeodeticPosition geodetic_of_local(const LocalFrame&, double, double, double) { unavailable(); }
Eigen::Vector2d local_of_geodetic(const LocalFrame&, double, double) { unavailable(); }
ElevationGrid load_elevation(const std::filesystem::path&, const LocalFrame&, const LocalArea&) {
  unavailable();
}

}  // namespace standoff
