#include <GeographicLib/Geodesic.hpp>
#include <catch2/catch.hpp>
#include <cmath>
#include <limits>
#include <vector>

#include "common/units.hpp"
#include "geodesy/local_projection.hpp"

using auvmag::geodesy::LocalProjection;

TEST_CASE("a degree of latitude is the ellipsoid's meridian arc, not a sphere's") {
  // WGS84 meridian arc from 44.5° to 45.5°: 111 132 m (a sphere of 6371 km gives 111 195 m).
  const LocalProjection local(45.0, 10.0);
  const double arc_m = local.toLocal(45.5, 10.0).north_m - local.toLocal(44.5, 10.0).north_m;
  REQUIRE(arc_m == Approx(111132.0).margin(1.0));
  const auto centre = local.toLocal(45.0, 10.0);
  REQUIRE(centre.east_m == 0.0);
  REQUIRE(centre.north_m == 0.0);
}

TEST_CASE("distances from the centre agree with GeographicLib's geodesics to 1e-6") {
  const LocalProjection local(43.05, 5.95);
  const auto& geodesic = GeographicLib::Geodesic::WGS84();
  for (double distance_m : {100.0, 1000.0, 3000.0, 8000.0}) {
    for (double azimuth_deg : {0.0, 37.0, 90.0, 200.0, 315.0}) {
      double lat = 0, lon = 0;
      geodesic.Direct(43.05, 5.95, azimuth_deg, distance_m, lat, lon);
      const auto en = local.toLocal(lat, lon);
      INFO("distance " << distance_m << " m, azimuth " << azimuth_deg << "°");
      REQUIRE(std::hypot(en.east_m, en.north_m) == Approx(distance_m).epsilon(1e-6));
      REQUIRE(std::atan2(en.east_m, en.north_m) ==
              Approx(std::remainder(auvmag::degToRad(azimuth_deg), 2 * auvmag::kPi)).margin(2e-4));
    }
  }
}

TEST_CASE("toGeographic inverts toLocal, across the antimeridian the short way round") {
  const LocalProjection local(-17.0, 179.99);
  const auto en = local.toLocal(-17.0, -179.99);
  double distance_m = 0;
  GeographicLib::Geodesic::WGS84().Inverse(-17.0, 179.99, -17.0, -179.99, distance_m);
  REQUIRE(en.east_m == Approx(distance_m).epsilon(1e-6));  // ≈ 2.1 km east, not 40 000 km west
  const auto back = local.toGeographic(en.east_m, en.north_m);
  REQUIRE(back.lat_deg == Approx(-17.0).margin(1e-10));
  REQUIRE(back.lon_deg == Approx(-179.99).margin(1e-10));
  const LocalProjection marseille(43.05, 5.95);
  const auto ll = marseille.toGeographic(1234.5, -678.9);
  const auto again = marseille.toLocal(ll.lat_deg, ll.lon_deg);
  REQUIRE(again.east_m == Approx(1234.5).margin(1e-6));
  REQUIRE(again.north_m == Approx(-678.9).margin(1e-6));
}

TEST_CASE("a projected track is within a micrometre of the exact projection, NaN kept") {
  const LocalProjection local(43.05, 5.95);
  const auto& geodesic = GeographicLib::Geodesic::WGS84();
  // A 3 km curving track, 0.15 m between samples, with a gap of missing fixes.
  std::vector<double> lat, lon;
  for (int i = 0; i < 20000; ++i) {
    double la = 0, lo = 0;
    geodesic.Direct(43.05, 5.95, 20.0 + 0.004 * i, 0.15 * i, la, lo);
    const bool missing = i >= 5000 && i < 5100;
    lat.push_back(missing ? std::numeric_limits<double>::quiet_NaN() : la);
    lon.push_back(lo);
  }
  std::vector<double> east_m, north_m;
  local.toLocal(lat, lon, east_m, north_m);
  REQUIRE(east_m.size() == lat.size());
  REQUIRE(north_m.size() == lat.size());
  double worst_m = 0;
  for (std::size_t i = 0; i < lat.size(); ++i) {
    if (std::isnan(lat[i])) {
      REQUIRE(std::isnan(east_m[i]));
      REQUIRE(std::isnan(north_m[i]));
      continue;
    }
    const auto exact = local.toLocal(lat[i], lon[i]);
    worst_m = std::max(worst_m, std::hypot(east_m[i] - exact.east_m, north_m[i] - exact.north_m));
  }
  REQUIRE(worst_m < 1e-6);
}
