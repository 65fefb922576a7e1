#pragma once
// Geodesy: the simulator's truth lives in a local NED frame about a configured origin; the
// vessel's navigation reports geodetic latitude/longitude (WGS84) and NED heading (DESIGN.md
// section 2). Conversions go through GeographicLib::LocalCartesian (not hand-written).
//
// LocalCartesian is an ENU tangent plane at the origin: x east, y north, z up. NED here is
// north = y, east = x, down = -z. Headings are NED headings of that tangent plane; over the
// few kilometres of a recovery area the meridian convergence is below 0.02 deg per km east.
#include <GeographicLib/LocalCartesian.hpp>

#include "config/schema.hpp"
#include "model/vessel_model.hpp"

namespace usv::geodesy {

/// The local frame's origin (WGS84).
struct GeodeticOrigin {
  double latitude_deg = 59.43;  // default: outer Oslofjord (the thesis' test area is not given)
  double longitude_deg = 10.50;
  double height_m = 0.0;  // ellipsoidal height of the origin
};
void declare(config::Schema& schema, GeodeticOrigin& origin);

struct GeodeticPosition {
  double latitude_deg = 0.0;
  double longitude_deg = 0.0;
  double height_m = 0.0;  // ellipsoidal height
};

class LocalNed {
 public:
  explicit LocalNed(const GeodeticOrigin& origin);
  const GeodeticOrigin& origin() const { return origin_; }

  /// Local NED [north m, east m, down m] to geodetic.
  GeodeticPosition to_geodetic(double north_m, double east_m, double down_m = 0.0) const;
  /// Geodetic to local NED [north m, east m, down m].
  model::Vector3 to_ned(const GeodeticPosition& position) const;

 private:
  GeodeticOrigin origin_;
  GeographicLib::LocalCartesian frame_;
};

}  // namespace usv::geodesy
