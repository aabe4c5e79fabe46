// IGRF-14 synthesis against published values (tests/data/igrf/, provenance in
// docs/data.md §4): igrf14syn's own output for 2000 random points (geodetic
// and geocentric input, via SatelliteToolboxGeomagneticField.jl), pyIGRF's test values and
// the NOAA NCEI calculator (via Harmonica).
#include <GeographicLib/Geocentric.hpp>
#include <GeographicLib/SphericalEngine.hpp>
#include <GeographicLib/SphericalHarmonic.hpp>
#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>
#include <fstream>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "common/error.hpp"
#include "common/time.hpp"
#include "geomag/igrf.hpp"

using auvmag::geomag::FieldNED;
using auvmag::geomag::GeodeticPoint;
using auvmag::geomag::Igrf;

namespace {

const std::string kDataDir = AUVMAG_TEST_DATA_DIR "/igrf/";

// Largest |difference| per component and overall, with the row that produced it.
struct MaxError {
  double x = 0, y = 0, z = 0, f = 0;
  std::string worst_row;
  void add(const FieldNED& got, double x_ref, double y_ref, double z_ref, double f_ref,
           const std::string& row) {
    const double dx = std::abs(got.north_nT - x_ref), dy = std::abs(got.east_nT - y_ref),
                 dz = std::abs(got.down_nT - z_ref);
    const double df = std::isnan(f_ref) ? 0.0 : std::abs(got.total_nT - f_ref);  // F not given
    if (std::max({dx, dy, dz, df}) > max()) worst_row = row;
    x = std::max(x, dx);
    y = std::max(y, dy);
    z = std::max(z, dz);
    f = std::max(f, df);
  }
  double max() const { return std::max({x, y, z, f}); }
  std::string report() const {
    std::ostringstream s;
    s.precision(4);
    s << "max |error| nT: X " << x << ", Y " << y << ", Z " << z << ", F " << f << " (worst row "
      << worst_row << ")";
    return s.str();
  }
};

// RFC 4180 fields: the generator column is quoted and holds commas.
std::vector<std::string> splitCsv(const std::string& line) {
  std::vector<std::string> out(1);
  bool quoted = false;
  for (char ch : line) {
    if (ch == '"')
      quoted = !quoted;
    else if (ch == ',' && !quoted)
      out.emplace_back();
    else
      out.back() += ch;
  }
  return out;
}

double decimalYearOfDate(const std::string& iso_date) {
  // NOAA rows: year + (day_of_year − 1)/days_in_year, which is decimalYear() at 00:00 UTC.
  return auvmag::decimalYear(auvmag::parseIsoTime(iso_date).value());
}

struct SynRow {
  double year, alt_or_radius_km, colat_deg, lon_deg, x, y, z, f;
  int line;
};

std::vector<SynRow> readSynFile(const std::string& file) {
  std::ifstream in(kDataDir + file);
  REQUIRE(in.good());
  std::vector<SynRow> rows;
  SynRow r{};
  int line = 0;
  std::string text;
  while (std::getline(in, text)) {
    ++line;
    std::istringstream s(text);
    REQUIRE(static_cast<bool>(s >> r.year >> r.alt_or_radius_km >> r.colat_deg >> r.lon_deg >>
                              r.x >> r.y >> r.z >> r.f));
    r.line = line;
    rows.push_back(r);
  }
  return rows;
}

// The 2000-row igrf14syn files: rows up to 2030.0 within the tolerance, later rows refused.
void checkSynFile(const std::string& file, bool geodetic, double tolerance_nT,
                  double* max_found_nT) {
  const Igrf& igrf = Igrf::igrf14();
  const auto rows = readSynFile(file);
  REQUIRE(rows.size() == 2000);
  MaxError err;
  int checked = 0, refused = 0;
  for (const SynRow& r : rows) {
    const double lat = 90.0 - r.colat_deg;
    const auto eval = [&] {
      return geodetic ? igrf.field({lat, r.lon_deg, r.alt_or_radius_km * 1e3}, r.year)
                      : igrf.fieldGeocentric(r.alt_or_radius_km, lat, r.lon_deg, r.year);
    };
    if (r.year > 2030.0) {
      REQUIRE_THROWS_AS(eval(), auvmag::Error);
      ++refused;
      continue;
    }
    err.add(eval(), r.x, r.y, r.z, r.f, file + ":" + std::to_string(r.line));
    ++checked;
  }
  INFO(file << ": " << checked << " rows checked, " << refused << " after 2030 refused; "
            << err.report());
  CHECK(checked == 1912);
  CHECK(refused == 88);
  CHECK(err.x <= tolerance_nT);
  CHECK(err.y <= tolerance_nT);
  CHECK(err.z <= tolerance_nT);
  CHECK(err.f <= tolerance_nT);
  WARN(file << ": " << err.report());
  *max_found_nT = err.max();
}

}  // namespace

