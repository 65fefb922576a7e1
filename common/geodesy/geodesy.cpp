#include "geodesy/geodesy.hpp"

namespace usv::geodesy {

void declare(config::Schema& s, GeodeticOrigin& o) {
  s.number("latitude_deg", o.latitude_deg, 59.43, {-90.0, 90.0}, "deg",
           "WGS84 latitude of the local NED frame's origin");
  s.number("longitude_deg", o.longitude_deg, 10.50, {-180.0, 180.0}, "deg",
           "WGS84 longitude of the local NED frame's origin");
  s.number("height_m", o.height_m, 0.0, {-1000.0, 10000.0}, "m",
           "ellipsoidal height of the origin");
}

LocalNed::LocalNed(const GeodeticOrigin& origin)
    : origin_(origin), frame_(origin.latitude_deg, origin.longitude_deg, origin.height_m) {}

GeodeticPosition LocalNed::to_geodetic(double north_m, double east_m, double down_m) const {
  GeodeticPosition position;
  frame_.Reverse(east_m, north_m, -down_m, position.latitude_deg, position.longitude_deg,
                 position.height_m);
  return position;
}

model::Vector3 LocalNed::to_ned(const GeodeticPosition& position) const {
  double east = 0.0;
  double north = 0.0;
  double up = 0.0;
  frame_.Forward(position.latitude_deg, position.longitude_deg, position.height_m, east, north, up);
  return model::Vector3(north, east, -up);
}

}  // namespace usv::geodesy
