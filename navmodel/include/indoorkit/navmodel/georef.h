#pragma once
/// \brief Ties the local frame to the Earth (DESIGN §2), with GeographicLib.
///
/// local: metres east-north-up at the origin (GeographicLib::LocalCartesian on WGS84).
/// projected: the UTM/UPS zone of the origin, always that zone for the whole building.
/// Inside Europe the projected CRS is named ETRS89 / UTM (EPSG 258zz); the ETRS89–WGS84
/// datum difference (< 1 m) is not applied: OSM coordinates carry no epoch either.
/// \code
///   auto g = Georeference::FromOrigin(48.7758, 9.1829, 250.0);
///   Vec2 en = g.LocalFromWgs84({9.18, 48.77});      // lon, lat -> local metres
///   Eigen::Vector3d utm = g.ProjectedFromLocal({10, 20, 0});
/// \endcode
#include <Eigen/Core>
#include <memory>
#include <string>

namespace indoorkit {

class Georeference {
 public:
  /// Origin in degrees and metres above the WGS84 ellipsoid. Throws CheckError if the
  /// latitude or longitude is out of range or not finite.
  static Georeference FromOrigin(double lat_deg, double lon_deg, double height_m = 0);

  double origin_lat_deg() const { return lat_; }
  double origin_lon_deg() const { return lon_; }
  double origin_height_m() const { return h_; }

  /// 0 for UPS, otherwise 1..60.
  int zone() const { return zone_; }
  bool northern() const { return north_; }
  /// True inside the ETRS89 area (Europe), where the EPSG code is 258zz.
  bool etrs89() const { return etrs89_; }
  int epsg() const;
  /// "EPSG:25832" style, and the OGC URN "urn:ogc:def:crs:EPSG::25832".
  std::string EpsgName() const;
  std::string EpsgUrn() const;
  /// "ETRS89 / UTM zone 32N", "WGS 84 / UTM zone 33S", "WGS 84 / UPS North (E,N)".
  std::string CrsName() const;

  /// x = lon, y = lat (GeoJSON order); z = ellipsoidal height.
  Eigen::Vector3d Wgs84FromLocal(const Eigen::Vector3d& enu) const;
  Eigen::Vector3d LocalFromWgs84(const Eigen::Vector3d& lon_lat_h) const;
  Eigen::Vector2d Wgs84FromLocal(const Eigen::Vector2d& en) const;
  Eigen::Vector2d LocalFromWgs84(const Eigen::Vector2d& lon_lat) const;
  /// x = easting, y = northing, z = height, in the origin's zone.
  Eigen::Vector3d ProjectedFromLocal(const Eigen::Vector3d& enu) const;
  Eigen::Vector3d LocalFromProjected(const Eigen::Vector3d& enh) const;

  /// Angle (radians, counter-clockwise) from local +x (east) to projected grid east at the
  /// origin: the meridian convergence seen from the local frame.
  double GridConvergenceRad() const;

 private:
  struct Impl;
  std::shared_ptr<const Impl> impl_;
  double lat_ = 0, lon_ = 0, h_ = 0;
  int zone_ = 0;
  bool north_ = true;
  bool etrs89_ = false;
};

/// Great-circle-free helper: geodesic distance in metres on WGS84 (GeographicLib::Geodesic).
double GeodesicDistanceM(double lat1_deg, double lon1_deg, double lat2_deg, double lon2_deg);

}  // namespace indoorkit