TEST_CASE("igrf14syn geodetic file (2000 rows)") {
  double max_nT = 0;
  checkSynFile("IGRF14_test_geodetic.txt", true, 0.1, &max_nT);
  // Measured 0.081 nT (Z, line 674). The file prints altitude to 0.01 km; letting each row's
  // height move by at most 3.5 m (inside that ±5 m rounding) brings every row within 0.011 nT,
  // the level of the geocentric file: the residual is the rounding of the printed input.
  CHECK(max_nT < 0.085);
}

TEST_CASE("igrf14syn geocentric file (2000 rows)") {
  double max_nT = 0;
  checkSynFile("IGRF14_test_geocentric.txt", false, 0.1, &max_nT);
  CHECK(max_nT < 0.015);  // measured 0.0139 nT (Z, line 326)
}

TEST_CASE("reference_values.csv: pyIGRF, NOAA calculator and igrf14syn rows") {
  const Igrf& igrf = Igrf::igrf14();
  std::ifstream in(kDataDir + "reference_values.csv");
  REQUIRE(in.good());
  std::string text;
  std::getline(in, text);
  const auto header = splitCsv(text);
  const auto col = [&](const char* name) {
    const auto it = std::find(header.begin(), header.end(), name);
    REQUIRE(it != header.end());
    return static_cast<std::size_t>(it - header.begin());
  };
  const std::size_t id = col("row_id"), sys = col("coord_system"), date = col("date"),
                    kind = col("date_kind"), lat = col("latitude_deg"), lon = col("longitude_deg"),
                    alt = col("altitude_km"), rad = col("radius_km"), cx = col("x_north_nT"),
                    cy = col("y_east_nT"), cz = col("z_down_nT"), cf = col("f_nT");
  MaxError pyigrf, noaa, syn_gd, syn_gc;
  int rows = 0, counts[4] = {0, 0, 0, 0};
  while (std::getline(in, text)) {
    const auto v = splitCsv(text);
    REQUIRE(v.size() == header.size());
    ++rows;
    const double year =
        v[kind] == "calendar_date" ? decimalYearOfDate(v[date]) : std::stod(v[date]);
    const bool geodetic = v[sys] == "geodetic_wgs84";
    REQUIRE((geodetic || v[sys] == "geocentric"));
    const FieldNED b =
        geodetic
            ? igrf.field({std::stod(v[lat]), std::stod(v[lon]), std::stod(v[alt]) * 1e3}, year)
            : igrf.fieldGeocentric(std::stod(v[rad]), std::stod(v[lat]), std::stod(v[lon]), year);
    const double f_ref = v[cf].empty() ? std::nan("") : std::stod(v[cf]);
    const std::string& row = v[id];
    const int set = row.rfind("pyigrf-", 0) == 0         ? 0
                    : row.rfind("noaa-", 0) == 0         ? 1
                    : row.rfind("igrf14syn-gd-", 0) == 0 ? 2
                    : row.rfind("igrf14syn-gc-", 0) == 0 ? 3
                                                         : -1;
    REQUIRE(set >= 0);
    MaxError* sets[4] = {&pyigrf, &noaa, &syn_gd, &syn_gc};
    sets[set]->add(b, std::stod(v[cx]), std::stod(v[cy]), std::stod(v[cz]), f_ref, row);
    ++counts[set];
  }
  REQUIRE(rows == 191);
  CHECK(counts[0] == 12);
  CHECK(counts[1] == 75);
  CHECK(counts[2] == 52);
  CHECK(counts[3] == 52);
  WARN("pyigrf " << pyigrf.report());
  WARN("noaa " << noaa.report());
  WARN("igrf14syn-gd " << syn_gd.report());
  WARN("igrf14syn-gc " << syn_gc.report());
  CHECK(pyigrf.max() <= 0.1);
  // NOAA prints 0.1 nT (±0.05 nT rounding) and does not state its date convention. Of the
  // conventions tried, (doy − 1)/days_in_year fits best (max 0.1445 nT, Y of Addis Ababa
  // 1905-08-02); doy/days_in_year gives 0.30, (doy − 0.5)/days_in_year 0.17,
  // (doy − 1)/365.25 0.18, month/12 + day/365.25 0.33, 06:00 instead of 00:00 0.10, the decimal
  // year rounded to 3 decimals 0.11 and to 2 decimals 0.48: no convention brings it to 0.05.
  // Every other set meets 0.1 nT; this one alone gets 0.15 nT (measured 0.1445 nT).
  CHECK(noaa.max() <= 0.15);
  CHECK(syn_gd.max() <= 0.1);
  CHECK(syn_gc.max() <= 0.1);
}

