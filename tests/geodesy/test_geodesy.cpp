#include <gtest/gtest.h>

#include <cmath>

#include "geodesy/geodesy.hpp"

using usv::geodesy::GeodeticOrigin;
using usv::geodesy::LocalNed;

TEST(Geodesy, OriginMapsToZero) {
  const GeodeticOrigin origin{59.43, 10.50, 0.0};
  const LocalNed frame(origin);
  const auto at_origin = frame.to_geodetic(0.0, 0.0);
  EXPECT_NEAR(at_origin.latitude_deg, 59.43, 1e-12);
  EXPECT_NEAR(at_origin.longitude_deg, 10.50, 1e-12);
  EXPECT_NEAR(at_origin.height_m, 0.0, 1e-6);
}

TEST(Geodesy, RoundTripLocalNedToGeodeticAndBackAgreesToAMicrometre) {
  const LocalNed frame(GeodeticOrigin{59.43, 10.50, 0.0});
  for (double north = -5000.0; north <= 5000.0; north += 1250.0) {
    for (double east = -5000.0; east <= 5000.0; east += 1250.0) {
      const auto geodetic = frame.to_geodetic(north, east);
      const auto ned = frame.to_ned(geodetic);
      EXPECT_NEAR(ned.x(), north, 1e-6);
      EXPECT_NEAR(ned.y(), east, 1e-6);
      EXPECT_NEAR(ned.z(), 0.0, 1e-6);
    }
  }
}

TEST(Geodesy, NorthIsLatitudeAndEastIsLongitude) {
  const LocalNed frame(GeodeticOrigin{59.43, 10.50, 0.0});
  // WGS84 meridian arc at 59.43 deg: about 111.4 km per degree of latitude; a parallel there
  // is cos(59.43 deg) times the equatorial degree (about 56.7 km per degree of longitude).
  const auto north = frame.to_geodetic(1000.0, 0.0);
  EXPECT_GT(north.latitude_deg, 59.43);
  EXPECT_NEAR((north.latitude_deg - 59.43) * 111400.0, 1000.0, 5.0);
  EXPECT_NEAR(north.longitude_deg, 10.50, 1e-9);
  const auto east = frame.to_geodetic(0.0, 1000.0);
  EXPECT_GT(east.longitude_deg, 10.50);
  EXPECT_NEAR((east.longitude_deg - 10.50) * 111320.0 * std::cos(59.43 * M_PI / 180.0), 1000.0,
              10.0);
}

TEST(Geodesy, OriginIsDeclaredWithRanges) {
  const auto origin = usv::config::default_params<GeodeticOrigin>();
  EXPECT_EQ(origin.latitude_deg, 59.43);
  usv::config::Schema schema;
  GeodeticOrigin bad;
  declare(schema, bad);
  EXPECT_THROW(usv::config::load_text("latitude_deg: 95\n", "origin.yaml", schema),
               usv::config::ConfigError);
}
