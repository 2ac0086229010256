#include "standoff/geodesy/site.hpp"

#include <GeographicLib/LocalCartesian.hpp>
#include <cmath>
#include <fmt/format.h>

#include "standoff/error.hpp"

namespace standoff {

void Site::validate() const {
  if (!std::isfinite(latitude_deg) || std::abs(latitude_deg) > 90.0) {
    throw InputError("site.latitude_deg", fmt::format("{}", latitude_deg),
                     "must be a geodetic latitude in [-90, 90] degrees");
  }
  if (!std::isfinite(longitude_deg)) {
    throw InputError("site.longitude_deg", fmt::format("{}", longitude_deg),
                     "must be a finite longitude in degrees, e.g. in [-180, 180]");
  }
  if (!std::isfinite(height_m)) {
    throw InputError("site.height_m", fmt::format("{}", height_m),
                     "must be a finite height in metres");
  }
}

struct LocalFrame::Impl {
  GeographicLib::LocalCartesian frame;
};

LocalFrame::LocalFrame(const Site& site) : site_(site) {
  site.validate();
  impl_ = std::make_shared<const Impl>(
      Impl{GeographicLib::LocalCartesian(site.latitude_deg, site.longitude_deg, site.height_m)});
}

Eigen::Vector3d LocalFrame::to_local(const GeodeticPosition& position) const {
  Eigen::Vector3d enu;
  impl_->frame.Forward(position.latitude_deg, position.longitude_deg, position.height_m, enu.x(),
                       enu.y(), enu.z());
  return enu;
}

GeodeticPosition LocalFrame::to_geodetic(const Eigen::Vector3d& enu_m) const {
  GeodeticPosition position;
  impl_->frame.Reverse(enu_m.x(), enu_m.y(), enu_m.z(), position.latitude_deg,
                       position.longitude_deg, position.height_m);
  return position;
}

Eigen::Vector2d local_of_geodetic(const LocalFrame& frame, double latitude_deg,
                                  double longitude_deg) {
  return frame.to_local({latitude_deg, longitude_deg, frame.site().height_m}).head<2>();
}

GeodeticPosition geodetic_of_local(const LocalFrame& frame, double x_m, double y_m,
                                   double height_m) {
  // A guess g of the ENU point; its geodetic position p, lifted or lowered to the site's height
  // (s: same latitude and longitude), misses (x, y) by s − (x, y) horizontally. Moving g by
  // minus the miss and to s's up shrinks the miss by about ρ/R per pass (ρ the distance from the
  // site): 1e-9 m in a handful of passes within hundreds of kilometres (the map files and
  // trajectory.csv's lat/lon columns both come from here).
  const Eigen::Vector2d wanted(x_m, y_m);
  Eigen::Vector3d guess(x_m, y_m, 0.0);
  GeodeticPosition position = frame.to_geodetic(guess);
  for (int pass = 0; pass < 50; ++pass) {
    const Eigen::Vector3d surface =
        frame.to_local({position.latitude_deg, position.longitude_deg, frame.site().height_m});
    const Eigen::Vector2d miss = surface.head<2>() - wanted;
    if (miss.norm() <= 1e-9) break;
    guess << guess.head<2>() - miss, surface.z();
    position = frame.to_geodetic(guess);
  }
  position.height_m = height_m;
  return position;
}

}  // namespace standoff