TEST_CASE("coefficients follow the table in time") {
  const Igrf& igrf = Igrf::igrf14();
  using auvmag::geomag::coefficientIndex;
  CHECK(igrf.firstYear() == 1900.0);
  CHECK(igrf.lastYear() == 2030.0);
  // igrf14coeffs.txt: g(1,0) = −29403.41 (2020), −29350.0 (2025), SV +12.6 nT/yr.
  CHECK(igrf.coefficients(2020.0).g_nT[coefficientIndex(1, 0)] == Approx(-29403.41).margin(1e-9));
  CHECK(igrf.coefficients(2022.5).g_nT[coefficientIndex(1, 0)] ==
        Approx((-29403.41 - 29350.0) / 2).margin(1e-9));
  CHECK(igrf.coefficients(2030.0).g_nT[coefficientIndex(1, 0)] ==
        Approx(-29350.0 + 5 * 12.6).margin(1e-9));
  // Degree 10 up to 1995; between 1995 and 2000 the n = 11–13 terms grow from zero
  // (igrf14syn): h(13,13) is −0.9 nT in 2000.0.
  CHECK(igrf.coefficients(1994.9).degree == 10);
  CHECK(igrf.coefficients(1997.5).degree == 13);
  CHECK(igrf.coefficients(1997.5).h_nT[coefficientIndex(13, 13)] == Approx(-0.45).margin(1e-12));
  // After 2025 only degrees 1–8 have SV: g(13,13) stays at its 2025 value −0.4 nT.
  CHECK(igrf.coefficients(2029.0).g_nT[coefficientIndex(13, 13)] == Approx(-0.4).margin(1e-12));
}

