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

}  // namespace standoff
