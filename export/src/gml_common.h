#pragma once
// GML geometry shared by the CityGML 2.0/3.0 and IndoorGML writers.
#include <string>

#include "shapes.h"
#include "xml_writer.h"

namespace indoorkit::exporter {

/// "x y z x y z ..." with the closing repeat, at the frame's precision.
std::string PosList(const Ring3& ring, const Frame& frame);
std::string Pos(const Vec3& p, const Frame& frame);

/// <gml:Polygon gml:id=id> with exterior and interior LinearRings.
void WritePolygon(XmlWriter& w, const Face& face, const std::string& id, const Frame& frame);

/// <gml:boundedBy><gml:Envelope> of the building's shapes, with srsName when projected.
void WriteEnvelope(XmlWriter& w, const BuildingShape& shape, const Frame& frame);

/// srsName and srsDimension attributes for a root geometry.
void WriteSrs(XmlWriter& w, const Frame& frame);

/// Adds a finding if the writer had to replace characters.
void ReportReplaced(const XmlWriter& w, const std::string& format, Report* report);

}  // namespace indoorkit::exporter