TEST_CASE("years outside 1900.0–2030.0 are refused with the valid range") {
  const Igrf& igrf = Igrf::igrf14();
  const GeodeticPoint p{43.0, 6.0, -100.0};
  for (double year : {1899.999, 2030.001, 2035.0, -1.0, std::nan("")}) {
    INFO(year);
    REQUIRE_THROWS_AS(igrf.field(p, year), auvmag::Error);
    REQUIRE_THROWS_WITH(igrf.field(p, year),
                        Catch::Matchers::EndsWith(
                            " is outside the range of IGRF-14, valid from 1900-01-01T00:00:00.000Z "
                            "to 2030-01-01T00:00:00.000Z (decimal years 1900.0 to 2030.0)"));
    REQUIRE_THROWS_AS(igrf.fieldGeocentric(6371.2, 43.0, 6.0, year), auvmag::Error);
    REQUIRE_THROWS_AS(igrf.field(std::vector<GeodeticPoint>{p, p}, {2020.0, year}), auvmag::Error);
  }
  // The exact time, not a decimal year rounded to 2030.0000.
  REQUIRE_THROWS_WITH(igrf.field(p, 2030.00001),
                      Catch::Matchers::StartsWith("2030-01-01T00:05:15.360Z is outside"));
  const double one_second_late_s = auvmag::unixFromCivil(2030, 1, 1) + 1.0;
  REQUIRE_THROWS_WITH(igrf.requireValidTime(one_second_late_s, "the log's sample 7 of 9"),
                      "the log's sample 7 of 9: 2030-01-01T00:00:01.000Z is outside the range of "
                      "IGRF-14, valid from 1900-01-01T00:00:00.000Z to 2030-01-01T00:00:00.000Z "
                      "(decimal years 1900.0 to 2030.0)");
  CHECK_NOTHROW(igrf.requireValidTime(auvmag::unixFromCivil(2030, 1, 1), "the end"));
  CHECK_NOTHROW(igrf.field(p, 1900.0));
  CHECK_NOTHROW(igrf.field(p, 2030.0));
  REQUIRE_THROWS_AS(igrf.field({90.5, 0.0, 0.0}, 2020.0), auvmag::Error);
  REQUIRE_THROWS_AS(igrf.field(std::vector<GeodeticPoint>{p, p, p}, {2020.0, 2021.0}),
                    auvmag::Error);
}

TEST_CASE("the field is continuous across epochs") {
  const Igrf& igrf = Igrf::igrf14();
  for (double epoch : {2020.0, 2025.0, 1995.0, 2000.0}) {
    for (const GeodeticPoint& p :
         {GeodeticPoint{43.0, 6.0, -200.0}, GeodeticPoint{-60.0, 140.0, 0.0},
          GeodeticPoint{80.0, -100.0, 0.0}}) {
      const FieldNED before = igrf.field(p, epoch - 0.001);
      const FieldNED at = igrf.field(p, epoch);
      // Secular variation is below ~200 nT/yr: at most 0.2 nT in 0.001 yr, plus rounding.
      const double sv_bound_nT = 200.0 * 0.001 + 1e-6;
      INFO("epoch " << epoch << " lat " << p.lat_deg);
      CHECK(std::abs(at.north_nT - before.north_nT) < sv_bound_nT);
      CHECK(std::abs(at.east_nT - before.east_nT) < sv_bound_nT);
      CHECK(std::abs(at.down_nT - before.down_nT) < sv_bound_nT);
      // The model is linear on [epoch − 5, epoch]: approaching the epoch, the last 0.001 yr
      // step equals the one before it unless the value jumps at the epoch.
      const FieldNED before2 = igrf.field(p, epoch - 0.002);
      CHECK(std::abs((at.north_nT - before.north_nT) - (before.north_nT - before2.north_nT)) <
            1e-6);
      CHECK(std::abs((at.east_nT - before.east_nT) - (before.east_nT - before2.east_nT)) < 1e-6);
      CHECK(std::abs((at.down_nT - before.down_nT) - (before.down_nT - before2.down_nT)) < 1e-6);
    }
  }
}

