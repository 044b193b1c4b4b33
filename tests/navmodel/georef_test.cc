// Geodesy round trips and published values (PROJ's gie style: tolerances in metres).
#include "indoorkit/navmodel/georef.h"

#include <gtest/gtest.h>

#include <cmath>

#include "indoorkit/navmodel/error.h"

namespace indoorkit {
namespace {

struct Place {
  const char* name;
  double lat, lon;
  int epsg;
};

// Expected EPSG codes: ETRS89 / UTM inside Europe, WGS 84 / UTM elsewhere, UPS at the poles;
// Bergen and Longyearbyen lie in the special zones 32V and 33X.
const Place kPlaces[] = {
    {"Stuttgart", 48.7758, 9.1829, 25832}, {"Berkeley", 37.8719, -122.2585, 32610},
    {"Sydney", -33.8688, 151.2093, 32756}, {"Quito", -0.1807, -78.4678, 32717},
    {"Bergen", 60.3913, 5.3221, 25832},    {"Longyearbyen", 78.2232, 15.6267, 25833},
    {"Suva", -18.1248, 178.4501, 32760},   {"McMurdo", -77.846, 166.676, 32758},
    {"North pole", 86.0, 10.0, 32661},     {"South pole", -85.0, 0.0, 32761},
    {"Moscow", 55.7558, 37.6173, 25837},   {"Tokyo", 35.6762, 139.6503, 32654},
};

TEST(Georeference, EpsgCodes) {
  for (const auto& p : kPlaces) {
    const auto g = Georeference::FromOrigin(p.lat, p.lon);
    EXPECT_EQ(g.epsg(), p.epsg) << p.name << " " << g.CrsName();
  }
}

TEST(Georeference, RoundTripsWithinOneMillimetreOverTenKilometres) {
  for (const auto& p : kPlaces) {
    const auto g = Georeference::FromOrigin(p.lat, p.lon, 300);
    for (double e : {-10000.0, -2500.0, 0.0, 777.7, 10000.0})
      for (double n : {-10000.0, 0.0, 4321.0, 10000.0})
        for (double u : {0.0, 55.5}) {
          const Eigen::Vector3d local(e, n, u);
          const Eigen::Vector3d back = g.LocalFromWgs84(g.Wgs84FromLocal(local));
          EXPECT_LT((back - local).norm(), 1e-3) << p.name << " " << e << "," << n;
          const Eigen::Vector3d back2 = g.LocalFromProjected(g.ProjectedFromLocal(local));
          EXPECT_LT((back2 - local).norm(), 1e-3) << p.name << " projected " << e << "," << n;
        }
  }
}

TEST(Georeference, PublishedValues) {
  // The origin of a UTM zone's central meridian on the equator: E 500000, N 0 (zone 31N).
  auto g = Georeference::FromOrigin(0.0, 3.0);
  Eigen::Vector3d p = g.ProjectedFromLocal({0, 0, 0});
  EXPECT_NEAR(p.x(), 500000.0, 1e-3);
  EXPECT_NEAR(p.y(), 0.0, 1e-3);
  // On the central meridian the northing is k0 times the meridian arc: WGS84's arc from the
  // equator to 45 degrees is 4 984 944.378 m, so N = 0.9996 * that (zone 32N, lon 9).
  g = Georeference::FromOrigin(45.0, 9.0);
  p = g.ProjectedFromLocal({0, 0, 0});
  EXPECT_NEAR(p.x(), 500000.0, 1e-3);
  EXPECT_NEAR(p.y(), 0.9996 * 4984944.378, 2e-3);
  // UPS: the pole sits at the false origin (2 000 000, 2 000 000).
  g = Georeference::FromOrigin(90.0, 0.0);
  p = g.ProjectedFromLocal({0, 0, 0});
  EXPECT_NEAR(p.x(), 2000000.0, 1e-3);
  EXPECT_NEAR(p.y(), 2000000.0, 1e-3);
  // One kilometre north in the local frame is one kilometre along the ground.
  g = Georeference::FromOrigin(48.7758, 9.1829);
  const Eigen::Vector2d ll = g.Wgs84FromLocal(Eigen::Vector2d(0, 1000));
  EXPECT_NEAR(GeodesicDistanceM(48.7758, 9.1829, ll.y(), ll.x()), 1000.0, 0.05);
}

TEST(Georeference, SouthernHemisphereKeepsItsFalseNorthingAcrossTheEquator) {
  const auto g = Georeference::FromOrigin(-0.0005, -78.0);  // 55 m south of the equator
  const Eigen::Vector3d a = g.ProjectedFromLocal({0, 0, 0});
  const Eigen::Vector3d b = g.ProjectedFromLocal({0, 200, 0});  // north of the equator
  EXPECT_NEAR(b.y() - a.y(), 200.0 * 0.9996, 0.5);
}

TEST(Georeference, RejectsBadOrigins) {
  EXPECT_THROW(Georeference::FromOrigin(91, 0), CheckError);
  EXPECT_THROW(Georeference::FromOrigin(0, 181), CheckError);
  EXPECT_THROW(Georeference::FromOrigin(std::nan(""), 0), CheckError);
}

}  // namespace
}  // namespace indoorkit
