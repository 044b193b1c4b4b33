#include "indoorkit/export/export.h"

#include <algorithm>

#include "indoorkit/export/geojson.h"
#include "indoorkit/navmodel/error.h"
#include "indoorkit/navmodel/io.h"

namespace indoorkit {

const std::vector<ExportFormat>& ExportFormats() {
  static const std::vector<ExportFormat> formats = {
      {"geojson", ".geojson", "GeoJSON (RFC 7946, WGS84): building, levels, spaces, walls, openings"},
      {"native", ".indoor.json", "IndoorKit native model (docs/native-format.md)"},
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

void ExportBuilding(const Building& b, const std::string& format, const std::string& path, Report*) {
  const ExportFormat& f = FindExportFormat(format);
  std::string content;
  if (f.name == "geojson") content = BuildingToGeoJson(b);
  else if (f.name == "native") content = BuildingToJson(b);
  WriteFileAtomic(path, content);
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
