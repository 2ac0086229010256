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

}  // namespace standoff
