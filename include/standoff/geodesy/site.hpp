#pragma once
// Geodetic coordinates: the site that anchors standoff's local frame on the WGS-84 ellipsoid.
// standoff computes in a local east-north-up frame (x east, y north, z up, metres); a Site is
// that frame's origin, and LocalFrame converts between it and geodetic latitude, longitude and
// height. Heights are ellipsoidal unless the user's numbers are in another vertical reference:
// no geoid model is applied, so a height is taken in whatever reference the site's height_m is
// given in (docs/scenario-files.md, [site]). The conversions are GeographicLib's
// LocalCartesian (exact ECEF rotation, no flat-earth approximation).
#include <Eigen/Core>
#include <memory>

namespace standoff {

struct Site {
  double latitude_deg = 0.0;   // geodetic latitude, [-90, 90]
  double longitude_deg = 0.0;  // [-180, 180] (any finite value is wrapped)
  double height_m = 0.0;       // height of the origin in the site's vertical reference

  // Throws InputError naming "site.<key>" (a latitude of 91°, a non-finite value).
  void validate() const;
};

struct GeodeticPosition {
  double latitude_deg = 0.0;
  double longitude_deg = 0.0;  // in [-180, 180)
  double height_m = 0.0;
};

// The local east-north-up frame at a site. Cheap to copy (shares one GeographicLib object).
class LocalFrame {
 public:
  // Throws InputError for an invalid site (Site::validate()).
  explicit LocalFrame(const Site& site);
  const Site& site() const { return site_; }
  // East, north, up in metres of a geodetic position.
  Eigen::Vector3d to_local(const GeodeticPosition& position) const;
  // The geodetic position of a point of the local frame.
  GeodeticPosition to_geodetic(const Eigen::Vector3d& enu_m) const;

 private:
  struct Impl;
  Site site_;
  std::shared_ptr<const Impl> impl_;
};

// standoff's plane and the ellipsoid: a local point (x, y) at height h is the geodetic position
// whose ENU east and north at the site's height are x and y, with height h (heights are not ENU
// up: the simulation's vertical coordinate is the height in the site's vertical reference). So a
// horizontal position does not depend on the height, and [site] positions given as latitude and
// longitude are local_of_geodetic()'s. geodetic_of_local() inverts it by a fixed point (the
// ENU up of the site-height surface is −(x² + y²)/(2R) to first order), converged to 1e-9 m.
GeodeticPosition geodetic_of_local(const LocalFrame& frame, double x_m, double y_m,
                                   double height_m);
Eigen::Vector2d local_of_geodetic(const LocalFrame& frame, double latitude_deg,
                                  double longitude_deg);

}  // namespace standoff
