// Renders an evacuation-plan sheet (DESIGN §5) in one of four visual styles.
#include <opencv2/freetype.hpp>
#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <map>
#include <memory>

#include "indoorkit/navmodel/error.h"
#include "scene.h"

namespace indoorkit::samples::internal {

namespace {

constexpr int kSheetW = 3200, kSheetH = 2263;  // A-series landscape

const cv::Scalar kGreen(68, 154, 0), kRed(19, 6, 227), kBlue(184, 94, 0), kYellow(0, 211, 255);
const cv::Scalar kWhite(255, 255, 255), kBlack(0, 0, 0);

struct Style {
  std::string name, lang;
  cv::Scalar paper, wall, room, corridor, stairs, text, route;
  bool fill_walls_hatched = false;
  bool swing_arcs = true;
  bool room_arrows = false;
  bool dashed_route = false;
  double wall_outline_px = 0;
};

Style StyleFor(const std::string& name) {
  Style s;
  s.name = name;
  if (name == "din") {
    s.lang = "de";
    s.paper = kWhite;
    s.wall = kBlack;
    s.room = kWhite;
    s.corridor = cv::Scalar(196, 236, 200);
    s.stairs = cv::Scalar(215, 240, 218);
    s.text = kBlack;
    s.route = kGreen;
    s.swing_arcs = true;
    s.room_arrows = true;
  } else if (name == "fr") {
    s.lang = "fr";
    s.paper = cv::Scalar(250, 250, 250);
    s.wall = cv::Scalar(60, 60, 60);
    s.room = cv::Scalar(235, 245, 255);
    s.corridor = cv::Scalar(200, 245, 255);
    s.stairs = cv::Scalar(230, 230, 230);
    s.text = cv::Scalar(40, 40, 40);
    s.route = cv::Scalar(60, 170, 20);
    s.swing_arcs = false;
  } else if (name == "ru") {
    s.lang = "ru";
    s.paper = cv::Scalar(200, 243, 236);  // photoluminescent yellow-green
    s.wall = kBlack;
    s.room = cv::Scalar(200, 243, 236);
    s.corridor = cv::Scalar(200, 243, 236);
    s.stairs = cv::Scalar(200, 243, 236);
    s.text = kBlack;
    s.route = cv::Scalar(40, 150, 0);
    s.swing_arcs = false;
    s.room_arrows = true;
  } else if (name == "cad") {
    s.lang = "en";
    s.paper = kWhite;
    s.wall = cv::Scalar(30, 30, 30);
    s.room = kWhite;
    s.corridor = kWhite;
    s.stairs = kWhite;
    s.text = cv::Scalar(20, 20, 20);
    s.route = cv::Scalar(50, 160, 30);
    s.fill_walls_hatched = true;
    s.swing_arcs = true;
    s.dashed_route = true;
  } else {
    throw CheckError("unknown plan style \"" + name + "\"");
  }
  return s;
}

// Text through FreeType with DejaVu (Latin, Cyrillic); Hershey if the fonts are missing.
class Text {
 public:
  Text() {
    for (const char* dir : {"/usr/share/fonts/truetype/dejavu/"}) {
      const std::string regular = std::string(dir) + "DejaVuSans.ttf";
      const std::string bold = std::string(dir) + "DejaVuSans-Bold.ttf";
      if (std::ifstream(regular).good() && std::ifstream(bold).good()) {
        regular_ = cv::freetype::createFreeType2();
        regular_->loadFontData(regular, 0);
        bold_ = cv::freetype::createFreeType2();
        bold_->loadFontData(bold, 0);
        return;
      }
    }
    note_ = "DejaVu fonts not found (install fonts-dejavu-core): Hershey fallback, ASCII only";
  }
  const std::string& note() const { return note_; }

  cv::Size Measure(const std::string& s, int height, bool bold) const {
    int base = 0;
    if (regular_) return (bold ? bold_ : regular_)->getTextSize(s, height, -1, &base);
    const double scale = height / 22.0;
    return cv::getTextSize(s, cv::FONT_HERSHEY_SIMPLEX, scale, bold ? 2 : 1, &base);
  }
  // Draws with the top-left corner of the text box at `tl`; returns the box.
  cv::Rect Draw(cv::Mat3b& img, const std::string& s, cv::Point tl, int height, cv::Scalar color,
                bool bold = false) const {
    const cv::Size sz = Measure(s, height, bold);
    if (regular_) {
      (bold ? bold_ : regular_)->putText(img, s, cv::Point(tl.x, tl.y + sz.height), height, color, -1,
                                         cv::LINE_AA, true);
    } else {
      cv::putText(img, s, cv::Point(tl.x, tl.y + sz.height), cv::FONT_HERSHEY_SIMPLEX, height / 22.0,
                  color, bold ? 2 : 1, cv::LINE_AA);
    }
    return cv::Rect(tl, sz);
  }
  cv::Rect DrawCentred(cv::Mat3b& img, const std::string& s, cv::Point2d c, int height,
                       cv::Scalar color, bool bold = false) const {
    const cv::Size sz = Measure(s, height, bold);
    return Draw(img, s, cv::Point(int(std::lround(c.x - sz.width / 2.0)), int(std::lround(c.y - sz.height / 2.0))),
                height, color, bold);
  }

