#pragma once
// Streaming XML output for the GML exporters: libxml2's xmlTextWriter straight into a
// temporary file next to the target, renamed over it by Commit() (never a partial file).
// Every text and attribute value is made XML-safe first: invalid UTF-8 and the control
// characters XML 1.0 forbids become U+FFFD and are counted, so the caller can report them.
#include <string>

struct _xmlTextWriter;

namespace indoorkit::exporter {

/// Returns `in` as valid UTF-8 containing only characters XML 1.0 allows; each byte sequence
/// replaced adds one to *replaced.
std::string XmlSafe(const std::string& in, int* replaced);

class XmlWriter {
 public:
  explicit XmlWriter(const std::string& path);
  ~XmlWriter();  // removes the temporary file unless committed
  XmlWriter(const XmlWriter&) = delete;
  XmlWriter& operator=(const XmlWriter&) = delete;

  void Start(const char* name);
  /// Closes the innermost `levels` elements.
  void End(int levels = 1);
  void Attr(const char* name, const std::string& value);
  void Text(const std::string& text);
  /// <name>text</name>
  void Element(const char* name, const std::string& text);
  /// Finishes the document, flushes, fsyncs and renames it into place.
  void Commit();

  int replaced_characters() const { return replaced_; }
  const std::string& path() const { return path_; }

 private:
  void Check(int rc, const char* what);
  std::string path_, tmp_;
  _xmlTextWriter* w_ = nullptr;
  bool committed_ = false;
  int replaced_ = 0;
};

}  // namespace indoorkit::exporter
