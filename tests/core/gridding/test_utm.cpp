#include <GeographicLib/UTMUPS.hpp>
#include <catch2/catch.hpp>
#include <vector>

#include "common/error.hpp"
#include "gridding/utm.hpp"

using namespace auvmag::gridding;

TEST_CASE("UTM zone of a survey off Toulon (43N 6E) is 32N, EPSG:32632") {
  const UtmZone z = utmZoneAt(43.0, 6.0);
  CHECK(z.zone == 32);
  CHECK(z.northern);
  CHECK(z.epsg() == 32632);
}

TEST_CASE("UTM zone off Rio de Janeiro (23.5S 43.7W) is 23S, EPSG:32723") {
  const UtmZone z = surveyZone({-23.50, -23.52}, {-43.70, -43.68});
  CHECK(z.zone == 23);
  CHECK_FALSE(z.northern);
  CHECK(z.epsg() == 32723);
}

TEST_CASE("the Norway exception: 60N 5E is in zone 32, not 31") {
  CHECK(utmZoneAt(60.0, 5.0).zone == 32);
}

TEST_CASE("the survey zone is that of the bounding box centre") {
  // Samples from 5.5E to 6.7E: centre 6.1E, zone 32 although the first samples are in 31.
  const UtmZone z = surveyZone({43.0, 43.1, 43.2}, {5.5, 5.9, 6.7});
  CHECK(z.zone == 32);
}

TEST_CASE("a survey across the antimeridian is centred on it, not on Greenwich") {
  const UtmZone z = surveyZone({-17.0, -17.1}, {179.9, -179.9});
  CHECK((z.zone == 60 || z.zone == 1));
}

TEST_CASE("projection agrees with GeographicLib's UTMUPS in a forced zone, and inverts") {
  const UtmZone z{32, true};
  for (double lon : {5.9, 6.0, 8.3, 12.5}) {  // 5.9E is in zone 31: forced into 32
    double e = 0, n = 0;
    toUtm(z, 43.05, lon, e, n);
    int zone = 0;
    bool north = false;
    double x = 0, y = 0, gamma = 0, k = 0;
    GeographicLib::UTMUPS::Forward(43.05, lon, zone, north, x, y, gamma, k, 32);
    CHECK(e == Approx(x).margin(1e-6));
    CHECK(n == Approx(y).margin(1e-6));
    double lat2 = 0, lon2 = 0;
    fromUtm(z, e, n, lat2, lon2);
    CHECK(lat2 == Approx(43.05).margin(1e-10));
    CHECK(lon2 == Approx(lon).margin(1e-10));
  }
}

TEST_CASE("southern false northing: 10 000 km at the equator") {
  double e = 0, n = 0;
  toUtm(UtmZone{23, false}, -23.5, -43.7, e, n);
  int zone = 0;
  bool north = true;
  double x = 0, y = 0, gamma = 0, k = 0;
  GeographicLib::UTMUPS::Forward(-23.5, -43.7, zone, north, x, y, gamma, k);
  CHECK(zone == 23);
  CHECK_FALSE(north);
  CHECK(e == Approx(x).margin(1e-6));
  CHECK(n == Approx(y).margin(1e-6));
}

TEST_CASE("no UTM zone at the poles or without positions") {
  CHECK_THROWS_AS(utmZoneAt(85.0, 0.0), auvmag::Error);
  const double nan = std::numeric_limits<double>::quiet_NaN();
  CHECK_THROWS_AS(surveyZone({nan}, {nan}), auvmag::Error);
}
