#include "xml_writer.h"

#include <fcntl.h>
#include <libxml/xmlwriter.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>

#include "indoorkit/navmodel/error.h"

namespace indoorkit::exporter {

namespace {

// Decodes one UTF-8 sequence at s[i]; returns its length, or 0 if it is invalid.
size_t DecodeUtf8(const std::string& s, size_t i, char32_t* cp) {
  const auto b = [&](size_t k) { return static_cast<unsigned char>(s[k]); };
  const unsigned char c = b(i);
  size_t n;
  char32_t v;
  if (c < 0x80) { *cp = c; return 1; }
  if ((c & 0xE0) == 0xC0) { n = 2; v = c & 0x1F; }
  else if ((c & 0xF0) == 0xE0) { n = 3; v = c & 0x0F; }
  else if ((c & 0xF8) == 0xF0) { n = 4; v = c & 0x07; }
  else return 0;
  if (i + n > s.size()) return 0;
  for (size_t k = 1; k < n; ++k) {
    if ((b(i + k) & 0xC0) != 0x80) return 0;
    v = (v << 6) | (b(i + k) & 0x3F);
  }
  // Overlong forms, surrogates and values beyond Unicode are invalid.
  if ((n == 2 && v < 0x80) || (n == 3 && v < 0x800) || (n == 4 && v < 0x10000) || v > 0x10FFFF ||
      (v >= 0xD800 && v <= 0xDFFF))
    return 0;
  *cp = v;
  return n;
}

bool XmlAllowed(char32_t c) {
  return c == 0x9 || c == 0xA || c == 0xD || (c >= 0x20 && c <= 0xD7FF) || (c >= 0xE000 && c <= 0xFFFD) ||
         (c >= 0x10000 && c <= 0x10FFFF);
}

}  // namespace

std::string XmlSafe(const std::string& in, int* replaced) {
  std::string out;
  out.reserve(in.size());
  for (size_t i = 0; i < in.size();) {
    char32_t cp = 0;
    const size_t n = DecodeUtf8(in, i, &cp);
    if (n == 0 || !XmlAllowed(cp)) {
      out += "\xEF\xBF\xBD";  // U+FFFD
      if (replaced) ++*replaced;
      i += n == 0 ? 1 : n;
      continue;
    }
    out.append(in, i, n);
    i += n;
  }
  return out;
}

XmlWriter::XmlWriter(const std::string& path) : path_(path), tmp_(path + ".tmp." + std::to_string(::getpid())) {
  w_ = xmlNewTextWriterFilename(tmp_.c_str(), 0);
  if (!w_) throw IoError(path_, "cannot create: " + std::string(std::strerror(errno)));
  xmlTextWriterSetIndent(w_, 1);
  xmlTextWriterSetIndentString(w_, BAD_CAST " ");
  Check(xmlTextWriterStartDocument(w_, "1.0", "UTF-8", nullptr), "start");
}

XmlWriter::~XmlWriter() {
  if (w_) xmlFreeTextWriter(w_);
  if (!committed_) std::remove(tmp_.c_str());
}

void XmlWriter::Check(int rc, const char* what) {
  if (rc < 0) throw IoError(path_, std::string("write failed (") + what + ")");
}

void XmlWriter::Start(const char* name) { Check(xmlTextWriterStartElement(w_, BAD_CAST name), name); }
void XmlWriter::End() { Check(xmlTextWriterEndElement(w_), "end element"); }
void XmlWriter::Attr(const char* name, const std::string& value) {
  Check(xmlTextWriterWriteAttribute(w_, BAD_CAST name, BAD_CAST XmlSafe(value, &replaced_).c_str()), name);
}
void XmlWriter::Text(const std::string& text) {
  Check(xmlTextWriterWriteString(w_, BAD_CAST XmlSafe(text, &replaced_).c_str()), "text");
}
void XmlWriter::Element(const char* name, const std::string& text) {
  Start(name);
  Text(text);
  End();
}

void XmlWriter::Commit() {
  Check(xmlTextWriterEndDocument(w_), "end document");
  const int rc = xmlTextWriterFlush(w_);
  xmlFreeTextWriter(w_);
  w_ = nullptr;
  if (rc < 0) throw IoError(path_, "write failed (flush)");
  const int fd = ::open(tmp_.c_str(), O_RDONLY);
  if (fd < 0 || ::fsync(fd) != 0) {
    if (fd >= 0) ::close(fd);
    throw IoError(path_, std::string("write failed: ") + std::strerror(errno));
  }
  ::close(fd);
  if (std::rename(tmp_.c_str(), path_.c_str()) != 0)
    throw IoError(path_, std::string("cannot rename temporary file: ") + std::strerror(errno));
  committed_ = true;
}

}  // namespace indoorkit::exporter
