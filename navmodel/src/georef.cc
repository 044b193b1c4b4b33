#include "indoorkit/navmodel/georef.h"

#include <GeographicLib/Geodesic.hpp>
#include <GeographicLib/LocalCartesian.hpp>
#include <GeographicLib/UTMUPS.hpp>

#include <cmath>

#include "indoorkit/navmodel/error.h"

namespace indoorkit {

struct Georeference::Impl {
  GeographicLib::LocalCartesian lc;
};

namespace {
// The ETRS89 extent (EPSG area 1298), simplified to its bounding box.
bool InEtrs89Area(double lat, double lon) {
  return lat >= 32.88 && lat <= 84.73 && lon >= -16.1 && lon <= 40.18;
}
}  // namespace

Georeference Georeference::FromOrigin(double lat_deg, double lon_deg, double height_m) {
  IK_CHECK_MSG(std::isfinite(lat_deg) && std::isfinite(lon_deg) && std::isfinite(height_m),
               "origin must be finite");
  IK_CHECK_MSG(lat_deg >= -90 && lat_deg <= 90, "latitude " << lat_deg << " out of range");
  IK_CHECK_MSG(lon_deg >= -180 && lon_deg <= 180, "longitude " << lon_deg << " out of range");
  Georeference g;
  g.lat_ = lat_deg;
  g.lon_ = lon_deg;
  g.h_ = height_m;
  auto impl = std::make_shared<Impl>();
  impl->lc.Reset(lat_deg, lon_deg, height_m);
  g.impl_ = impl;
  g.zone_ = GeographicLib::UTMUPS::StandardZone(lat_deg, lon_deg);
  g.north_ = lat_deg >= 0;
  g.etrs89_ = g.zone_ != 0 && InEtrs89Area(lat_deg, lon_deg) && g.north_ && g.zone_ >= 28 &&
              g.zone_ <= 38;
  return g;
}

int Georeference::epsg() const {
  if (zone_ == 0) return north_ ? 32661 : 32761;  // WGS 84 / UPS North (N,E) / South
  if (etrs89_) return 25800 + zone_;
  return (north_ ? 32600 : 32700) + zone_;
}

std::string Georeference::EpsgName() const { return "EPSG:" + std::to_string(epsg()); }
std::string Georeference::EpsgUrn() const {
  return "urn:ogc:def:crs:EPSG::" + std::to_string(epsg());
}

std::string Georeference::CrsName() const {
  if (zone_ == 0) return north_ ? "WGS 84 / UPS North (N,E)" : "WGS 84 / UPS South (N,E)";
  return std::string(etrs89_ ? "ETRS89" : "WGS 84") + " / UTM zone " + std::to_string(zone_) +
         (north_ ? "N" : "S");
}

Eigen::Vector3d Georeference::Wgs84FromLocal(const Eigen::Vector3d& enu) const {
  IK_CHECK(impl_);
  double lat, lon, h;
  impl_->lc.Reverse(enu.x(), enu.y(), enu.z(), lat, lon, h);
  return {lon, lat, h};
}

Eigen::Vector3d Georeference::LocalFromWgs84(const Eigen::Vector3d& llh) const {
  IK_CHECK(impl_);
  double x, y, z;
  impl_->lc.Forward(llh.y(), llh.x(), llh.z(), x, y, z);
  return {x, y, z};
}

Eigen::Vector2d Georeference::Wgs84FromLocal(const Eigen::Vector2d& en) const {
  const Eigen::Vector3d r = Wgs84FromLocal(Eigen::Vector3d(en.x(), en.y(), 0));
  return {r.x(), r.y()};
}

Eigen::Vector2d Georeference::LocalFromWgs84(const Eigen::Vector2d& ll) const {
  // The point on the ellipsoid at the origin's height, projected onto the local plane: the
  // 2D local frame is the tangent plane, so z (curvature drop) is ignored.
  const Eigen::Vector3d r = LocalFromWgs84(Eigen::Vector3d(ll.x(), ll.y(), h_));
  return {r.x(), r.y()};
}

Eigen::Vector3d Georeference::ProjectedFromLocal(const Eigen::Vector3d& enu) const {
  const Eigen::Vector3d llh = Wgs84FromLocal(enu);
  int zone;
  bool north;
  double x, y;
  GeographicLib::UTMUPS::Forward(llh.y(), llh.x(), zone, north, x, y, zone_);
  // Keep the hemisphere of the origin (false northing of the origin's zone) across the equator.
  if (zone_ != 0 && north != north_) y += north_ ? -10000000.0 : 10000000.0;
  return {x, y, llh.z()};
}

Eigen::Vector3d Georeference::LocalFromProjected(const Eigen::Vector3d& enh) const {
  double lat, lon;
  GeographicLib::UTMUPS::Reverse(zone_, north_, enh.x(), enh.y(), lat, lon);
  return LocalFromWgs84(Eigen::Vector3d(lon, lat, enh.z()));
}

double Georeference::GridConvergenceRad() const {
  const Eigen::Vector3d a = ProjectedFromLocal({0, 0, 0});
  const Eigen::Vector3d b = ProjectedFromLocal({100, 0, 0});
  return std::atan2(b.y() - a.y(), b.x() - a.x());
}

double GeodesicDistanceM(double lat1, double lon1, double lat2, double lon2) {
  double s12;
  GeographicLib::Geodesic::WGS84().Inverse(lat1, lon1, lat2, lon2, s12);
  return s12;
}

}  // namespace indoorkit
