#include "indoorkit/export/export.h"

#include <algorithm>

#include "formats.h"
#include "indoorkit/export/geojson.h"
#include "indoorkit/navmodel/error.h"
#include "indoorkit/navmodel/io.h"

namespace indoorkit {

const std::vector<ExportFormat>& ExportFormats() {
  static const std::vector<ExportFormat> formats = {
      {"geojson", ".geojson", "GeoJSON (RFC 7946, WGS84): building, levels, spaces, walls, openings"},
      {"native", ".indoor.json", "IndoorKit native model (docs/native-format.md)"},
      {"citygml2", ".citygml2.gml", "CityGML 2.0 LOD4: building lod2Solid, rooms with lod4Solid, wall/floor/ceiling surfaces, doors, windows"},
      {"citygml3", ".citygml3.gml", "CityGML 3.0: building, storeys, building rooms (lod3), boundaries with door and window surfaces"},
      {"cityjson", ".city.json", "CityJSON 2.0: Building, BuildingStorey, BuildingRoom with semantic surfaces"},
      {"indoorgml", ".indoorgml.gml", "IndoorGML 1.0: cell spaces and boundaries, space layer with states and transitions"},
      {"osm", ".osm", "OSM XML, Simple Indoor Tagging (indoor=room|corridor|area|door, level, ref, name)"},
      {"gltf", ".glb", "glTF 2.0 binary: a mesh per space, walls with thickness, floor slabs (y up, local metres)"},
      {"obj", ".obj", "Wavefront OBJ with an .mtl: the same meshes as gltf (y up, local metres)"},
      {"graphml", ".graphml", "the walkable network as GraphML (networkx, Gephi, yEd): nodes, edges with length_m, time_s, flags"},
      {"graph-geojson", ".graph.geojson", "the walkable network as GeoJSON points and lines (WGS84)"},
      {"pgrouting", ".pgrouting.sql", "SQL that creates and fills a pgRouting edge table (id, source, target, cost, reverse_cost, geom)"},
      {"osm-routing", ".routing.osm", "the walkable network as OSM footways and steps with level tags"},
  };
  return formats;
}

const ExportFormat& FindExportFormat(const std::string& name) {
  for (const auto& f : ExportFormats())
    if (f.name == name) return f;
  std::string known;
  for (const auto& f : ExportFormats()) known += (known.empty() ? "" : ", ") + f.name;
  throw UnsupportedFormatError(name, "unknown export format (this build writes: " + known + ")");
}

void ExportBuilding(const Building& b, const std::string& format, const std::string& path, Report* report) {
  const ExportFormat& f = FindExportFormat(format);
  if (f.name == "geojson") WriteFileAtomic(path, BuildingToGeoJson(b));
  else if (f.name == "native") WriteFileAtomic(path, BuildingToJson(b));
  else if (f.name == "citygml2") exporter::WriteCityGml2(b, path, report);
  else if (f.name == "citygml3") exporter::WriteCityGml3(b, path, report);
  else if (f.name == "cityjson") exporter::WriteCityJson(b, path, report);
  else if (f.name == "indoorgml") exporter::WriteIndoorGml(b, path, report);
  else if (f.name == "osm") exporter::WriteOsmIndoor(b, path, report);
  else if (f.name == "gltf") exporter::WriteGlb(b, path, report);
  else if (f.name == "obj") exporter::WriteObj(b, path, report);
  else if (f.name == "graphml") exporter::WriteGraphMl(b, path, report);
  else if (f.name == "graph-geojson") exporter::WriteGraphGeoJson(b, path, report);
  else if (f.name == "pgrouting") exporter::WritePgRouting(b, path, report);
  else if (f.name == "osm-routing") exporter::WriteOsmRouting(b, path, report);
}

Building ReadModel(const std::string& path, Report* report) {
  const std::string text = ReadFileToString(path);
  const size_t p = text.find_first_not_of(" \t\r\n");
  if (p == std::string::npos) throw ParseError(path, "", "file is empty");
  if (text[p] != '{') throw UnsupportedFormatError(path, "not a model: expected a native .indoor.json or GeoJSON file");
  if (text.find("\"schema_version\"") != std::string::npos) return BuildingFromJson(text, path, report);
  if (text.find("\"FeatureCollection\"") != std::string::npos) return BuildingFromGeoJson(text, path, report);
  throw UnsupportedFormatError(path, "JSON but neither an IndoorKit model nor a GeoJSON FeatureCollection");
}

}  // namespace indoorkit
