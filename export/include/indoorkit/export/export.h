#pragma once
/// \brief One entry point for every export format (`indoorkit export`).
#include <string>
#include <vector>

#include "indoorkit/navmodel/model.h"
#include "indoorkit/navmodel/report.h"

namespace indoorkit {

struct ExportFormat {
  std::string name;       ///< as given to --format
  std::string extension;  ///< of the file written, with the dot
  std::string description;
};

/// The formats this build writes.
const std::vector<ExportFormat>& ExportFormats();
/// Throws UnsupportedFormatError for an unknown name.
const ExportFormat& FindExportFormat(const std::string& name);

/// Writes `building` in `format` to `path`, atomically. Throws InputError for a model the
/// format cannot carry (e.g. not georeferenced), IoError on write failure.
void ExportBuilding(const Building& building, const std::string& format, const std::string& path,
                    Report* report = nullptr);

/// Reads a model from its native file or from GeoJSON, by content.
Building ReadModel(const std::string& path, Report* report = nullptr);

}  // namespace indoorkit
