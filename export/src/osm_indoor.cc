// OSM XML in Simple Indoor Tagging (https://wiki.openstreetmap.org/wiki/Simple_Indoor_Tagging):
// the building outline (building=*, building:levels), one closed way per space
// (indoor=room|corridor|area, level, ref, name; a multipolygon relation for a space with
// holes), door and exit nodes (door=*, indoor=door, entrance=* for exits) and window nodes.
// New objects get negative ids, as JOSM expects of data not yet uploaded.
#include <cmath>

#include "formats.h"
#include "indoorkit/navmodel/error.h"
#include "indoorkit/navmodel/io.h"
#include "indoorkit/navmodel/osm.h"
#include "shapes.h"

namespace indoorkit::exporter {

namespace {

class OsmBuilder {
 public:
  explicit OsmBuilder(const Georeference& geo) : geo_(geo) {}

  int64_t Node(const Vec2& local, OsmTags tags = {}) {
    const Vec2 ll = geo_.Wgs84FromLocal(local);
    doc.nodes.push_back({next_--, ll.y(), ll.x(), std::move(tags)});
    return doc.nodes.back().id;
  }
  // A closed way; returns its id.
  int64_t Way(const Ring& ring, OsmTags tags) {
    OsmWayOut w{next_--, {}, std::move(tags)};
    for (const auto& p : ring) w.nodes.push_back(Node(p));
    w.nodes.push_back(w.nodes.front());
    doc.ways.push_back(std::move(w));
    return doc.ways.back().id;
  }
  // A polygon as a way, or as a multipolygon relation when it has holes.
  void Area(const Polygon& p, OsmTags tags) {
    if (p.holes.empty()) {
      Way(p.outer, std::move(tags));
      return;
    }
    OsmRelationOut r{0, {}, std::move(tags)};
    r.tags["type"] = "multipolygon";
    r.members.push_back({"way", Way(p.outer, {}), "outer"});
    for (const auto& h : p.holes) r.members.push_back({"way", Way(h, {}), "inner"});
    r.id = next_--;
    doc.relations.push_back(std::move(r));
  }

  OsmDocument doc;

 private:
  const Georeference& geo_;
  int64_t next_ = -1;
};

void SpaceTags(const Space& s, const Storey& st, OsmTags* t) {
  switch (s.kind) {
    case SpaceKind::kRoom: (*t)["indoor"] = "room"; break;
    case SpaceKind::kCorridor: (*t)["indoor"] = "corridor"; break;
    case SpaceKind::kStairs:
      (*t)["indoor"] = "room";
      (*t)["stairs"] = "yes";
      break;
    case SpaceKind::kElevator:
      (*t)["indoor"] = "room";
      (*t)["elevator"] = "yes";
      break;
    case SpaceKind::kShaft:
      (*t)["indoor"] = "area";
      (*t)["access"] = "no";
      break;
    case SpaceKind::kUnknown: (*t)["indoor"] = "area"; break;
  }
  (*t)["level"] = std::to_string(st.index);
  if (!st.name.empty()) (*t)["level:ref"] = st.name;
  if (!s.ref.empty()) (*t)["ref"] = s.ref;
  if (!s.name.empty()) (*t)["name"] = s.name;
  (*t)["indoorkit:id"] = s.id;
}

}  // namespace

void WriteOsmIndoor(const Building& b, const std::string& path, Report* report) {
  CheckFinite(b);
  if (!b.georeference)
    throw InputError("model " + b.id + " is not georeferenced: OSM needs WGS84 coordinates (run `indoorkit plan` with --osm)");
  OsmBuilder out(*b.georeference);
  const auto storeys = b.StoreysByIndex();
  int above = 0, below = 0;
  for (const Storey* st : storeys) (st->index >= 0 ? above : below)++;
  if (!b.footprint.outer.empty()) {
    OsmTags t = b.attributes;
    t.erase("generator:loading");
    t.erase("generator:shape");
    t["building"] = t.count("building") ? t["building"] : "yes";
    if (!b.name.empty()) t["name"] = b.name;
    t["building:levels"] = std::to_string(above);
    if (below > 0) t["building:levels:underground"] = std::to_string(below);
    Polygon fp = b.footprint;
    Orient(&fp);
    out.Area(fp, t);
  } else if (report) {
    report->Add(Code::kExportNoFootprint, Severity::kWarning, "export", b.id, "osm: no footprint, no building outline written");
  }
  size_t skipped = 0;
  for (const Storey* st : storeys) {
    for (const auto& s : st->spaces) {
      Polygon p = s.polygon;
      p.outer = RemoveDuplicateVertices(p.outer, 1e-3);
      if (p.outer.size() < 3) {
        ++skipped;
        if (report)
          report->Add(Code::kExportSpaceSkipped, Severity::kWarning, "export", s.id, "osm: degenerate polygon left out");
        continue;
      }
      for (auto& h : p.holes) h = RemoveDuplicateVertices(h, 1e-3);
      p.holes.erase(std::remove_if(p.holes.begin(), p.holes.end(), [](const Ring& h) { return h.size() < 3; }),
                    p.holes.end());
      Orient(&p);
      OsmTags t;
      SpaceTags(s, *st, &t);
      out.Area(p, t);
    }
    for (const auto& o : st->openings) {
      OsmTags t{{"level", std::to_string(st->index)}, {"indoorkit:id", o.id}};
      t["width"] = FormatFixed(o.width_m, 2);
      if (o.kind == OpeningKind::kWindow) {
        t["window"] = "yes";
      } else {
        t["door"] = o.attributes.count("hinge") ? "hinged" : "yes";
        t["indoor"] = "door";
        if (o.kind == OpeningKind::kExit) t["entrance"] = "exit";
      }
      out.Node(o.centre, t);
    }
  }
  (void)skipped;
  WriteFileAtomic(path, OsmToXml(out.doc));
}

}  // namespace indoorkit::exporter
