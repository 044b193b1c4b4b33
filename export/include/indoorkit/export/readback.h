#pragma once
/// \brief Reads an exported file back into what it carries: rooms with their solids, the
/// building's exterior solid, doors and windows, ids, the graph of IndoorGML, and every
/// structural problem found on the way (dangling xlinks, broken duality, CityJSON rule
/// violations). The export tests compare this with the model; `indoorkit info` can show it.
///
/// \code
///   ExportContents c = ReadExport("out/model.citygml2.gml");
///   for (const auto& r : c.rooms) ValidateShell(r.shell);   // val3dity-style checks
///   if (!c.problems.empty()) std::cerr << c.problems[0] << "\n";
/// \endcode
#include <optional>
#include <string>
#include <vector>

#include "indoorkit/navmodel/georef.h"
#include "indoorkit/navmodel/solid.h"

namespace indoorkit {

struct ExportRoom {
  std::string id;        ///< the file's id (gml:id, CityJSON key)
  std::string space_id;  ///< the model's space id, where the file carries it
  std::string kind, ref, name;
  int storey = 0;
  Shell shell;  ///< coordinates as written (projected or local)
};

struct ExportContents {
  std::string format;  ///< citygml2, citygml3, cityjson, indoorgml
  std::string crs;     ///< srsName / referenceSystem as written, empty if none
  std::vector<ExportRoom> rooms;
  std::optional<Shell> exterior;
  size_t doors = 0;    ///< distinct door / exit objects (references not counted twice)
  size_t windows = 0;
  size_t storeys = 0;  ///< Storey / BuildingStorey objects
  std::vector<std::string> ids;  ///< every gml:id (or CityObject key) in document order
  // IndoorGML
  size_t states = 0, transitions = 0, connection_spaces = 0, anchor_spaces = 0, boundaries = 0;
  std::vector<std::string> problems;  ///< empty: structurally sound
};

/// By content: GML (CityGML 2.0/3.0, IndoorGML 1.0) or CityJSON. Throws ParseError naming
/// the file for unreadable or unrecognised content. XML is parsed without network access
/// and without entity expansion.
ExportContents ReadExport(const std::string& path);

/// Maps a shell written in `geo`'s projected frame (z = origin height + local z) back to
/// the local frame, as the exporters map it forwards.
Shell ShellToLocal(const Shell& shell, const Georeference& geo);

}  // namespace indoorkit
