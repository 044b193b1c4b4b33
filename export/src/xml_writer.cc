#include "xml_writer.h"

#include <fcntl.h>
#include <libxml/xmlwriter.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>

#include "indoorkit/navmodel/error.h"
#include "indoorkit/navmodel/io.h"

namespace indoorkit::exporter {

std::string XmlSafe(const std::string& in, int* replaced) { return XmlSafeText(in, replaced); }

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
void XmlWriter::End(int levels) {
  for (int i = 0; i < levels; ++i) Check(xmlTextWriterEndElement(w_), "end element");
}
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