TEST_CASE("the poles give finite, continuous values") {
  const Igrf& igrf = Igrf::igrf14();
  for (double sign : {1.0, -1.0}) {
    for (double lon : {0.0, 6.0, 123.0, -77.0}) {
      for (double height_m : {0.0, -500.0, 400e3}) {
        const FieldNED pole = igrf.field({sign * 90.0, lon, height_m}, 2024.5);
        const FieldNED near = igrf.field({sign * 89.99999, lon, height_m}, 2024.5);
        INFO("lat " << sign * 90 << " lon " << lon << " h " << height_m);
        REQUIRE(std::isfinite(pole.north_nT));
        REQUIRE(std::isfinite(pole.east_nT));
        REQUIRE(std::isfinite(pole.down_nT));
        CHECK(std::abs(pole.total_nT - near.total_nT) < 0.01);
        CHECK(std::hypot(pole.north_nT, pole.east_nT) ==
              Approx(std::hypot(near.north_nT, near.east_nT)).margin(0.01));
        // Along the meridian the components themselves have a limit (1.1 m away here).
        CHECK(std::abs(pole.north_nT - near.north_nT) < 0.05);
        CHECK(std::abs(pole.east_nT - near.east_nT) < 0.05);
        CHECK(std::abs(pole.down_nT - near.down_nT) < 0.01);
      }
      const FieldNED gc = igrf.fieldGeocentric(6371.2, sign * 90.0, lon, 2024.5);
      const FieldNED gc_near = igrf.fieldGeocentric(6371.2, sign * 89.99999, lon, 2024.5);
      CHECK(std::abs(gc.total_nT - gc_near.total_nT) < 0.01);
      CHECK(std::abs(gc.east_nT - gc_near.east_nT) < 0.05);
    }
    // The horizontal field at a pole is one vector: seen from meridian λ its north/east
    // components rotate with λ, so their magnitude is the same for every λ.
    const FieldNED a = igrf.field({sign * 90.0, 0.0, 0.0}, 2024.5);
    const FieldNED b = igrf.field({sign * 90.0, 90.0, 0.0}, 2024.5);
    CHECK(std::hypot(a.north_nT, a.east_nT) ==
          Approx(std::hypot(b.north_nT, b.east_nT)).margin(1e-6));
  }
}

TEST_CASE("the vector overload equals the single-point one") {
  const Igrf& igrf = Igrf::igrf14();
  std::vector<GeodeticPoint> points;
  std::vector<double> years;
  for (int i = 0; i < 200; ++i) {
    points.push_back({43.0 + 0.0005 * i, 6.0 + 0.0003 * i, -10.0 - 2.0 * i});
    // Runs of equal years, steps within an interval and across 2020.0 and 2025.0.
    years.push_back(i < 50 ? 2024.3 : i < 100 ? 2024.3 + 1e-6 * i : 2019.99 + 0.06 * (i - 100));
  }
  const auto many = igrf.field(points, years);
  const auto totals = igrf.totalField(points, years);
  const auto one_time = igrf.field(points, std::vector<double>{2024.3});
  REQUIRE(many.size() == points.size());
  double max_diff_nT = 0;
  for (std::size_t i = 0; i < points.size(); ++i) {
    const FieldNED single = igrf.field(points[i], years[i]);
    max_diff_nT =
        std::max({max_diff_nT, std::abs(many[i].north_nT - single.north_nT),
                  std::abs(many[i].east_nT - single.east_nT),
                  std::abs(many[i].down_nT - single.down_nT), std::abs(totals[i] - single.total_nT),
                  std::abs(one_time[i].total_nT - igrf.field(points[i], 2024.3).total_nT)});
  }
  INFO("max difference " << max_diff_nT << " nT");
  CHECK(max_diff_nT < 1e-9);
  CHECK(igrf.field(std::vector<GeodeticPoint>{}, std::vector<double>{2020.0}).empty());
}

TEST_CASE("a day-long dive's points, shared out over the cores, give each point's own field") {
  const Igrf& igrf = Igrf::igrf14();
  // 10 Hz for 3 h: several pieces of work, one time per point as in a log.
  const std::size_t n = 108000;
  std::vector<GeodeticPoint> points(n);
  std::vector<double> years(n);
  for (std::size_t i = 0; i < n; ++i) {
    points[i] = {43.0 + 1e-6 * static_cast<double>(i % 9000), 5.9 + 2e-6 * static_cast<double>(i),
                 -30.0 - 0.001 * static_cast<double>(i % 5000)};
    years[i] = 2024.33 + static_cast<double>(i) * 0.1 / (365.25 * 86400);
  }
  const std::vector<double> totals = igrf.totalField(points, years);
  std::size_t differing = 0;
  for (std::size_t i = 0; i < n; ++i)
    if (totals[i] != igrf.field(points[i], years[i]).total_nT) ++differing;
  CHECK(differing == 0);  // bit for bit: no approximation, no order dependence

  // Two bad points in different pieces: the error is the first one's, as a loop would give.
  points[70000].height_m = -50e3;
  points[100000].height_m = -60e3;
  CHECK_THROWS_WITH(igrf.totalField(points, years), Catch::Contains("-50000"));
}