 private:
  cv::Ptr<cv::freetype::FreeType2> regular_, bold_;
  std::string note_;
};

struct Strings {
  std::string title, subtitle, you_are_here, legend, inset, scale, storey_prefix;
  std::vector<std::string> panel_titles;
  std::vector<std::vector<std::string>> panel_lines;
  std::map<std::string, std::string> sign;
};

Strings StringsFor(const std::string& lang) {
  Strings s;
  if (lang == "de") {
    s.title = "Flucht- und Rettungsplan";
    s.subtitle = "nach DIN ISO 23601";
    s.you_are_here = "Standort";
    s.legend = "Legende";
    s.inset = "Lageplan";
    s.scale = "Maßstab";
    s.storey_prefix = "Geschoss";
    s.panel_titles = {"Verhalten im Brandfall", "Verhalten bei Unfällen"};
    s.panel_lines = {{"Ruhe bewahren", "Brand melden: Notruf 112", "In Sicherheit bringen",
                      "Gekennzeichneten Fluchtwegen folgen", "Aufzug nicht benutzen", "Sammelstelle aufsuchen",
                      "Löschversuch unternehmen"},
                     {"Ruhe bewahren", "Unfall melden", "Erste Hilfe leisten", "Weitere Anweisungen beachten"}};
    s.sign = {{"E001", "Notausgang"}, {"E002", "Notausgang"}, {"E003", "Erste Hilfe"}, {"E004", "Notruftelefon"},
              {"E007", "Sammelstelle"}, {"E010", "Defibrillator"}, {"F001", "Feuerlöscher"},
              {"F002", "Löschschlauch"}, {"F005", "Brandmelder"}, {"W012", "Elektrische Spannung"},
              {"M001", "Gebotszeichen"}, {"ROUTE", "Fluchtweg"}, {"YAH", "Standort"}};
  } else if (lang == "fr") {
    s.title = "PLAN D'ÉVACUATION";
    s.subtitle = "Consignes de sécurité incendie";
    s.you_are_here = "VOUS ÊTES ICI";
    s.legend = "LÉGENDE";
    s.inset = "Plan de situation";
    s.scale = "Échelle";
    s.storey_prefix = "Niveau";
    s.panel_titles = {"EN CAS D'INCENDIE", "ALERTER", "ÉVACUER"};
    s.panel_lines = {{"Gardez votre calme", "Déclenchez l'alarme", "Attaquez le feu avec un extincteur"},
                     {"Pompiers : 18", "SAMU : 15", "Numéro d'urgence : 112"},
                     {"Fermez les portes", "N'utilisez pas les ascenseurs", "Rejoignez le point de rassemblement"}};
    s.sign = {{"E001", "Sortie de secours"}, {"E002", "Sortie de secours"}, {"E003", "Premiers secours"},
              {"E004", "Téléphone d'urgence"}, {"E007", "Point de rassemblement"}, {"E010", "Défibrillateur"},
              {"F001", "Extincteur"}, {"F002", "Robinet d'incendie armé"}, {"F005", "Déclencheur manuel"},
              {"W012", "Danger électrique"}, {"M001", "Obligation"}, {"ROUTE", "Chemin d'évacuation"},
              {"YAH", "Vous êtes ici"}};
  } else if (lang == "ru") {
    s.title = "ПЛАН ЭВАКУАЦИИ";
    s.subtitle = "людей при пожаре";
    s.you_are_here = "Вы находитесь здесь";
    s.legend = "УСЛОВНЫЕ ОБОЗНАЧЕНИЯ";
    s.inset = "Схема расположения";
    s.scale = "Масштаб";
    s.storey_prefix = "Этаж";
    s.panel_titles = {"ДЕЙСТВИЯ ПРИ ПОЖАРЕ"};
    s.panel_lines = {{"Сообщить о пожаре по телефону 01, 112", "Сообщить руководителю",
                      "Открыть эвакуационные выходы", "Отключить электроэнергию", "Покинуть здание",
                      "Приступить к тушению пожара"}};
    s.sign = {{"E001", "Эвакуационный выход"}, {"E002", "Эвакуационный выход"}, {"E003", "Аптечка"},
              {"E004", "Телефон"}, {"E007", "Место сбора"}, {"E010", "Дефибриллятор"}, {"F001", "Огнетушитель"},
              {"F002", "Пожарный кран"}, {"F005", "Пожарный извещатель"}, {"W012", "Электрическое напряжение"},
              {"M001", "Предписывающий знак"}, {"ROUTE", "Путь эвакуации"}, {"YAH", "Вы находитесь здесь"}};
  } else {
    s.title = "EVACUATION PLAN";
    s.subtitle = "Fire escape routes";
    s.you_are_here = "YOU ARE HERE";
    s.legend = "LEGEND";
    s.inset = "SITE";
    s.scale = "SCALE";
    s.storey_prefix = "LEVEL";
    s.panel_titles = {"IN CASE OF FIRE"};
    s.panel_lines = {{"Raise the alarm", "Leave by the nearest exit", "Do not use lifts", "Go to the assembly point"}};
    s.sign = {{"E001", "Emergency exit"}, {"E002", "Emergency exit"}, {"E003", "First aid"}, {"E004", "Emergency phone"},
              {"E007", "Assembly point"}, {"E010", "Defibrillator"}, {"F001", "Fire extinguisher"},
              {"F002", "Fire hose reel"}, {"F005", "Fire alarm call point"}, {"W012", "Electricity"},
              {"M001", "Mandatory action"}, {"ROUTE", "Escape route"}, {"YAH", "You are here"}};
  }
  return s;
}

class Painter {
 public:
  Painter(const PlanScene& scene, const Style& style, Rng& rng)
      : sc_(scene), st_(style), rng_(rng), str_(StringsFor(style.lang)) {}
  SheetResult Render();

 private:
  cv::Point2d S(const Vec2& p) const {
    return {r_.a * p.x() + r_.b * p.y() + r_.tx, r_.c * p.x() + r_.d * p.y() + r_.ty};
  }
  cv::Point Si(const Vec2& p) const {
    const cv::Point2d q = S(p);
    // 4 fractional bits for sub-pixel drawing.
    return {int(std::lround(q.x * 16)), int(std::lround(q.y * 16))};
  }
  std::vector<cv::Point> Poly(const Ring& r) const {
    std::vector<cv::Point> out;
    for (const auto& p : r) out.push_back(Si(p));
    return out;
  }
  double Px(double m) const { return m * r_.scale_px_per_m; }
  void FillPolygon(const Polygon& p, cv::Scalar c);
  void Layout();
  void PlaceAndScale();
  void DrawPlan();
  void DrawOpenings();
  void DrawStairs();
  void DrawRoutes();
  void DrawLabels();
  void PlaceSymbols();
  void DrawSign(const std::string& code, cv::Point2d c, double size);
  void DrawYouAreHere();
  void DrawNorthArrow();
  void DrawInset();
  void DrawLegend();
  void DrawPanels();
  void DrawArrow(const std::vector<cv::Point2d>& pts, cv::Scalar color, double width, bool head);

