#include "gml_common.h"

#include <algorithm>
#include <cstdio>
#include <limits>

#include "indoorkit/navmodel/io.h"

namespace indoorkit::exporter {

namespace {
void Append(std::string* s, double v, int decimals) {
  char buf[48];
  const int n = std::snprintf(buf, sizeof buf, "%.*f", decimals, v == 0 ? 0.0 : v);
  s->append(buf, static_cast<size_t>(n));
}
}  // namespace

std::string Pos(const Vec3& p, const Frame& frame) {
  std::string s;
  for (int k = 0; k < 3; ++k) {
    if (k) s += ' ';
    Append(&s, p[k], frame.decimals());
  }
  return s;
}

std::string PosList(const Ring3& ring, const Frame& frame) {
  std::string s;
  s.reserve(ring.size() * 40);
  for (size_t i = 0; i <= ring.size(); ++i) {
    if (i) s += ' ';
    s += Pos(ring[i % ring.size()], frame);
  }
  return s;
}

void WritePolygon(XmlWriter& w, const Face& face, const std::string& id, const Frame& frame) {
  w.Start("gml:Polygon");
  w.Attr("gml:id", id);
  auto ring = [&](const char* role, const Ring3& r) {
    w.Start(role);
    w.Start("gml:LinearRing");
    w.Start("gml:posList");
    w.Attr("srsDimension", "3");
    w.Text(PosList(r, frame));
    w.End(3);
  };
  ring("gml:exterior", face.outer);
  for (const auto& h : face.holes) ring("gml:interior", h);
  w.End();
}

void WriteSrs(XmlWriter& w, const Frame& frame) {
  if (frame.projected()) w.Attr("srsName", frame.georeference()->EpsgUrn());
  w.Attr("srsDimension", "3");
}

void WriteEnvelope(XmlWriter& w, const BuildingShape& shape, const Frame& frame) {
  Vec3 lo, hi;
  ShapeBounds(shape, &lo, &hi);
  w.Start("gml:boundedBy");
  w.Start("gml:Envelope");
  WriteSrs(w, frame);
  w.Element("gml:lowerCorner", Pos(lo, frame));
  w.Element("gml:upperCorner", Pos(hi, frame));
  w.End(2);
}

void ReportReplaced(const XmlWriter& w, const std::string& format, Report* report) {
  if (report && w.replaced_characters() > 0)
    report->Add(Code::kExportTextReplaced, Severity::kWarning, "export", w.path(),
                format + ": " + std::to_string(w.replaced_characters()) +
                    " character sequence(s) XML cannot carry were replaced by U+FFFD");
}


}  // namespace indoorkit::exporter
