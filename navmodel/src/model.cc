#include "indoorkit/navmodel/model.h"

#include <algorithm>

#include <cstring>

namespace indoorkit {

namespace {
template <typename E, size_t N>
bool ParseByName(const std::string& name, const char* const (&names)[N], E* out) {
  for (size_t i = 0; i < N; ++i)
    if (name == names[i]) {
      *out = static_cast<E>(i);
      return true;
    }
  return false;
}
const char* const kSourceNames[] = {"plan", "osm", "trace", "ocr", "scan", "user", "generator"};
const char* const kSpaceKindNames[] = {"room", "corridor", "stairs", "elevator", "shaft", "unknown"};
const char* const kOpeningKindNames[] = {"door", "window", "exit"};
}  // namespace

const char* SourceName(Source s) { return kSourceNames[int(s)]; }
bool ParseSource(const std::string& n, Source* out) { return ParseByName(n, kSourceNames, out); }
const char* SpaceKindName(SpaceKind k) { return kSpaceKindNames[int(k)]; }
bool ParseSpaceKind(const std::string& n, SpaceKind* out) {
  return ParseByName(n, kSpaceKindNames, out);
}
const char* OpeningKindName(OpeningKind k) { return kOpeningKindNames[int(k)]; }
bool ParseOpeningKind(const std::string& n, OpeningKind* out) {
  return ParseByName(n, kOpeningKindNames, out);
}

const Space* Storey::FindSpace(const std::string& id) const {
  for (const auto& s : spaces)
    if (s.id == id) return &s;
  return nullptr;
}

const Wall* Storey::FindWall(const std::string& id) const {
  for (const auto& w : walls)
    if (w.id == id) return &w;
  return nullptr;
}

std::string SpaceLabel(const Space& s) {
  if (!s.ref.empty()) return s.ref;
  if (!s.name.empty()) return s.name;
  return s.id;
}

const Space* Building::FindSpace(const std::string& id) const {
  for (const auto& st : storeys)
    if (const Space* s = st.FindSpace(id)) return s;
  return nullptr;
}

std::vector<const Storey*> Building::StoreysByIndex() const {
  std::vector<const Storey*> out;
  for (const auto& s : storeys) out.push_back(&s);
  std::stable_sort(out.begin(), out.end(), [](const Storey* a, const Storey* b) { return a->index < b->index; });
  return out;
}

const Storey* Building::FindStorey(int index) const {
  for (const auto& s : storeys)
    if (s.index == index) return &s;
  return nullptr;
}

size_t Building::SpaceCount() const {
  size_t n = 0;
  for (const auto& s : storeys) n += s.spaces.size();
  return n;
}

}  // namespace indoorkit