  const PlanScene& sc_;
  Style st_;
  Rng& rng_;
  Strings str_;
  Text text_;
  SheetResult r_;
  cv::Mat3b& img() { return r_.image; }
  std::vector<std::string> used_signs_;
};

void Painter::FillPolygon(const Polygon& p, cv::Scalar c) {
  std::vector<std::vector<cv::Point>> rings = {Poly(p.outer)};
  for (const auto& h : p.holes) rings.push_back(Poly(h));
  cv::fillPoly(img(), rings, c, cv::LINE_AA, 4);
}

void Painter::Layout() {
  const int W = kSheetW, H = kSheetH, m = 60;
  if (st_.name == "din") {
    r_.title = cv::Rect(0, 0, W, int(0.085 * H));
    r_.plan_region = cv::Rect(m, int(0.10 * H), int(0.73 * W) - m, int(0.76 * H));
    r_.instructions = cv::Rect(int(0.755 * W), int(0.10 * H), int(0.245 * W) - m, int(0.36 * H));
    r_.legend = cv::Rect(int(0.755 * W), int(0.47 * H), int(0.245 * W) - m, int(0.30 * H));
    r_.inset = cv::Rect(int(0.755 * W), int(0.78 * H), int(0.245 * W) - m, int(0.19 * H));
  } else if (st_.name == "fr") {
    r_.title = cv::Rect(0, 0, W, int(0.10 * H));
    r_.instructions = cv::Rect(m, int(0.12 * H), int(0.21 * W), int(0.58 * H));
    r_.inset = cv::Rect(m, int(0.72 * H), int(0.21 * W), int(0.24 * H));
    r_.plan_region = cv::Rect(int(0.25 * W), int(0.12 * H), int(0.75 * W) - m, int(0.66 * H));
    r_.legend = cv::Rect(int(0.25 * W), int(0.80 * H), int(0.75 * W) - m, int(0.17 * H));
  } else if (st_.name == "ru") {
    r_.title = cv::Rect(int(0.15 * W), 20, int(0.70 * W), int(0.12 * H));
    r_.plan_region = cv::Rect(m, int(0.15 * H), int(0.76 * W) - m, int(0.64 * H));
    r_.instructions = cv::Rect(int(0.78 * W), int(0.15 * H), int(0.22 * W) - m, int(0.40 * H));
    r_.inset = cv::Rect(int(0.78 * W), int(0.57 * H), int(0.22 * W) - m, int(0.22 * H));
    r_.legend = cv::Rect(m, int(0.81 * H), W - 2 * m, int(0.16 * H));
  } else {  // cad
    r_.plan_region = cv::Rect(m + 20, m + 20, int(0.79 * W) - m, int(0.78 * H));
    r_.legend = cv::Rect(int(0.82 * W), m + 20, int(0.18 * W) - m - 20, int(0.52 * H));
    r_.inset = cv::Rect(int(0.82 * W), int(0.58 * H), int(0.18 * W) - m - 20, int(0.24 * H));
    r_.title = cv::Rect(int(0.58 * W), int(0.85 * H), int(0.42 * W) - m - 20, int(0.15 * H) - m - 20);
    r_.instructions = cv::Rect(m + 20, int(0.85 * H), int(0.54 * W), int(0.15 * H) - m - 20);
  }
}

void Painter::PlaceAndScale() {
  const Viewpoint vp = sc_.storey->viewpoint.value_or(Viewpoint{});
  // The plan is drawn in the viewer's orientation: the facing direction points up.
  double rot = vp.facing_deg;
  if (rng_.B(0.3)) rot += rng_.U(-2.0, 2.0);  // a plan not quite square on the sheet
  r_.plan_rotation_deg = rot;
  const double t = rot * M_PI / 180.0;
  const double ct = std::cos(t), s = std::sin(t);
  // q = R(t) p, sheet = (q.x, -q.y) * scale + offset
  Ring fp = sc_.building->footprint.outer;
  double minx = 1e300, maxx = -1e300, miny = 1e300, maxy = -1e300;
  for (const auto& p : fp) {
    const double qx = ct * p.x() - s * p.y(), qy = -(s * p.x() + ct * p.y());
    minx = std::min(minx, qx); maxx = std::max(maxx, qx);
    miny = std::min(miny, qy); maxy = std::max(maxy, qy);
  }
  const cv::Rect& pr = r_.plan_region;
  const double scale = std::min(pr.width / (maxx - minx), pr.height / (maxy - miny)) * rng_.U(0.72, 0.92);
  const double slack_x = pr.width - scale * (maxx - minx), slack_y = pr.height - scale * (maxy - miny);
  const double ox = pr.x + slack_x * rng_.U(0.3, 0.7) - scale * minx;
  const double oy = pr.y + slack_y * rng_.U(0.3, 0.7) - scale * miny;
  r_.scale_px_per_m = scale;
  r_.a = scale * ct;
  r_.b = -scale * s;
  r_.c = -scale * s;
  r_.d = -scale * ct;
  r_.tx = ox;
  r_.ty = oy;
}

void Painter::DrawPlan() {
  // Walls are what remains of the footprint after the spaces (inner faces) are filled.
  if (st_.fill_walls_hatched) {
    FillPolygon(sc_.building->footprint, cv::Scalar(170, 170, 170));
  } else {
    FillPolygon(sc_.building->footprint, st_.wall);
  }
  for (const auto& sp : sc_.storey->spaces) {
    cv::Scalar c = st_.room;
    if (sp.kind == SpaceKind::kCorridor) c = st_.corridor;
    if (sp.kind == SpaceKind::kStairs) c = st_.stairs;
    if (sp.kind == SpaceKind::kShaft || sp.kind == SpaceKind::kElevator)
      c = st_.name == "cad" ? kWhite : cv::Scalar(st_.room[0] * 0.85, st_.room[1] * 0.85, st_.room[2] * 0.85);
    FillPolygon(sp.polygon, c);
    if (st_.fill_walls_hatched) {
      std::vector<std::vector<cv::Point>> rings = {Poly(sp.polygon.outer)};
      for (const auto& h : sp.polygon.holes) rings.push_back(Poly(h));
      cv::polylines(img(), rings, true, st_.wall, 2, cv::LINE_AA, 4);
    }
    if (sp.kind == SpaceKind::kElevator || sp.kind == SpaceKind::kShaft) {
      // The cross runs corner to corner of the shaft itself: the shaft's smallest enclosing
      // rectangle, not its box in the local frame (in a building turned in that frame the
      // box's diagonals missed the shaft's corners and ran out through its walls).
      std::vector<cv::Point2f> ring;
      for (const auto& v : sp.polygon.outer) ring.emplace_back(float(v.x()), float(v.y()));
      cv::Point2f c[4];
      cv::minAreaRect(ring).points(c);
      auto corner = [&](int k) { return Si(Vec2(c[k].x, c[k].y)); };
      cv::line(img(), corner(0), corner(2), st_.wall, 2, cv::LINE_AA, 4);
      cv::line(img(), corner(1), corner(3), st_.wall, 2, cv::LINE_AA, 4);
    }
  }
  if (st_.fill_walls_hatched) {
    std::vector<std::vector<cv::Point>> rings = {Poly(sc_.building->footprint.outer)};
    for (const auto& h : sc_.building->footprint.holes) rings.push_back(Poly(h));
    cv::polylines(img(), rings, true, st_.wall, 3, cv::LINE_AA, 4);
  }
}

void Painter::DrawOpenings() {
  const Storey& s = *sc_.storey;
  for (const auto& o : s.openings) {
    const Wall* w = s.FindWall(o.wall);
    if (!w) continue;
    const Vec2 d = (w->end - w->start).normalized();
    const Vec2 n(-d.y(), d.x());
    const double ht = w->thickness_m / 2 + 0.02;
    const Vec2 a = o.centre - d * (o.width_m / 2), b = o.centre + d * (o.width_m / 2);
    Ring gap = {a - n * ht, b - n * ht, b + n * ht, a + n * ht};
    cv::Scalar floor = st_.room;
    const Space* sa = s.FindSpace(o.space_a);
    if (sa && sa->kind == SpaceKind::kCorridor) floor = st_.corridor;
    if (o.kind == OpeningKind::kWindow) {
      cv::fillConvexPoly(img(), Poly(gap), st_.paper, cv::LINE_AA, 4);
      const double lw = std::max(1.0, Px(0.03));
      for (double f : {-0.6, 0.0, 0.6}) {
        if (f == 0.0 && st_.name != "cad" && st_.name != "din") continue;
        cv::line(img(), Si(a + n * (ht * f)), Si(b + n * (ht * f)), st_.wall, int(lw), cv::LINE_AA, 4);
      }
      cv::line(img(), Si(a - n * ht), Si(a + n * ht), st_.wall, int(lw), cv::LINE_AA, 4);
      cv::line(img(), Si(b - n * ht), Si(b + n * ht), st_.wall, int(lw), cv::LINE_AA, 4);
      continue;
    }
    cv::fillConvexPoly(img(), Poly(gap), floor, cv::LINE_AA, 4);
    if (!st_.swing_arcs) continue;
    // Leaf and swing arc into the room (exits swing outward).
    const bool into_left = o.kind == OpeningKind::kExit ? false : (w->left_space == o.space_a);
    const Vec2 side = into_left ? n : Vec2(-n);
    auto it = o.attributes.find("hinge");
    const bool hinge_start = it == o.attributes.end() || it->second == "start";
    const Vec2 hinge = (hinge_start ? a : b) + side * (w->thickness_m / 2);
    const Vec2 other = (hinge_start ? b : a) + side * (w->thickness_m / 2);
    const Vec2 leaf = hinge + side * o.width_m;
    const int lw = std::max(1, int(Px(0.025)));
    cv::line(img(), Si(hinge), Si(leaf), st_.wall, lw, cv::LINE_AA, 4);
    const cv::Point2d hc = S(hinge), lc = S(leaf), oc = S(other);
    double a1 = std::atan2(lc.y - hc.y, lc.x - hc.x) * 180 / M_PI;
    double a2 = std::atan2(oc.y - hc.y, oc.x - hc.x) * 180 / M_PI;
    if (a2 - a1 > 180) a2 -= 360;
    if (a1 - a2 > 180) a1 -= 360;
    const double rad = Px(o.width_m);
    cv::ellipse(img(), cv::Point(int(std::lround(hc.x * 16)), int(std::lround(hc.y * 16))),
                cv::Size(int(std::lround(rad * 16)), int(std::lround(rad * 16))), 0, std::min(a1, a2),
                std::max(a1, a2), st_.wall, std::max(1, lw - 1), cv::LINE_AA, 4);
  }
}

void Painter::DrawStairs() {
  const int lw = std::max(1, int(Px(0.03)));
  for (const auto& d : sc_.stairs) {
    const double gap = 0.15;
    for (int f = 0; f < 2; ++f) {
      const Vec2 o = d.origin + d.across * (f * (d.flight_width_m + gap));
      for (int k = 0; k <= d.steps_per_flight; ++k) {
        const Vec2 p = o + d.run * (k * d.tread_m);
        cv::line(img(), Si(p), Si(p + d.across * d.flight_width_m), st_.wall, lw, cv::LINE_AA, 4);
      }
      const Vec2 e = o + d.run * d.flight_length_m;
      cv::line(img(), Si(o), Si(e), st_.wall, lw, cv::LINE_AA, 4);
      cv::line(img(), Si(o + d.across * d.flight_width_m), Si(e + d.across * d.flight_width_m), st_.wall, lw,
               cv::LINE_AA, 4);
      // Walking line with an arrow: up the first flight, down the second.
      const Vec2 m0 = o + d.across * (d.flight_width_m / 2);
      const Vec2 m1 = m0 + d.run * (d.flight_length_m + d.landing_m * 0.4);
      std::vector<cv::Point2d> pts = f == 0 ? std::vector<cv::Point2d>{S(m0), S(m1)} : std::vector<cv::Point2d>{S(m1), S(m0)};
      if (f == 0) cv::circle(img(), cv::Point(int(pts[0].x), int(pts[0].y)), std::max(2, lw * 2), st_.wall, -1, cv::LINE_AA);
      DrawArrow(pts, st_.wall, lw, f == 1);
    }
    const Vec2 j0 = d.origin + d.run * (d.flight_length_m + d.landing_m * 0.4) + d.across * (d.flight_width_m / 2);
    const Vec2 j1 = j0 + d.across * (d.flight_width_m + gap);
    std::vector<cv::Point2d> join = {S(j0), S(j1)};
    DrawArrow(join, st_.wall, lw, false);
  }
}

void Painter::DrawArrow(const std::vector<cv::Point2d>& pts, cv::Scalar color, double width, bool head) {
  if (pts.size() < 2) return;
  const int w = std::max(1, int(std::lround(width)));
  for (size_t i = 0; i + 1 < pts.size(); ++i) {
    if (st_.dashed_route && color == st_.route) {
      const cv::Point2d d = pts[i + 1] - pts[i];
      const double len = std::hypot(d.x, d.y);
      const double dash = 6.0 * w;
      for (double t = 0; t < len; t += 2 * dash) {
        const double t1 = std::min(len, t + dash);
        cv::line(img(), pts[i] + d * (t / len), pts[i] + d * (t1 / len), color, w, cv::LINE_AA);
      }
    } else {
      cv::line(img(), pts[i], pts[i + 1], color, w, cv::LINE_AA);
    }
  }
  if (!head) return;
  const cv::Point2d e = pts.back(), p = pts[pts.size() - 2];
  const cv::Point2d d = e - p;
  const double len = std::hypot(d.x, d.y);
  if (len < 1e-6) return;
  const cv::Point2d u = d / len, v(-u.y, u.x);
  const double hl = std::max(8.0, 3.2 * width), hw = std::max(5.0, 2.2 * width);
  std::vector<cv::Point> tri = {e + u * (hl * 0.3), e - u * hl + v * hw, e - u * hl - v * hw};
  cv::fillConvexPoly(img(), tri, color, cv::LINE_AA);
}

void Painter::DrawRoutes() {
  const double w = std::max(3.0, Px(0.22));
  for (const auto& route : sc_.escape_routes) {
    std::vector<cv::Point2d> pts;
    for (const auto& p : route) pts.push_back(S(p));
    double len = 0;
    for (size_t i = 0; i + 1 < route.size(); ++i) len += (route[i + 1] - route[i]).norm();
    DrawArrow(pts, st_.route, w, len > 1.5);
  }
  if (!st_.room_arrows) return;
  const Storey& s = *sc_.storey;
  for (const auto& o : s.openings) {
    if (o.kind != OpeningKind::kDoor) continue;
    const Space* a = s.FindSpace(o.space_a);
    const Space* b = s.FindSpace(o.space_b);
    if (!a || !b || a->kind != SpaceKind::kRoom || b->kind != SpaceKind::kCorridor) continue;
    if (Area(a->polygon) < 12) continue;
    const Vec2 c = InteriorPoint(a->polygon);
    Vec2 dir = o.centre - c;
    if (dir.norm() < 2.0) continue;
    const Vec2 start = c + dir * 0.45, end = o.centre - dir.normalized() * 0.3;
    DrawArrow({S(start), S(end)}, st_.route, std::max(2.0, w * 0.6), true);
  }
}

void Painter::DrawLabels() {
  for (const auto& sp : sc_.storey->spaces) {
    if (sp.kind != SpaceKind::kRoom || sp.ref.empty()) continue;
    const Vec2 c = InteriorPoint(sp.polygon);
    const Box2 b = Bounds(sp.polygon);
    const cv::Point2d p0 = S(b.min), p1 = S(b.max);
    const double room_w = std::abs(p1.x - p0.x), room_h = std::abs(p1.y - p0.y);
    int h = int(std::clamp(Px(0.5), 13.0, 40.0));
    while (h > 10 && text_.Measure(sp.ref, h, true).width > room_w * 0.85) --h;
    if (text_.Measure(sp.ref, h, true).width > room_w * 0.95 || h * 1.2 > room_h) continue;
    const bool with_name = !sp.name.empty() && h * 2.6 < room_h &&
                           text_.Measure(sp.name, int(h * 0.75), false).width < room_w * 0.9;
    cv::Point2d at = S(c);
    if (with_name) at.y -= h * 0.55;
    const cv::Rect box = text_.DrawCentred(img(), sp.ref, at, h, st_.text, true);
    r_.labels.push_back({sp.ref, sp.id, box});
    if (with_name) {
      const cv::Rect nb = text_.DrawCentred(img(), sp.name, cv::Point2d(at.x, at.y + h * 1.15), int(h * 0.75), st_.text);
      r_.labels.push_back({sp.name, sp.id, nb});
    }
  }
}

void Painter::DrawSign(const std::string& code, cv::Point2d c, double size) {
  const double h = size / 2;
  const cv::Point tl(int(c.x - h), int(c.y - h)), br(int(c.x + h), int(c.y + h));
  const double u = size / 10.0;  // pictogram unit
  auto P = [&](double x, double y) { return cv::Point(int(std::lround(c.x + x * u)), int(std::lround(c.y + y * u))); };
  const int lw = std::max(1, int(u * 0.9));
  const char cat = code[0];
  if (cat == 'E' || cat == 'F') {
    cv::rectangle(img(), tl, br, cat == 'E' ? kGreen : kRed, -1, cv::LINE_AA);
    cv::rectangle(img(), tl + cv::Point(int(u * 0.4), int(u * 0.4)), br - cv::Point(int(u * 0.4), int(u * 0.4)), kWhite,
                  std::max(1, int(u * 0.25)), cv::LINE_AA);
  }
  if (code == "E001" || code == "E002") {
    const double m = code == "E001" ? 1 : -1;  // running direction
    cv::rectangle(img(), P(m * 1.5, -3.5), P(m * 3.5, 3.5), kWhite, std::max(1, lw / 2), cv::LINE_AA);
    cv::circle(img(), P(-m * 0.6, -2.6), int(u * 0.9), kWhite, -1, cv::LINE_AA);
    cv::line(img(), P(-m * 0.9, -1.4), P(-m * 1.8, 1.0), kWhite, lw, cv::LINE_AA);
    cv::line(img(), P(-m * 1.8, 1.0), P(-m * 0.6, 3.4), kWhite, lw, cv::LINE_AA);
    cv::line(img(), P(-m * 1.8, 1.0), P(-m * 3.4, 2.6), kWhite, lw, cv::LINE_AA);
    cv::line(img(), P(-m * 1.1, -0.8), P(m * 0.8, -1.2), kWhite, lw, cv::LINE_AA);
    cv::line(img(), P(-m * 1.1, -0.8), P(-m * 3.2, -0.4), kWhite, lw, cv::LINE_AA);
  } else if (code == "E003") {
    cv::rectangle(img(), P(-1, -3), P(1, 3), kWhite, -1);
    cv::rectangle(img(), P(-3, -1), P(3, 1), kWhite, -1);
  } else if (code == "E004") {
    cv::rectangle(img(), P(-1, -3), P(1, 0.6), kWhite, -1);
    cv::rectangle(img(), P(-2.6, -1.4), P(2.6, -0.2), kWhite, -1);
    cv::ellipse(img(), P(0, 1.8), cv::Size(int(u * 3), int(u * 1.4)), 0, 0, 180, kWhite, lw, cv::LINE_AA);
  } else if (code == "E007") {
    for (int k = 0; k < 4; ++k) {
      const double a = k * M_PI / 2;
      const double ca = std::cos(a), sa = std::sin(a);
      std::vector<cv::Point> tri = {P(ca * 1.3, sa * 1.3), P(ca * 3.6 - sa * 1.1, sa * 3.6 + ca * 1.1),
                                    P(ca * 3.6 + sa * 1.1, sa * 3.6 - ca * 1.1)};
      cv::fillConvexPoly(img(), tri, kWhite, cv::LINE_AA);
    }
    cv::circle(img(), P(0, 0), int(u * 0.8), kWhite, -1, cv::LINE_AA);
  } else if (code == "E010") {
    cv::circle(img(), P(-1.2, -1.0), int(u * 1.5), kWhite, -1, cv::LINE_AA);
    cv::circle(img(), P(1.2, -1.0), int(u * 1.5), kWhite, -1, cv::LINE_AA);
    std::vector<cv::Point> tri = {P(-2.6, -0.4), P(2.6, -0.4), P(0, 3.0)};
    cv::fillConvexPoly(img(), tri, kWhite, cv::LINE_AA);
    std::vector<cv::Point> bolt = {P(0.4, -2.0), P(-0.8, 0.2), P(0.3, 0.2), P(-0.4, 2.0)};
    cv::polylines(img(), bolt, false, kGreen, std::max(1, lw / 2), cv::LINE_AA);
  } else if (code == "F001") {
    cv::rectangle(img(), P(-1.2, -1.6), P(1.2, 3.6), kWhite, -1, cv::LINE_AA);
    cv::circle(img(), P(0, -1.6), int(u * 1.2), kWhite, -1, cv::LINE_AA);
    cv::line(img(), P(0, -2.8), P(2.4, -3.4), kWhite, lw, cv::LINE_AA);
    cv::line(img(), P(2.4, -3.4), P(3.0, -1.0), kWhite, std::max(1, lw / 2), cv::LINE_AA);
  } else if (code == "F002") {
    cv::circle(img(), P(0, 0), int(u * 3.2), kWhite, lw, cv::LINE_AA);
    cv::circle(img(), P(0, 0), int(u * 1.8), kWhite, lw, cv::LINE_AA);
    cv::circle(img(), P(0, 0), int(u * 0.5), kWhite, -1, cv::LINE_AA);
    cv::line(img(), P(3.2, 0), P(4.0, 3.6), kWhite, lw, cv::LINE_AA);
  } else if (code == "F005") {
    cv::rectangle(img(), P(-2.8, -3.2), P(2.8, 3.2), kWhite, lw, cv::LINE_AA);
    cv::circle(img(), P(0, -0.4), int(u * 1.4), kWhite, -1, cv::LINE_AA);
    cv::line(img(), P(-1.8, 2.2), P(1.8, 2.2), kWhite, lw, cv::LINE_AA);
  } else if (code == "W012") {
    std::vector<cv::Point> tri = {P(0, -4.6), P(5, 4.2), P(-5, 4.2)};
    cv::fillConvexPoly(img(), tri, kYellow, cv::LINE_AA);
    cv::polylines(img(), tri, true, kBlack, lw, cv::LINE_AA);
    std::vector<cv::Point> bolt = {P(0.8, -2.2), P(-0.9, 0.9), P(0.6, 0.6), P(-0.6, 3.2)};
    cv::polylines(img(), bolt, false, kBlack, lw, cv::LINE_AA);
  } else if (code == "M001") {
    cv::circle(img(), P(0, 0), int(h), kBlue, -1, cv::LINE_AA);
    cv::rectangle(img(), P(-0.6, -3.2), P(0.6, 1.0), kWhite, -1);
    cv::circle(img(), P(0, 2.4), int(u * 0.8), kWhite, -1, cv::LINE_AA);
  }
}

void Painter::PlaceSymbols() {
  const Storey& s = *sc_.storey;
  const double size = std::clamp(Px(1.15), 26.0, 72.0);
  auto add = [&](const std::string& code, const std::string& cat, const Vec2& local, bool over_wall) {
    SheetSymbol sym{code, cat, local, {0, 0}, size, over_wall};
    const cv::Point2d p = S(local);
    sym.sheet = Vec2(p.x, p.y);
    // Keep symbols apart from each other.
    for (const auto& o : r_.symbols)
      if ((o.sheet - sym.sheet).norm() < size * 1.1) return;
    r_.symbols.push_back(sym);
    DrawSign(code, p, size);
    if (std::find(used_signs_.begin(), used_signs_.end(), code) == used_signs_.end()) used_signs_.push_back(code);
  };
  // Nearest interior wall point to p (a symbol hung on a wall covers it).
  auto on_wall = [&](const Vec2& p, Vec2* out) {
    double best = 2.5;
    bool found = false;
    for (const auto& w : s.walls) {
      if (w.exterior) continue;
      const Vec2 ab = w.end - w.start;
      const double t = std::clamp((p - w.start).dot(ab) / ab.squaredNorm(), 0.1, 0.9);
      const Vec2 q = w.start + ab * t;
      if ((q - p).norm() < best) {
        best = (q - p).norm();
        *out = q;
        found = true;
      }
    }
    return found;
  };
  for (size_t i = 0; i < sc_.corridor_points.size(); ++i) {
    const Vec2& p = sc_.corridor_points[i];
    Vec2 q;
    if (i % 5 == 2 && on_wall(p, &q)) add("F001", "fire", q, true);
    else if (i % 9 == 6 && rng_.B(0.6) && on_wall(p, &q)) add("F002", "fire", q, true);
  }
  for (const auto& o : s.openings) {
    const Wall* w = s.FindWall(o.wall);
    if (!w) continue;
    const Vec2 d = (w->end - w->start).normalized();
    if (o.kind == OpeningKind::kExit) {
      const Vec2 n(-d.y(), d.x());
      const bool left_inside = !w->left_space.empty();
      const Vec2 out_dir = left_inside ? Vec2(-n) : n;
      add(rng_.B(0.5) ? "E001" : "E002", "escape", o.centre + out_dir * (size / r_.scale_px_per_m * 0.35), true);
      add("F005", "fire", o.centre + d * (o.width_m / 2 + size / r_.scale_px_per_m * 0.7), true);
      if (rng_.B(0.5)) add("E007", "escape", o.centre + out_dir * (size / r_.scale_px_per_m * 2.5 + 3.0), false);
    } else if (o.kind == OpeningKind::kDoor) {
      const Space* a = s.FindSpace(o.space_a);
      if (a && a->kind == SpaceKind::kStairs && rng_.B(0.7))
        add("F005", "fire", o.centre + d * (o.width_m / 2 + size / r_.scale_px_per_m * 0.7), true);
    }
  }
  // First aid, defibrillator, hazards in rooms.
  std::vector<const Space*> rooms;
  for (const auto& sp : s.spaces)
    if (sp.kind == SpaceKind::kRoom && Area(sp.polygon) > 12) rooms.push_back(&sp);
  if (!rooms.empty()) add("E003", "escape", InteriorPoint(rng_.Pick(rooms)->polygon) + Vec2(0.0, 0.0), false);
  if (!rooms.empty() && rng_.B(0.5)) add("E004", "escape", InteriorPoint(rng_.Pick(rooms)->polygon), false);
  if (!sc_.corridor_points.empty() && rng_.B(0.5)) add("E010", "escape", rng_.Pick(sc_.corridor_points), false);
  for (const auto& sp : s.spaces)
    if (sp.kind == SpaceKind::kRoom && Area(sp.polygon) < 12 && rng_.B(0.15)) {
      add("W012", "warning", InteriorPoint(sp.polygon), false);
      break;
    }
  if (rng_.B(0.2) && !rooms.empty()) add("M001", "mandatory", InteriorPoint(rng_.Pick(rooms)->polygon), false);
}

void Painter::DrawYouAreHere() {
  if (!sc_.storey->viewpoint) return;
  const Vec2 p = sc_.storey->viewpoint->position;
  const cv::Point2d c = S(p);
  r_.you_are_here = c;
  const double rad = std::clamp(Px(0.55), 9.0, 26.0);
  // Facing direction on the sheet: up, by construction (plus the small rotation jitter).
  const double jitter = (r_.plan_rotation_deg - sc_.storey->viewpoint->facing_deg) * M_PI / 180;
  const cv::Point2d up(std::sin(jitter), -std::cos(jitter));
  const cv::Point2d v(-up.y, up.x);
  std::vector<cv::Point> wedge = {c + up * (rad * 2.6), c + v * (rad * 0.9), c - v * (rad * 0.9)};
  cv::fillConvexPoly(img(), wedge, kRed, cv::LINE_AA);
  cv::circle(img(), c, int(rad), kRed, -1, cv::LINE_AA);
  cv::circle(img(), c, int(rad * 0.45), kWhite, -1, cv::LINE_AA);
  const int th = int(std::clamp(Px(0.45), 14.0, 34.0));
  text_.Draw(img(), str_.you_are_here, cv::Point(int(c.x + rad * 1.4), int(c.y + rad * 0.6)), th, kRed, true);
  SheetSymbol yah{"YAH", "marker", p, Vec2(c.x, c.y), rad * 2, false};
  r_.symbols.push_back(yah);
}

void Painter::DrawNorthArrow() {
  const cv::Rect& pr = r_.plan_region;
  const cv::Point2d c(pr.x + pr.width - 90, pr.y + 90);
  r_.north_arrow = c;
  // North (local +y) on the sheet.
  cv::Point2d n(r_.b, r_.d);
  n /= std::hypot(n.x, n.y);
  r_.north_deg_on_sheet = std::atan2(n.x, -n.y) * 180 / M_PI;
  const cv::Point2d v(-n.y, n.x);
  cv::circle(img(), c, 60, st_.text, 3, cv::LINE_AA);
  std::vector<cv::Point> tri = {c + n * 55, c + v * 18, c - n * 40, c - v * 18};
  cv::fillConvexPoly(img(), std::vector<cv::Point>{tri[0], tri[1], tri[2]}, st_.text, cv::LINE_AA);
  cv::polylines(img(), tri, true, st_.text, 2, cv::LINE_AA);
  text_.DrawCentred(img(), "N", c + n * 82, 30, st_.text, true);
}

void Painter::DrawInset() {
  const cv::Rect& r = r_.inset;
  cv::rectangle(img(), r, st_.text, 2);
  text_.Draw(img(), str_.inset, cv::Point(r.x + 10, r.y + 8), 24, st_.text, true);
  // North-up site plan of the neighbourhood.
  std::vector<const Polygon*> all = {&sc_.building->footprint};
  for (const auto& n : sc_.neighbours) all.push_back(&n);
  double minx = 1e300, maxx = -1e300, miny = 1e300, maxy = -1e300;
  for (const auto* p : all)
    for (const auto& v : p->outer) {
      minx = std::min(minx, v.x()); maxx = std::max(maxx, v.x());
      miny = std::min(miny, v.y()); maxy = std::max(maxy, v.y());
    }
  const cv::Rect in(r.x + 12, r.y + 44, r.width - 24, r.height - 56);
  const double s = std::min(in.width / (maxx - minx), in.height / (maxy - miny));
  auto map = [&](const Vec2& v) {
    return cv::Point(int(in.x + (v.x() - minx) * s + (in.width - (maxx - minx) * s) / 2),
                     int(in.y + (maxy - v.y()) * s + (in.height - (maxy - miny) * s) / 2));
  };
  for (size_t i = 0; i < all.size(); ++i) {
    std::vector<std::vector<cv::Point>> rings(1);
    for (const auto& v : all[i]->outer) rings[0].push_back(map(v));
    for (const auto& h : all[i]->holes) {
      rings.emplace_back();
      for (const auto& v : h) rings.back().push_back(map(v));
    }
    cv::fillPoly(img(), rings, i == 0 ? kRed : cv::Scalar(150, 150, 150), cv::LINE_AA);
  }
}

void Painter::DrawLegend() {
  const cv::Rect& r = r_.legend;
  cv::rectangle(img(), r, st_.text, 2);
  text_.Draw(img(), str_.legend, cv::Point(r.x + 12, r.y + 10), 28, st_.text, true);
  std::vector<std::string> codes = used_signs_;
  codes.push_back("ROUTE");
  codes.push_back("YAH");
  const int row_h = 54;
  const bool horizontal = r.width > 2 * r.height;
  int x = r.x + 16, y = r.y + 56;
  for (const auto& code : codes) {
    if (horizontal) {
      if (x + 360 > r.x + r.width) { x = r.x + 16; y += row_h; }
      if (y + row_h > r.y + r.height) break;
    } else if (y + row_h > r.y + r.height) {
      break;
    }
    const cv::Point2d ic(x + 22, y + 22);
    if (code == "ROUTE") {
      const double w = 8;
      DrawArrow({ic - cv::Point2d(22, 0), ic + cv::Point2d(24, 0)}, st_.route, w, true);
    } else if (code == "YAH") {
      cv::circle(img(), ic, 14, kRed, -1, cv::LINE_AA);
      cv::circle(img(), ic, 6, kWhite, -1, cv::LINE_AA);
    } else {
      DrawSign(code, ic, 44);
    }
    const auto it = str_.sign.find(code);
    text_.Draw(img(), it == str_.sign.end() ? code : it->second, cv::Point(x + 58, y + 8), 24, st_.text);
    if (horizontal) x += 380; else y += row_h;
  }
}

void Painter::DrawPanels() {
  const int W = kSheetW;
  const std::string storey_name = str_.storey_prefix + " " + std::to_string(sc_.storey->index);
  if (st_.name == "din") {
    cv::rectangle(img(), r_.title, kGreen, -1);
    text_.Draw(img(), str_.title, cv::Point(60, 40), 96, kWhite, true);
    text_.Draw(img(), sc_.building_name + " · " + storey_name, cv::Point(int(0.56 * W), 60), 54, kWhite, true);
  } else if (st_.name == "fr") {
    cv::rectangle(img(), r_.title, cv::Scalar(140, 60, 0), -1);
    cv::rectangle(img(), cv::Rect(0, r_.title.height, W, 14), kRed, -1);
    text_.Draw(img(), str_.title, cv::Point(60, 44), 100, kWhite, true);
    text_.Draw(img(), sc_.building_name + " — " + storey_name, cv::Point(int(0.55 * W), 70), 50, kWhite);
  } else if (st_.name == "ru") {
    text_.DrawCentred(img(), str_.title, cv::Point2d(W / 2.0, 110), 150, kBlack, true);
    text_.DrawCentred(img(), str_.subtitle + " · " + storey_name, cv::Point2d(W / 2.0, 230), 56, kBlack);
  } else {
    cv::rectangle(img(), cv::Rect(40, 40, kSheetW - 80, kSheetH - 80), kBlack, 4);
    const cv::Rect& t = r_.title;
    cv::rectangle(img(), t, kBlack, 3);
    cv::line(img(), cv::Point(t.x, t.y + t.height / 2), cv::Point(t.x + t.width, t.y + t.height / 2), kBlack, 2);
    cv::line(img(), cv::Point(t.x + t.width * 2 / 3, t.y), cv::Point(t.x + t.width * 2 / 3, t.y + t.height), kBlack, 2);
    text_.Draw(img(), str_.title, cv::Point(t.x + 16, t.y + 16), 48, kBlack, true);
    text_.Draw(img(), sc_.building_name, cv::Point(t.x + 16, t.y + t.height / 2 + 14), 34, kBlack);
    text_.Draw(img(), storey_name, cv::Point(t.x + t.width * 2 / 3 + 16, t.y + 16), 40, kBlack, true);
    text_.Draw(img(), "DWG " + std::to_string(1000 + rng_.I(0, 8999)), cv::Point(t.x + t.width * 2 / 3 + 16, t.y + t.height / 2 + 14), 32, kBlack);
  }
  // Instruction panels.
  const cv::Rect& r = r_.instructions;
  const size_t n = str_.panel_titles.size();
  const int gap = 16;
  const int ph = n ? (r.height - int(n - 1) * gap) / int(n) : 0;
  for (size_t i = 0; i < n; ++i) {
    const cv::Rect p(r.x, r.y + int(i) * (ph + gap), r.width, ph);
    const cv::Scalar head = st_.name == "din" ? (i == 0 ? kRed : kGreen)
                           : st_.name == "fr" ? std::vector<cv::Scalar>{kRed, cv::Scalar(0, 140, 255), kGreen}[i % 3]
                           : st_.name == "ru" ? kRed : kBlack;
    cv::rectangle(img(), cv::Rect(p.x, p.y, p.width, 56), head, -1);
    cv::rectangle(img(), p, head, 3);
    text_.Draw(img(), str_.panel_titles[i], cv::Point(p.x + 12, p.y + 12), 30, kWhite, true);
    int y = p.y + 74;
    for (const auto& line : str_.panel_lines[i]) {
      if (y + 34 > p.y + p.height) break;
      std::string s = line;
      while (s.size() > 4 && text_.Measure("• " + s, 26, false).width > p.width - 24) s = s.substr(0, s.size() - 2);
      text_.Draw(img(), "• " + s, cv::Point(p.x + 12, y), 26, st_.text);
      y += 40;
    }
  }
  // Scale bar.
  const cv::Rect& pr = r_.plan_region;
  const double m10 = Px(10);
  const cv::Point b0(pr.x + 20, pr.y + pr.height - 30);
  cv::rectangle(img(), cv::Rect(b0.x, b0.y, int(m10 / 2), 12), st_.text, -1);
  cv::rectangle(img(), cv::Rect(b0.x + int(m10 / 2), b0.y, int(m10 / 2), 12), st_.text, 2);
  text_.Draw(img(), "0", cv::Point(b0.x - 6, b0.y - 34), 24, st_.text);
  text_.Draw(img(), "10 m", cv::Point(b0.x + int(m10) - 10, b0.y - 34), 24, st_.text);
}

SheetResult Painter::Render() {
  r_.image = cv::Mat3b(kSheetH, kSheetW, cv::Vec3b(uchar(st_.paper[0]), uchar(st_.paper[1]), uchar(st_.paper[2])));
  r_.font_note = text_.note();
  Layout();
  PlaceAndScale();
  DrawPanels();
  DrawPlan();
  DrawOpenings();
  DrawStairs();
  DrawRoutes();
  DrawLabels();
  PlaceSymbols();
  DrawYouAreHere();
  DrawNorthArrow();
  DrawInset();
  DrawLegend();
  return r_;
}

}  // namespace

SheetResult RenderSheet(const PlanScene& scene, const std::string& style, Rng& rng) {
  IK_CHECK(scene.building && scene.storey);
  Painter p(scene, StyleFor(style), rng);
  return p.Render();
}

}  // namespace indoorkit::samples::internal
