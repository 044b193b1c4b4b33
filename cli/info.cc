// indoorkit info: a summary of a model or an OSM file.
#include <iomanip>
#include <iostream>
#include <map>
#include <sstream>

#include "common.h"
#include "indoorkit/export/export.h"
#include "indoorkit/navmodel/error.h"
#include "indoorkit/navmodel/io.h"
#include "indoorkit/navmodel/osm.h"

namespace indoorkit::cli {

namespace {

bool LooksLikeOsm(const std::string& path) {
  const std::string head = ReadFileToString(path).substr(0, 4096);
  return head.find("<osm") != std::string::npos;
}

void PrintOsm(const std::string& path) {
  Report report;
  const OsmData d = ReadOsm(path, {}, &report);
  std::cout << path << ": OSM XML 0.6, " << d.node_count << " nodes, " << d.way_count << " ways, "
            << d.relation_count << " relations\n";
  std::cout << d.buildings.size() + d.dropped_buildings.size() << " building(s) tagged, " << d.buildings.size()
            << " with geometry";
  for (const auto& k : d.dropped_buildings) std::cout << "; " << k << " dropped (see findings)";
  std::cout << ":\n";
  for (const auto& b : d.buildings) {
    const Vec2 c = b.CentroidLonLat();
    auto tag = [&](const char* k) {
      auto it = b.tags.find(k);
      return it == b.tags.end() ? std::string() : it->second;
    };
    std::cout << "  " << std::left << std::setw(18) << b.Key() << std::right << " " << std::setw(9) << FormatFixed(b.AreaM2(), 1)
              << " m2  centroid " << FormatFixed(c.y(), 6) << "," << FormatFixed(c.x(), 6);
    if (!tag("building").empty()) std::cout << "  building=" << tag("building");
    if (!tag("building:levels").empty()) std::cout << " levels=" << tag("building:levels");
    if (!tag("name").empty()) std::cout << " name=\"" << tag("name") << "\"";
    if (b.origin != "osm") std::cout << " (" << b.origin << ")";
    size_t holes = 0;
    for (const auto& p : b.parts) holes += p.holes.size();
    if (b.parts.size() > 1 || holes) std::cout << " parts=" << b.parts.size() << " holes=" << holes;
    std::cout << "\n";
  }
  if (!d.indoor_parts.empty()) {
    std::map<std::string, int> kinds;
    for (const auto& p : d.indoor_parts) ++kinds[p.kind];
    std::cout << d.indoor_parts.size() << " indoor part(s):";
    for (const auto& [k, n] : kinds) std::cout << " " << k << "=" << n;
    std::cout << "\n";
  }
  if (!d.doors.empty()) std::cout << d.doors.size() << " door node(s)\n";
  std::cout << report.findings().size() << " finding(s)\n";
  GetConsole().Findings(report, path);
}

void PrintModel(const std::string& path) {
  Report report;
  const Building b = ReadModel(path, &report);
  std::cout << path << ": building \"" << b.id << "\"" << (b.name.empty() ? "" : " (" + b.name + ")") << "\n";
  if (b.georeference) {
    const auto& g = *b.georeference;
    std::cout << "  georeference: origin " << FormatFixed(g.origin_lat_deg(), 7) << ","
              << FormatFixed(g.origin_lon_deg(), 7) << " h=" << FormatFixed(g.origin_height_m(), 1) << " m, "
              << g.CrsName() << " (" << g.EpsgName() << ")\n";
  } else {
    std::cout << "  not georeferenced\n";
  }
  if (!b.footprint.outer.empty())
    std::cout << "  footprint: " << FormatFixed(Area(b.footprint), 1) << " m2, " << b.footprint.outer.size()
              << " vertices, " << b.footprint.holes.size() << " hole(s)\n";
  double total = 0;
  for (const auto& s : b.storeys) {
    std::map<std::string, int> kinds;
    double area = 0;
    for (const auto& sp : s.spaces) {
      ++kinds[SpaceKindName(sp.kind)];
      area += Area(sp.polygon);
    }
    std::map<std::string, int> ok;
    for (const auto& o : s.openings) ++ok[OpeningKindName(o.kind)];
    total += area;
    std::cout << "  storey " << s.index << (s.name.empty() ? "" : " \"" + s.name + "\"") << ": elevation "
              << FormatFixed(s.elevation_m, 2) << " m, height " << FormatFixed(s.height_m, 2) << " m, "
              << s.spaces.size() << " spaces (";
    bool first = true;
    for (const auto& [k, n] : kinds) {
      std::cout << (first ? "" : ", ") << k << " " << n;
      first = false;
    }
    std::cout << "), " << FormatFixed(area, 1) << " m2, " << s.walls.size() << " walls, openings (";
    first = true;
    for (const auto& [k, n] : ok) {
      std::cout << (first ? "" : ", ") << k << " " << n;
      first = false;
    }
    std::cout << "), " << s.stairs.size() << " stair(s)";
    if (s.viewpoint)
      std::cout << ", viewpoint " << FormatFixed(s.viewpoint->position.x(), 1) << ","
                << FormatFixed(s.viewpoint->position.y(), 1) << " facing " << FormatFixed(s.viewpoint->facing_deg, 1) << " deg";
    std::cout << "\n";
  }
  std::cout << "  total: " << b.storeys.size() << " storeys, " << b.SpaceCount() << " spaces, "
            << FormatFixed(total, 1) << " m2\n";
  GetConsole().Findings(report, path);
}

}  // namespace

std::function<int()> SetupInfo(CLI::App* app) {
  auto path = std::make_shared<std::string>();
  app->add_option("FILE", *path, "A model (.indoor.json, .geojson) or an OSM XML file")->required();
  app->footer("Examples:\n  indoorkit info samples/worlds/din-01/truth.indoor.json\n  indoorkit info city.osm\n");
  return [path]() {
    if (LooksLikeOsm(*path)) PrintOsm(*path);
    else PrintModel(*path);
    return kExitOk;
  };
}

}  // namespace indoorkit::cli
