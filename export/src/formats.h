#pragma once
// The writers behind ExportBuilding, one per format; each writes atomically to `path`.
#include <string>

#include "indoorkit/navmodel/model.h"
#include "indoorkit/navmodel/report.h"

namespace indoorkit::exporter {

void WriteCityGml2(const Building& b, const std::string& path, Report* report);
void WriteCityGml3(const Building& b, const std::string& path, Report* report);
void WriteCityJson(const Building& b, const std::string& path, Report* report);
void WriteIndoorGml(const Building& b, const std::string& path, Report* report);
void WriteOsmIndoor(const Building& b, const std::string& path, Report* report);
void WriteGlb(const Building& b, const std::string& path, Report* report);
void WriteObj(const Building& b, const std::string& path, Report* report);
void WriteGraphMl(const Building& b, const std::string& path, Report* report);
void WriteGraphGeoJson(const Building& b, const std::string& path, Report* report);
void WritePgRouting(const Building& b, const std::string& path, Report* report);
void WriteOsmRouting(const Building& b, const std::string& path, Report* report);

}  // namespace indoorkit::exporter
