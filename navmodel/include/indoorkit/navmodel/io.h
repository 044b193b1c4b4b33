#pragma once
/// \brief The native file `*.indoor.json` (docs/native-format.md) and atomic file writes.
///
/// \code
///   Building b = ReadBuilding("model.indoor.json");   // throws ParseError naming the file
///   WriteBuilding(b, "copy.indoor.json");              // temp file + rename, byte-stable
/// \endcode
#include <string>

#include "indoorkit/navmodel/model.h"

namespace indoorkit {

/// Current schema version written; files of the same major version are read.
constexpr const char* kNativeSchemaVersion = "1.0";

/// Serialises to the native JSON text (sorted keys, shortest round-trip numbers, 1-space
/// indent, trailing newline): the same building always gives the same bytes.
std::string BuildingToJson(const Building& building);
/// Parses native JSON text. `path` only names the source in errors. Unknown fields are kept
/// out and reported (code NATIVE_UNKNOWN_FIELD) if report is given.
class Report;
Building BuildingFromJson(const std::string& text, const std::string& path = "<memory>",
                          Report* report = nullptr);

Building ReadBuilding(const std::string& path, Report* report = nullptr);
void WriteBuilding(const Building& building, const std::string& path);

/// Reads a whole file; throws IoError.
std::string ReadFileToString(const std::string& path);
/// Writes `content` to `path` through a temporary file in the same directory, then renames
/// it over `path`: readers never see a partial file. Throws IoError.
void WriteFileAtomic(const std::string& path, const std::string& content);

/// Number formatting shared by the text writers: fixed `decimals`, no "-0", throws
/// CheckError on NaN or infinity.
std::string FormatFixed(double value, int decimals);
/// `in` as valid UTF-8 holding only characters XML 1.0 allows: each invalid byte sequence
/// or forbidden control character becomes U+FFFD, counted in *replaced if given.
std::string XmlSafeText(const std::string& in, int* replaced = nullptr);

}  // namespace indoorkit
