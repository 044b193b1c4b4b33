#pragma once
// In-process XML Schema validation with libxml2: the project's offline catalog
// (tests/data/schemas/catalog.xml) and a loader that never touches the network.
#include <libxml/catalog.h>
#include <libxml/parser.h>
#include <libxml/xmlIO.h>
#include <libxml/xmlschemas.h>

#include <map>
#include <memory>
#include <string>

#include "../test_util.h"

namespace indoorkit::test {

inline std::string SchemaPath(const std::string& rel) { return DataPath("schemas/" + rel); }

namespace detail {
inline void CollectError(void* ctx, const char* fmt, ...) {
  char buf[1024];
  va_list ap;
  va_start(ap, fmt);
  std::vsnprintf(buf, sizeof buf, fmt, ap);
  va_end(ap);
  auto* s = static_cast<std::string*>(ctx);
  if (s->size() < 20000) *s += buf;
}
inline void InitOnce() {
  static bool done = false;
  if (done) return;
  done = true;
  xmlInitParser();
  xmlInitializeCatalog();
  xmlLoadCatalog(SchemaPath("catalog.xml").c_str());
  // Resolves through the catalog, refuses anything still pointing at the network.
  xmlSetExternalEntityLoader(xmlNoNetExternalEntityLoader);
}
}  // namespace detail

/// Validates `file` against `xsd` (relative to tests/data/schemas). Returns "" if valid,
/// else the validator's messages.
inline std::string ValidateXml(const std::string& file, const std::string& xsd) {
  detail::InitOnce();
  static std::map<std::string, xmlSchemaPtr> cache;
  std::string errors;
  xmlSchemaPtr& schema = cache[xsd];
  if (!schema) {
    xmlSchemaParserCtxtPtr pc = xmlSchemaNewParserCtxt(SchemaPath(xsd).c_str());
    xmlSchemaSetParserErrors(pc, detail::CollectError, detail::CollectError, &errors);
    schema = xmlSchemaParse(pc);
    xmlSchemaFreeParserCtxt(pc);
    if (!schema) return "schema " + xsd + " did not parse: " + errors;
    errors.clear();
  }
  xmlSchemaValidCtxtPtr vc = xmlSchemaNewValidCtxt(schema);
  xmlSchemaSetValidErrors(vc, detail::CollectError, detail::CollectError, &errors);
  const int rc = xmlSchemaValidateFile(vc, file.c_str(), XML_PARSE_NONET);
  xmlSchemaFreeValidCtxt(vc);
  if (rc == 0) return "";
  return errors.empty() ? "validation failed (code " + std::to_string(rc) + ")" : errors;
}

}  // namespace indoorkit::test
