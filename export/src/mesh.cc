// Triangle meshes for viewers: glTF 2.0 binary (.glb) and Wavefront OBJ (+ .mtl).
// A mesh per space (its closed prism), the walls of each storey (each wall's centre line
// widened by its thickness) and a floor slab per storey. Local metres, y up (x east, y up, z south), as
// glTF prescribes; OBJ uses the same axes. Planar faces with holes are triangulated by a
// constrained Delaunay triangulation (CGAL), keeping only the triangles inside the face.
#include <CGAL/Constrained_Delaunay_triangulation_2.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Triangulation_face_base_with_info_2.h>
#include <CGAL/Triangulation_vertex_base_with_info_2.h>

#include <cstring>
#include <deque>
#include <filesystem>
#include <nlohmann/json.hpp>

#include "formats.h"
#include "indoorkit/navmodel/error.h"
#include "indoorkit/navmodel/io.h"
#include "shapes.h"

namespace indoorkit::exporter {

namespace {

using K = CGAL::Exact_predicates_inexact_constructions_kernel;
struct FaceInfo {
  int nesting = -1;
  bool inside() const { return nesting % 2 == 1; }
};
using Vb = CGAL::Triangulation_vertex_base_with_info_2<int, K>;
using Fbb = CGAL::Triangulation_face_base_with_info_2<FaceInfo, K>;
using Fb = CGAL::Constrained_triangulation_face_base_2<K, Fbb>;
using Tds = CGAL::Triangulation_data_structure_2<Vb, Fb>;
using CDT = CGAL::Constrained_Delaunay_triangulation_2<K, Tds, CGAL::Exact_predicates_tag>;

struct Material {
  std::string name;
  float r, g, b;
};
const std::vector<Material>& Materials() {
  static const std::vector<Material> m = {
      {"room", 0.96f, 0.84f, 0.62f},   {"corridor", 0.62f, 0.80f, 0.95f}, {"stairs", 0.95f, 0.55f, 0.35f},
      {"elevator", 0.70f, 0.60f, 0.90f}, {"shaft", 0.55f, 0.55f, 0.55f},   {"unknown", 0.85f, 0.85f, 0.85f},
      {"wall", 0.45f, 0.45f, 0.48f},   {"floor", 0.70f, 0.68f, 0.64f}};
  return m;
}
int MaterialIndex(const std::string& name) {
  for (size_t i = 0; i < Materials().size(); ++i)
    if (Materials()[i].name == name) return static_cast<int>(i);
  return 5;
}

struct Mesh {
  std::string name;
  int material = 0;
  std::vector<float> positions, normals;  // xyz per vertex, y up
  std::vector<uint32_t> indices;
};

void MarkDomains(CDT& cdt) {
  for (auto f = cdt.all_faces_begin(); f != cdt.all_faces_end(); ++f) f->info().nesting = -1;
  std::deque<CDT::Face_handle> border{cdt.infinite_face()};
  int level = 0;
  auto flood = [&](CDT::Face_handle start, int index) {
    std::deque<CDT::Face_handle> queue{start};
    while (!queue.empty()) {
      CDT::Face_handle fh = queue.front();
      queue.pop_front();
      if (fh->info().nesting != -1) continue;
      fh->info().nesting = index;
      for (int i = 0; i < 3; ++i) {
        CDT::Face_handle n = fh->neighbor(i);
        if (n->info().nesting != -1) continue;
        if (cdt.is_constrained(CDT::Edge(fh, i))) border.push_back(n);
        else queue.push_back(n);
      }
    }
  };
  while (!border.empty()) {
    std::deque<CDT::Face_handle> next;
    std::swap(next, border);
    for (auto fh : next)
      if (fh->info().nesting == -1) flood(fh, level);
    ++level;
  }
}

// Appends the triangulated face (in the local frame, z up) to the mesh, flat shaded.
void AddFace(const Face& face, Mesh* m, size_t* fallbacks) {
  const Vec3 n = FaceNormal(face);
  if (n.squaredNorm() == 0) return;
  std::vector<Vec3> verts;
  std::vector<std::array<int, 3>> tris;
  auto push_ring = [&](const Ring3& r) {
    for (const auto& p : r) verts.push_back(p);
  };
  push_ring(face.outer);
  for (const auto& h : face.holes) push_ring(h);
  // Convex faces without holes (every wall, most rooms) are fanned; the rest go to CGAL.
  const Ring outer2 = ProjectToPlane(face.outer, n);
  bool convex = face.holes.empty() && outer2.size() >= 3;
  for (size_t i = 0; convex && i < outer2.size(); ++i) {
    const size_t k = outer2.size();
    const Vec2 &a = outer2[i], &b = outer2[(i + 1) % k], &c = outer2[(i + 2) % k];
    convex = (b - a).x() * (c - b).y() - (b - a).y() * (c - b).x() > 1e-12;
  }
  if (convex) {
    for (size_t i = 1; i + 1 < face.outer.size(); ++i) tris.push_back({0, static_cast<int>(i), static_cast<int>(i + 1)});
  } else {
    try {
      CDT cdt;
      int base = 0;
      auto insert_ring = [&](const Ring3& r) {
        std::vector<CDT::Vertex_handle> vh;
        const Ring r2 = ProjectToPlane(r, n);
        for (size_t i = 0; i < r.size(); ++i) {
          const Vec2& q = r2[i];
          auto v = cdt.insert(K::Point_2(q.x(), q.y()));
          v->info() = base + static_cast<int>(i);
          vh.push_back(v);
        }
        for (size_t i = 0; i < vh.size(); ++i)
          if (vh[i] != vh[(i + 1) % vh.size()]) cdt.insert_constraint(vh[i], vh[(i + 1) % vh.size()]);
        base += static_cast<int>(r.size());
      };
      insert_ring(face.outer);
      for (const auto& h : face.holes) insert_ring(h);
      MarkDomains(cdt);
      for (auto f = cdt.finite_faces_begin(); f != cdt.finite_faces_end(); ++f)
        if (f->info().inside())
          tris.push_back({f->vertex(0)->info(), f->vertex(1)->info(), f->vertex(2)->info()});
    } catch (const std::exception&) {
      // Crossing constraints (an invalid ring): a fan is better than nothing; counted.
      ++*fallbacks;
      tris.clear();
      for (size_t i = 1; i + 1 < face.outer.size(); ++i)
        tris.push_back({0, static_cast<int>(i), static_cast<int>(i + 1)});
    }
  }
  const uint32_t first = static_cast<uint32_t>(m->positions.size() / 3);
  for (const auto& p : verts) {
    m->positions.insert(m->positions.end(), {float(p.x()), float(p.z()), float(-p.y())});
    m->normals.insert(m->normals.end(), {float(n.x()), float(n.z()), float(-n.y())});
  }
  for (const auto& t : tris)
    for (int k : t) m->indices.push_back(first + static_cast<uint32_t>(k));
}

std::vector<Mesh> BuildMeshes(const Building& b, Report* report) {
  CheckFinite(b);
  const Frame frame = Frame::Local(4);
  const BuildingShape shape = BuildShapes(b, frame, report);
  std::vector<Mesh> meshes;
  size_t fallbacks = 0;
  for (const auto& s : shape.spaces) {
    Mesh m;
    m.name = s.space->id + (s.space->ref.empty() ? "" : " " + s.space->ref) +
             (s.space->name.empty() ? "" : " " + s.space->name);
    m.material = MaterialIndex(SpaceKindName(s.space->kind));
    for (const auto& f : s.faces) AddFace(f, &m, &fallbacks);
    meshes.push_back(std::move(m));
  }
  for (const Storey* st : b.StoreysByIndex()) {
    const double z0 = st->elevation_m;
    // All walls of a storey in one mesh: thousands of wall meshes would only cost draw calls.
    Mesh walls;
    walls.name = "walls " + std::to_string(st->index);
    walls.material = MaterialIndex("wall");
    for (const auto& w : st->walls) {
      const Vec2 d = w.end - w.start;
      if (d.norm() < 1e-3 || w.thickness_m <= 0) continue;
      const Vec2 n = Vec2(-d.y(), d.x()).normalized() * (w.thickness_m / 2);
      Polygon box{{w.start - n, w.end - n, w.end + n, w.start + n}, {}};
      for (const auto& f : ExtrudePolygon(box, z0, z0 + (w.height_m > 0 ? w.height_m : st->height_m)))
        AddFace(f, &walls, &fallbacks);
    }
    meshes.push_back(std::move(walls));
    if (!b.footprint.outer.empty()) {
      Mesh m;
      m.name = "floor " + std::to_string(st->index) + (st->name.empty() ? "" : " " + st->name);
      m.material = MaterialIndex("floor");
      for (const auto& f : ExtrudePolygon(b.footprint, z0 - 0.05, z0)) AddFace(f, &m, &fallbacks);
      meshes.push_back(std::move(m));
    }
  }
  if (fallbacks > 0 && report)
    report->Add(Code::kExportSpaceSkipped, Severity::kWarning, "export", b.id,
                std::to_string(fallbacks) + " face(s) with crossing rings were fan-triangulated (may look wrong)");
  meshes.erase(std::remove_if(meshes.begin(), meshes.end(), [](const Mesh& m) { return m.indices.empty(); }),
               meshes.end());
  return meshes;
}

template <typename T>
void Append(std::string* buf, const std::vector<T>& v) {
  buf->append(reinterpret_cast<const char*>(v.data()), v.size() * sizeof(T));
}

}  // namespace

void WriteGlb(const Building& b, const std::string& path, Report* report) {
  using json = nlohmann::json;
  const std::vector<Mesh> meshes = BuildMeshes(b, report);
  std::string vbuf, ibuf;
  json accessors = json::array(), jmeshes = json::array(), nodes = json::array(), children = json::array();
  for (size_t i = 0; i < meshes.size(); ++i) {
    const Mesh& m = meshes[i];
    float lo[3] = {1e30f, 1e30f, 1e30f}, hi[3] = {-1e30f, -1e30f, -1e30f};
    for (size_t k = 0; k < m.positions.size(); ++k) {
      lo[k % 3] = std::min(lo[k % 3], m.positions[k]);
      hi[k % 3] = std::max(hi[k % 3], m.positions[k]);
    }
    const size_t nv = m.positions.size() / 3;
    const int acc = static_cast<int>(accessors.size());
    accessors.push_back({{"bufferView", 0}, {"byteOffset", vbuf.size()}, {"componentType", 5126}, {"count", nv},
                         {"type", "VEC3"}, {"min", {lo[0], lo[1], lo[2]}}, {"max", {hi[0], hi[1], hi[2]}}});
    Append(&vbuf, m.positions);
    accessors.push_back({{"bufferView", 0}, {"byteOffset", vbuf.size()}, {"componentType", 5126}, {"count", nv},
                         {"type", "VEC3"}});
    Append(&vbuf, m.normals);
    accessors.push_back({{"bufferView", 1}, {"byteOffset", ibuf.size()}, {"componentType", 5125},
                         {"count", m.indices.size()}, {"type", "SCALAR"}});
    Append(&ibuf, m.indices);
    jmeshes.push_back({{"name", m.name},
                       {"primitives", json::array({{{"attributes", {{"POSITION", acc}, {"NORMAL", acc + 1}}},
                                                    {"indices", acc + 2},
                                                    {"material", m.material},
                                                    {"mode", 4}}})}});
    nodes.push_back({{"name", m.name}, {"mesh", static_cast<int>(i)}});
    children.push_back(static_cast<int>(i));
  }
  nodes.push_back({{"name", b.name.empty() ? b.id : b.name}, {"children", children}});
  json materials = json::array();
  for (const auto& mat : Materials())
    materials.push_back({{"name", mat.name},
                         {"pbrMetallicRoughness",
                          {{"baseColorFactor", {mat.r, mat.g, mat.b, 1.0}}, {"metallicFactor", 0.0}, {"roughnessFactor", 0.9}}}});
  const size_t bin_len = vbuf.size() + ibuf.size();
  json views = json::array();
  views.push_back({{"buffer", 0}, {"byteOffset", 0}, {"byteLength", vbuf.size()}, {"target", 34962}});
  views.push_back({{"buffer", 0}, {"byteOffset", vbuf.size()}, {"byteLength", ibuf.size()}, {"target", 34963}});
  json doc = {{"asset", {{"version", "2.0"}, {"generator", "IndoorKit"}}},
              {"scene", 0},
              {"scenes", json::array({{{"name", b.id}, {"nodes", json::array({static_cast<int>(meshes.size())})}}})},
              {"nodes", nodes},
              {"meshes", jmeshes},
              {"materials", materials},
              {"accessors", accessors},
              {"bufferViews", views},
              {"buffers", json::array({{{"byteLength", bin_len}}})}};
  if (meshes.empty()) {
    doc.erase("meshes");
    doc.erase("accessors");
    doc.erase("bufferViews");
    doc.erase("buffers");
  }
  std::string js = doc.dump(-1, ' ', false, json::error_handler_t::replace);
  while (js.size() % 4) js += ' ';
  std::string bin = vbuf + ibuf;
  while (bin.size() % 4) bin += '\0';
  auto u32 = [](std::string* s, uint32_t v) { s->append(reinterpret_cast<const char*>(&v), 4); };
  std::string out;
  const bool has_bin = !meshes.empty();
  u32(&out, 0x46546C67);  // "glTF"
  u32(&out, 2);
  u32(&out, static_cast<uint32_t>(12 + 8 + js.size() + (has_bin ? 8 + bin.size() : 0)));
  u32(&out, static_cast<uint32_t>(js.size()));
  u32(&out, 0x4E4F534A);  // "JSON"
  out += js;
  if (has_bin) {
    u32(&out, static_cast<uint32_t>(bin.size()));
    u32(&out, 0x004E4942);  // "BIN\0"
    out += bin;
  }
  WriteFileAtomic(path, out);
}

void WriteObj(const Building& b, const std::string& path, Report* report) {
  const std::vector<Mesh> meshes = BuildMeshes(b, report);
  std::filesystem::path mtl_path = std::filesystem::path(path).replace_extension(".mtl");
  std::string mtl = "# IndoorKit materials\n";
  for (const auto& m : Materials())
    mtl += "newmtl " + m.name + "\nKd " + FormatFixed(m.r, 3) + " " + FormatFixed(m.g, 3) + " " + FormatFixed(m.b, 3) +
           "\nd 1.0\n";
  std::string obj = "# IndoorKit " + b.id + ": local metres, y up\nmtllib " + mtl_path.filename().string() + "\n";
  size_t base = 1;
  char buf[128];
  for (const auto& m : meshes) {
    std::string name = m.name;
    // One token: OBJ readers end an object name at white space.
    for (char& c : name)
      if (static_cast<unsigned char>(c) <= 0x20) c = '_';
    obj += "o " + name + "\nusemtl " + Materials()[m.material].name + "\n";
    const size_t nv = m.positions.size() / 3;
    for (size_t i = 0; i < nv; ++i) {
      std::snprintf(buf, sizeof buf, "v %.4f %.4f %.4f\n", m.positions[3 * i], m.positions[3 * i + 1], m.positions[3 * i + 2]);
      obj += buf;
    }
    for (size_t i = 0; i < nv; ++i) {
      std::snprintf(buf, sizeof buf, "vn %.4f %.4f %.4f\n", m.normals[3 * i], m.normals[3 * i + 1], m.normals[3 * i + 2]);
      obj += buf;
    }
    for (size_t t = 0; t + 2 < m.indices.size(); t += 3) {
      std::snprintf(buf, sizeof buf, "f %zu//%zu %zu//%zu %zu//%zu\n", base + m.indices[t], base + m.indices[t],
                    base + m.indices[t + 1], base + m.indices[t + 1], base + m.indices[t + 2], base + m.indices[t + 2]);
      obj += buf;
    }
    base += nv;
  }
  WriteFileAtomic(mtl_path.string(), mtl);
  WriteFileAtomic(path, obj);
}

}  // namespace indoorkit::exporter
