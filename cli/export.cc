// indoorkit export: a model in standard formats.
#include <filesystem>
#include <iostream>

#include "common.h"
#include "indoorkit/export/export.h"
#include "indoorkit/navmodel/error.h"

namespace indoorkit::cli {

std::function<int()> SetupExport(CLI::App* app) {
  struct Args {
    std::string model, out;
    std::vector<std::string> formats;
  };
  auto a = std::make_shared<Args>();
  std::vector<std::string> names;
  for (const auto& f : ExportFormats()) names.push_back(f.name);
  app->add_option("MODEL", a->model, "A model (.indoor.json or .geojson)")->required();
  app->add_option("-f,--format", a->formats, "Format(s) to write")->required()->check(CLI::IsMember(names));
  app->add_option("-o,--output", a->out, "Output file; a directory when several formats are given")->required();
  std::string footer = "Formats:\n";
  for (const auto& f : ExportFormats()) footer += "  " + f.name + " (" + f.extension + "): " + f.description + "\n";
  footer += "Examples:\n  indoorkit export model.indoor.json --format geojson -o model.geojson\n"
            "  indoorkit export model.indoor.json -f citygml2 -f indoorgml -f gltf -o out/\n"
            "Coordinates: CityGML, CityJSON and IndoorGML in the UTM/UPS zone of the model (EPSG\n"
            "258zz in Europe), GeoJSON and OSM in WGS84, glTF/OBJ in local metres (y up).\n"
            "See docs/exports.md for what each format carries.\n";
  app->footer(footer);
  return [a]() {
    Report report;
    const Building b = ReadModel(a->model, &report);
    GetConsole().Findings(report, a->model);
    Report written;
    if (a->formats.size() == 1 && !std::filesystem::is_directory(a->out)) {
      ExportBuilding(b, a->formats[0], a->out, &written);
      GetConsole().Findings(written, a->out);
      std::cout << a->out << "\n";
      return kExitOk;
    }
    std::error_code ec;
    std::filesystem::create_directories(a->out, ec);
    if (ec) throw IoError(a->out, "cannot create directory: " + ec.message());
    std::string stem = std::filesystem::path(a->model).filename().string();
    for (const char* ext : {".indoor.json", ".geojson", ".json"})
      if (stem.size() > std::string(ext).size() && stem.compare(stem.size() - std::string(ext).size(), std::string::npos, ext) == 0) {
        stem = stem.substr(0, stem.size() - std::string(ext).size());
        break;
      }
    // All or nothing: if one format fails, the files this run already wrote are removed.
    std::vector<std::string> done;
    try {
      for (const auto& name : a->formats) {
        const std::string path = (std::filesystem::path(a->out) / (stem + FindExportFormat(name).extension)).string();
        Report one;
        ExportBuilding(b, name, path, &one);
        GetConsole().Findings(one, path);
        done.push_back(path);
        if (name == "obj") done.push_back(std::filesystem::path(path).replace_extension(".mtl").string());
      }
    } catch (...) {
      for (const auto& p : done) std::filesystem::remove(p, ec);
      throw;
    }
    for (const auto& p : done) std::cout << p << "\n";
    return kExitOk;
  };
}

}  // namespace indoorkit::cli