// An independent implementation of every step: GeographicLib's Clenshaw summation (Schmidt
// normalisation) of the same coefficients, gradient in geocentric Cartesian, rotated to the
// WGS84 north/east/up frame by GeographicLib::Geocentric. B = −a∇V as in its MagneticModel.
TEST_CASE("agrees with GeographicLib::SphericalHarmonic over the globe") {
  const Igrf& igrf = Igrf::igrf14();
  const int N = auvmag::geomag::kMaxDegree;
  const GeographicLib::Geocentric& earth = GeographicLib::Geocentric::WGS84();
  std::mt19937_64 rng(14);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  double max_diff_nT = 0;
  for (double year : {1900.0, 1947.3, 1997.5, 2024.5, 2029.9}) {
    const auvmag::geomag::Coefficients c = igrf.coefficients(year);
    std::vector<double> C(GeographicLib::SphericalEngine::coeff::Csize(N, N), 0.0);
    std::vector<double> S(GeographicLib::SphericalEngine::coeff::Ssize(N, N), 0.0);
    for (int m = 0; m <= N; ++m)
      for (int n = m; n <= N; ++n) {
        const int k = m * N - m * (m - 1) / 2 + n;  // GeographicLib's column-major index
        C[k] = c.g_nT[auvmag::geomag::coefficientIndex(n, m)];
        if (m > 0) S[k - (N + 1)] = c.h_nT[auvmag::geomag::coefficientIndex(n, m)];
      }
    const double a_km = Igrf::kReferenceRadius_km;
    const GeographicLib::SphericalHarmonic harm(C, S, N, a_km,
                                                GeographicLib::SphericalHarmonic::SCHMIDT);
    std::vector<double> M(9);
    for (int i = 0; i < 400; ++i) {
      const double lat = i < 4 ? 89.9 + 0.1 * u(rng) : -90.0 + 180.0 * u(rng);
      const GeodeticPoint p{lat, -180.0 + 360.0 * u(rng), -6000.0 + 1e6 * u(rng)};
      double x, y, z, gx, gy, gz;
      earth.Forward(p.lat_deg, p.lon_deg, p.height_m, x, y, z, M);
      harm(x * 1e-3, y * 1e-3, z * 1e-3, gx, gy, gz);
      const double bx = -a_km * gx, by = -a_km * gy, bz = -a_km * gz;
      const FieldNED b = igrf.field(p, year);
      max_diff_nT =
          std::max({max_diff_nT, std::abs(b.east_nT - (M[0] * bx + M[3] * by + M[6] * bz)),
                    std::abs(b.north_nT - (M[1] * bx + M[4] * by + M[7] * bz)),
                    std::abs(b.down_nT + (M[2] * bx + M[5] * by + M[8] * bz))});
    }
  }
  INFO("max difference from GeographicLib " << max_diff_nT << " nT");
  CHECK(max_diff_nT < 1e-6);
}

TEST_CASE("heights outside -20 km to 10,000 km are refused, not extrapolated to 6e19 nT") {
  const Igrf& igrf = Igrf::igrf14();
  for (double h : {-7000e3, -20.001e3, 10000.001e3}) {
    INFO(h);
    REQUIRE_THROWS_WITH(igrf.field(GeodeticPoint{43.0, 6.0, h}, 2024.0),
                        Catch::Matchers::Contains("is outside the model's domain, -20 km to "
                                                  "10,000 km above the ellipsoid"));
  }
  // The edges themselves, a deep trench and a high satellite, are inside.
  for (double h : {-20e3, -10935.0, 10000e3}) {
    REQUIRE(igrf.field(GeodeticPoint{43.0, 6.0, h}, 2024.0).total_nT > 0.0);
  }
}
