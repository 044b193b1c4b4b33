#include "indoorkit/samples/generator.h"

#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>

#include <algorithm>
#include <cmath>
#include <filesystem>

#include "indoorkit/navmodel/error.h"
#include "indoorkit/navmodel/io.h"
#include "indoorkit/navmodel/osm.h"
#include "layout.h"
#include "rng.h"
#include "scene.h"

namespace indoorkit::samples {

using internal::Rng;
using json = nlohmann::json;

const std::vector<std::string>& PlanStyles() {
  static const std::vector<std::string> s = {"din", "fr", "ru", "cad"};
  return s;
}

const std::vector<std::string>& BuildingShapes() {
  static const std::vector<std::string> s = {"rect", "L", "U", "T", "E", "courtyard", "ring"};
  return s;
}

void WorldOptions::Check() const {
  IK_CHECK_MSG(style.empty() || std::find(PlanStyles().begin(), PlanStyles().end(), style) != PlanStyles().end(),
               "unknown style \"" << style << "\" (din, fr, ru, cad)");
  IK_CHECK_MSG(shape.empty() || std::find(BuildingShapes().begin(), BuildingShapes().end(), shape) != BuildingShapes().end(),
               "unknown shape \"" << shape << "\"");
  IK_CHECK_MSG(storeys >= 0 && storeys <= 12, "storeys must be within 0..12");
  IK_CHECK_MSG(plan_storey >= -1 && (storeys == 0 || plan_storey < storeys), "plan_storey out of range");
  IK_CHECK_MSG(photo_megapixels >= 0.3 && photo_megapixels <= 40, "photo_megapixels must be within 0.3..40");
  IK_CHECK_MSG(lat_deg.has_value() == lon_deg.has_value(), "give both lat and lon, or neither");
  if (lat_deg) IK_CHECK_MSG(std::abs(*lat_deg) <= 84 && std::abs(*lon_deg) <= 180, "lat/lon out of range");
}

namespace {

struct Place {
  const char* name;
  double lat, lon;
};
// Real places on every continent, near UTM zone edges, the equator, the antimeridian, the
// special zones of Norway and Svalbard, and far south.
const Place kPlaces[] = {
    {"Stuttgart", 48.7758, 9.1829},    {"Berkeley", 37.8719, -122.2585}, {"Tübingen", 48.5216, 9.0576},
    {"Oxford", 51.7520, -1.2577},      {"Paris", 48.8566, 2.3522},       {"Lyon", 45.7640, 4.8357},
    {"Moscow", 55.7558, 37.6173},      {"Novosibirsk", 55.0084, 82.9357}, {"Tokyo", 35.6762, 139.6503},
    {"Sydney", -33.8688, 151.2093},    {"São Paulo", -23.5505, -46.6333}, {"Cape Town", -33.9249, 18.4241},
    {"Nairobi", -1.2921, 36.8219},     {"Quito", -0.1807, -78.4678},     {"Reykjavík", 64.1466, -21.9426},
    {"Longyearbyen", 78.2232, 15.6267}, {"Ushuaia", -54.8019, -68.3030}, {"Anchorage", 61.2181, -149.9003},
    {"Singapore", 1.3521, 103.8198},   {"Honolulu", 21.3069, -157.8583}, {"Auckland", -36.8485, 174.7633},
    {"Suva", -18.1248, 178.4501},      {"Mumbai", 19.0760, 72.8777},     {"Bergen", 60.3913, 5.3221},
    {"Dublin", 53.3498, -6.2603},      {"Lisbon", 38.7223, -9.1393},     {"Istanbul", 41.0082, 28.9784},
    {"Helsinki", 60.1699, 24.9384},    {"McMurdo", -77.8460, 166.6760},  {"Kraków", 50.0647, 19.9450},
};

std::vector<std::string> BuildingNames(const std::string& lang) {
  if (lang == "de") return {"Verwaltungsgebäude", "Institut für Geodäsie", "Hörsaalgebäude", "Rathaus", "Bürohaus Nord"};
  if (lang == "fr") return {"Bâtiment administratif", "Lycée Jean Moulin", "Mairie", "Centre culturel", "Résidence Les Tilleuls"};
  if (lang == "ru") return {"Административный корпус", "Школа № 12", "Учебный корпус Б", "Бизнес-центр", "Поликлиника"};
  return {"Engineering Building", "City Library", "Admin Block C", "Science Hall", "Office Tower West"};
}

std::vector<std::string> Streets(const std::string& lang) {
  if (lang == "de") return {"Hauptstraße", "Keplerstraße", "Schillerplatz", "Bahnhofstraße"};
  if (lang == "fr") return {"Rue de la République", "Avenue Victor Hugo", "Boulevard Pasteur"};
  if (lang == "ru") return {"улица Ленина", "проспект Мира", "Садовая улица"};
  return {"Main Street", "College Avenue", "Station Road"};
}

std::string StoreyName(const std::string& lang, int i) {
  if (lang == "de") return i == 0 ? "EG" : std::to_string(i) + ". OG";
  if (lang == "fr") return i == 0 ? "RDC" : std::to_string(i) + (i == 1 ? "er étage" : "e étage");
  if (lang == "ru") return std::to_string(i + 1) + " этаж";
  return i == 0 ? "Ground floor" : "Level " + std::to_string(i);
}

std::string LanguageOf(const std::string& style) {
  if (style == "din") return "de";
  if (style == "fr") return "fr";
  if (style == "ru") return "ru";
  return "en";
}

struct Frame {  // local = R(theta) (b - c)
  double theta;
  Vec2 c;
  Vec2 P(const Vec2& b) const {
    const Vec2 d = b - c;
    return {std::cos(theta) * d.x() - std::sin(theta) * d.y(), std::sin(theta) * d.x() + std::cos(theta) * d.y()};
  }
  Vec2 V(const Vec2& v) const {
    return {std::cos(theta) * v.x() - std::sin(theta) * v.y(), std::sin(theta) * v.x() + std::cos(theta) * v.y()};
  }
  Ring P(const Ring& r) const {
    Ring o;
    for (const auto& p : r) o.push_back(P(p));
    return o;
  }
  Polygon P(const Polygon& p) const {
    Polygon o{P(p.outer), {}};
    for (const auto& h : p.holes) o.holes.push_back(P(h));
    return o;
  }
};

json Pt(const Vec2& p) { return json::array({p.x(), p.y()}); }
json Rect(const cv::Rect& r) { return json::array({r.x, r.y, r.width, r.height}); }

Polygon RectPoly(double w, double h, double angle, const Vec2& c, bool l_shape, Rng& rng) {
  Ring r;
  if (!l_shape) {
    r = {{-w / 2, -h / 2}, {w / 2, -h / 2}, {w / 2, h / 2}, {-w / 2, h / 2}};
  } else {
    const double cw = w * rng.U(0.35, 0.6), ch = h * rng.U(0.35, 0.6);
    r = {{-w / 2, -h / 2}, {w / 2, -h / 2}, {w / 2, h / 2 - ch}, {w / 2 - cw, h / 2 - ch}, {w / 2 - cw, h / 2}, {-w / 2, h / 2}};
  }
  return Transformed(Polygon{r, {}}, angle, c);
}

}  // namespace

World GenerateWorld(const WorldOptions& opt, Report* report) {
  opt.Check();
  World world;
  world.options = opt;
  Rng rng(opt.seed * 0x2545F4914F6CDD1DULL + 12345);
  world.style = opt.style.empty() ? PlanStyles()[size_t((opt.seed + 3) % 4)] : opt.style;
  const std::string lang = LanguageOf(world.style);

  internal::LayoutRequest req;
  req.shape = opt.shape;
  req.storeys = opt.storeys;
  req.language = lang;
  Rng layout_rng = rng.Fork(1);
  internal::BuildingLayout lay = internal::MakeLayout(layout_rng, req, report);
  const int n = int(lay.storeys.size());
  world.plan_storey = opt.plan_storey >= 0 ? opt.plan_storey : rng.I(0, n - 1);

  // Placement on Earth.
  Rng place_rng = rng.Fork(2);
  const Place& place = kPlaces[size_t(place_rng.I(0, int(std::size(kPlaces)) - 1))];
  const double lat = opt.lat_deg ? *opt.lat_deg : place.lat + place_rng.U(-0.02, 0.02);
  const double lon = opt.lon_deg ? *opt.lon_deg : std::clamp(place.lon + place_rng.U(-0.02, 0.02), -180.0, 180.0);
  const double heading = place_rng.U(0, 2 * M_PI);
  const Frame fr{heading, Centroid(lay.footprint)};

  Building& b = world.building;
  b.id = "b" + std::to_string(opt.seed);
  b.name = place_rng.Pick(BuildingNames(lang));
  b.georeference = Georeference::FromOrigin(lat, lon, std::round(place_rng.U(0, 600)));
  b.footprint = fr.P(lay.footprint);
  b.provenance.source = Source::kGenerator;
  b.provenance.evidence = {"seed:" + std::to_string(opt.seed)};
  b.attributes["addr:street"] = place_rng.Pick(Streets(lang));
  b.attributes["addr:housenumber"] = std::to_string(place_rng.I(1, 120));
  b.attributes["addr:city"] = opt.lat_deg ? "" : place.name;
  if (b.attributes["addr:city"].empty()) b.attributes.erase("addr:city");
  b.attributes["building:levels"] = std::to_string(n);
  b.attributes["generator:shape"] = lay.shape;
  b.attributes["generator:loading"] = lay.loading;
  for (int i = 0; i < n; ++i) {
    const Storey& src = lay.storeys[size_t(i)].storey;
    Storey s = src;
    s.name = StoreyName(lang, i);
    for (auto& sp : s.spaces) sp.polygon = fr.P(sp.polygon);
    for (auto& w : s.walls) {
      w.start = fr.P(w.start);
      w.end = fr.P(w.end);
    }
    for (auto& o : s.openings) o.centre = fr.P(o.centre);
    b.storeys.push_back(std::move(s));
  }

  // The viewer: in the corridor before a staircase door of the plan storey, facing along a
  // building axis; the plan is drawn in that orientation.
  Storey& ps = b.storeys[size_t(world.plan_storey)];
  const internal::StoreyLayout& pl = lay.storeys[size_t(world.plan_storey)];
  {
    Vec2 pos = pl.corridor_points.empty() ? Vec2(0, 0) : fr.P(pl.corridor_points.front());
    for (const auto& o : ps.openings) {
      const Space* a = ps.FindSpace(o.space_a);
      if (o.kind != OpeningKind::kDoor || !a || a->kind != SpaceKind::kStairs) continue;
      const Wall* w = ps.FindWall(o.wall);
      const Vec2 d = (w->end - w->start).normalized();
      const Vec2 nrm(-d.y(), d.x());
      const bool corridor_left = w->left_space == o.space_b;
      pos = o.centre + (corridor_left ? nrm : Vec2(-nrm)) * (w->thickness_m / 2 + 0.9);
      break;
    }
    const int k = rng.I(0, 3);
    const Vec2 axis = fr.V(Vec2(std::cos(k * M_PI / 2), std::sin(k * M_PI / 2)));
    double bearing = std::atan2(axis.x(), axis.y()) * 180 / M_PI;
    if (bearing < 0) bearing += 360;
    ps.viewpoint = Viewpoint{pos, bearing};
  }

  // Neighbourhood in the local frame.
  Rng nb_rng = rng.Fork(3);
  const Box2 bb = Bounds(b.footprint);
  const double radius = 0.5 * (bb.max - bb.min).norm();
  std::vector<std::pair<Polygon, double>> neighbours;  // polygon, clearance radius
  const int count = nb_rng.I(4, 9);
  for (int attempt = 0; attempt < 200 && int(neighbours.size()) < count; ++attempt) {
    const bool similar = neighbours.empty() && nb_rng.B(0.3);
    Polygon p;
    double rr;
    const double dist = radius + nb_rng.U(12, 90);
    const double ang = nb_rng.U(0, 2 * M_PI);
    const Vec2 c(dist * std::cos(ang), dist * std::sin(ang));
    if (similar) {
      // A smaller building of the same outline, the hardest distractor for matching.
      const double s = nb_rng.U(0.55, 0.8);
      Ring r;
      for (const auto& v : b.footprint.outer) r.push_back(v * s);
      p = Transformed(Polygon{r, {}}, nb_rng.U(-0.3, 0.3), c);
      rr = radius * s;
    } else {
      const double w = nb_rng.U(8, 32), h = nb_rng.U(8, 20);
      const double rot = heading + nb_rng.I(0, 3) * M_PI / 2 + nb_rng.N(0, 0.08);
      p = RectPoly(w, h, rot, c, nb_rng.B(0.3), nb_rng);
      rr = 0.5 * std::hypot(w, h);
    }
    bool ok = dist - rr > radius + 4;
    for (const auto& [q, qr] : neighbours) ok = ok && (Centroid(q) - c).norm() > qr + rr + 4;
    if (ok) neighbours.push_back({p, rr});
  }

  // OSM: the footprint as digitised from imagery, the neighbours, a street.
  internal::Rng osm_rng = rng.Fork(4);
  OsmDocument doc;
  doc.generator = "IndoorKit world generator";
  int64_t next_node = 1000 + int64_t(opt.seed % 1000) * 100000, next_way = 500 + int64_t(opt.seed % 1000) * 1000;
  const Georeference& g = *b.georeference;
  const double noise = osm_rng.U(0.2, 1.0);
  const bool notch_missing = lay.has_notch && osm_rng.B(0.5);
  auto add_ring = [&](const Ring& ring, double sd) {
    std::vector<int64_t> ids;
    for (const auto& v : ring) {
      Vec2 q = v;
      if (sd > 0) {
        Vec2 d(osm_rng.N(0, sd / 2), osm_rng.N(0, sd / 2));
        if (d.norm() > sd) d *= sd / d.norm();
        q += d;
      }
      const Vec2 ll = g.Wgs84FromLocal(q);
      doc.nodes.push_back({next_node, ll.y(), ll.x(), {}});
      ids.push_back(next_node++);
    }
    ids.push_back(ids.front());
    return ids;
  };
  const Polygon main_fp = fr.P(notch_missing ? lay.footprint_no_notch : lay.footprint);
  OsmTags main_tags = {{"building", "yes"}, {"name", b.name}, {"building:levels", std::to_string(n)}};
  for (const auto& [k, v] : b.attributes)
    if (k.rfind("addr:", 0) == 0) main_tags[k] = v;
  if (main_fp.holes.empty()) {
    const int64_t id = next_way++;
    doc.ways.push_back({id, add_ring(main_fp.outer, noise), main_tags});
    world.osm_building_key = "way/" + std::to_string(id);
  } else {
    OsmRelationOut rel{50 + int64_t(opt.seed % 1000), {}, main_tags};
    rel.tags["type"] = "multipolygon";
    const int64_t outer = next_way++;
    doc.ways.push_back({outer, add_ring(main_fp.outer, noise), {}});
    rel.members.push_back({"way", outer, "outer"});
    for (const auto& h : main_fp.holes) {
      const int64_t inner = next_way++;
      doc.ways.push_back({inner, add_ring(h, noise), {}});
      rel.members.push_back({"way", inner, "inner"});
    }
    doc.relations.push_back(rel);
    world.osm_building_key = "relation/" + std::to_string(rel.id);
  }
  static const std::vector<std::string> kinds = {"yes", "yes", "house", "apartments", "commercial", "garage"};
  for (const auto& [p, rr] : neighbours) {
    OsmTags t = {{"building", osm_rng.Pick(kinds)}, {"building:levels", std::to_string(osm_rng.I(1, 6))}};
    t["addr:housenumber"] = std::to_string(osm_rng.I(1, 200));
    doc.ways.push_back({next_way++, add_ring(p.outer, noise * 0.5), t});
  }
  {
    const double ra = osm_rng.U(0, 2 * M_PI), off = radius + osm_rng.U(5, 10);
    const Vec2 dir(std::cos(heading), std::sin(heading)), nrm(-std::sin(heading), std::cos(heading));
    const Vec2 c = nrm * off * (std::cos(ra) > 0 ? 1 : -1);
    doc.ways.push_back({next_way++, [&] {
                          std::vector<int64_t> ids;
                          for (double t : {-radius - 60, 0.0, radius + 60}) {
                            const Vec2 ll = g.Wgs84FromLocal(Vec2(c + dir * t));
                            doc.nodes.push_back({next_node, ll.y(), ll.x(), {}});
                            ids.push_back(next_node++);
                          }
                          return ids;
                        }(),
                        {{"highway", "residential"}, {"name", b.attributes["addr:street"]}}});
  }
  world.osm_xml = OsmToXml(doc);

  // The sheet and its photograph.
  internal::PlanScene scene;
  scene.building = &b;
  scene.storey = &ps;
  for (const auto& r : pl.escape_routes) scene.escape_routes.push_back(fr.P(r));
  for (const auto& d : pl.stairs) {
    internal::StairDrawing s = d;
    s.origin = fr.P(d.origin);
    s.run = fr.V(d.run);
    s.across = fr.V(d.across);
    scene.stairs.push_back(s);
  }
  for (const auto& p : pl.corridor_points) scene.corridor_points.push_back(fr.P(p));
  for (const auto& [p, rr] : neighbours) scene.neighbours.push_back(p);
  scene.building_name = b.name;
  Rng sheet_rng = rng.Fork(5);
  internal::SheetResult sheet = internal::RenderSheet(scene, world.style, sheet_rng);
  if (!sheet.font_note.empty() && report)
    report->Add(Code::kGeneratorRetry, Severity::kWarning, "generator", "", sheet.font_note);
  cv::imencode(".png", sheet.image, world.sheet_png, {cv::IMWRITE_PNG_COMPRESSION, 6});

  json photo = nullptr;
  if (opt.photo) {
    Rng photo_rng = rng.Fork(6);
    internal::PhotoResult ph = internal::TakePhoto(sheet.image, opt.photo_megapixels, photo_rng);
    cv::imencode(".jpg", ph.image, world.photo_jpg, {cv::IMWRITE_JPEG_QUALITY, int(ph.jpeg_quality)});
    json H = json::array();
    for (int r = 0; r < 3; ++r) H.push_back({ph.image_from_sheet(r, 0), ph.image_from_sheet(r, 1), ph.image_from_sheet(r, 2)});
    json corners = json::array();
    for (const auto& c : ph.sheet_corners_image) corners.push_back({c.x, c.y});
    photo = {{"width", ph.image.cols},
             {"height", ph.image.rows},
             {"image_from_sheet", H},
             {"lens", {{"model", "ideal = distorted * (1 + k1 r^2), r = |distorted - c| / focal_px"},
                       {"k1", ph.k1}, {"focal_px", ph.focal_px}, {"cx", ph.cx}, {"cy", ph.cy}}},
             {"sheet_corners", corners},
             {"off_axis_deg", ph.off_axis_deg},
             {"jpeg_quality", ph.jpeg_quality},
             {"blur_sigma_px", ph.blur_sigma_px},
             {"noise_sigma", ph.noise_sigma}};
  }

  json symbols = json::array();
  for (const auto& s : sheet.symbols)
    symbols.push_back({{"code", s.code}, {"category", s.category}, {"local", Pt(s.local)},
                       {"sheet", Pt(s.sheet)}, {"size_px", s.size_px}, {"over_wall", s.over_wall}});
  json labels = json::array();
  for (const auto& l : sheet.labels) labels.push_back({{"text", l.text}, {"space", l.space}, {"box", Rect(l.box)}});
  for (const auto& l : sheet.labels)
    for (const auto& st : world.building.storeys)
      if (const Space* sp = st.FindSpace(l.space); sp && !sp->ref.empty() && sp->ref == l.text)
        world.refs_shown.push_back(sp->id);
  json routes = json::array();
  for (const auto& r : scene.escape_routes) {
    json line = json::array();
    for (const auto& p : r) line.push_back(Pt(p));
    routes.push_back(line);
  }
  json meta = {
      {"format", "indoorkit-world"},
      {"version", "1.0"},
      {"seed", opt.seed},
      {"style", world.style},
      {"language", lang},
      {"shape", lay.shape},
      {"loading", lay.loading},
      {"storeys", n},
      {"plan_storey", world.plan_storey},
      {"ref_scheme", std::vector<std::string>{"dotted", "letter", "wing"}[size_t(lay.ref_scheme)]},
      {"storey_height_m", lay.storey_height_m},
      {"riser_m", lay.riser_m},
      {"steps", lay.steps},
      {"exterior_wall_m", lay.exterior_wall_m},
      {"location", {{"place", opt.lat_deg ? "given" : place.name}, {"lat_deg", lat}, {"lon_deg", lon},
                    {"heading_deg", heading * 180 / M_PI}, {"crs", g.EpsgName()}}},
      {"osm", {{"building", world.osm_building_key}, {"vertex_noise_m", noise}, {"notch_missing", notch_missing},
               {"has_notch", lay.has_notch}, {"distractors", neighbours.size()}}},
      {"sheet", {{"width", sheet.image.cols},
                 {"height", sheet.image.rows},
                 {"sheet_from_local", {{sheet.a, sheet.b, sheet.tx}, {sheet.c, sheet.d, sheet.ty}}},
                 {"scale_px_per_m", sheet.scale_px_per_m},
                 {"plan_rotation_deg", sheet.plan_rotation_deg},
                 {"plan_region", Rect(sheet.plan_region)},
                 {"legend", Rect(sheet.legend)},
                 {"title", Rect(sheet.title)},
                 {"inset", Rect(sheet.inset)},
                 {"instructions", Rect(sheet.instructions)},
                 {"you_are_here", {sheet.you_are_here.x, sheet.you_are_here.y}},
                 {"north_arrow", {sheet.north_arrow.x, sheet.north_arrow.y}},
                 {"north_deg_on_sheet", sheet.north_deg_on_sheet},
                 {"symbols", symbols},
                 {"labels", labels},
                 {"escape_routes_local", routes}}},
      {"photo", photo}};
  world.metadata_json = meta.dump(1) + "\n";
  return world;
}

void WriteWorld(const World& world, const std::string& dir) {
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec) throw IoError(dir, "cannot create directory: " + ec.message());
  auto bytes = [](const std::vector<uint8_t>& v) { return std::string(v.begin(), v.end()); };
  WriteBuilding(world.building, dir + "/truth.indoor.json");
  WriteFileAtomic(dir + "/sheet.png", bytes(world.sheet_png));
  if (!world.photo_jpg.empty()) WriteFileAtomic(dir + "/photo.jpg", bytes(world.photo_jpg));
  WriteFileAtomic(dir + "/neighbourhood.osm", world.osm_xml);
  WriteFileAtomic(dir + "/world.json", world.metadata_json);
}

}  // namespace indoorkit::samples
