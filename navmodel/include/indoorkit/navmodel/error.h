#pragma once
/// \brief IndoorKit's error types and contract checks.
///
/// Three channels (docs/design.md): broken contracts throw through IK_CHECK*, I/O and
/// environment failures throw subclasses of indoorkit::Error naming the file, and data-quality
/// findings go into a Report (report.h), never into exceptions.
#include <sstream>
#include <stdexcept>
#include <string>

namespace indoorkit {

/// Base of every error IndoorKit throws on purpose.
class Error : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// An error about one file; what() starts with its path.
class FileError : public Error {
 public:
  FileError(const std::string& path, const std::string& what) : Error(path + ": " + what), path_(path) {}
  const std::string& path() const { return path_; }

 private:
  std::string path_;
};

/// A file could not be opened, read, written or renamed.
class IoError : public FileError {
 public:
  using FileError::FileError;
};

/// A file was read but its content is not what its format requires. `position` is a
/// human-readable location ("line 12", "feature 3", "/building/storeys/0") or empty.
class ParseError : public FileError {
 public:
  ParseError(const std::string& path, const std::string& position, const std::string& what)
      : FileError(path, (position.empty() ? "" : position + ": ") + what) {}
};

/// The file is of a kind or version IndoorKit does not read.
class UnsupportedFormatError : public FileError {
 public:
  using FileError::FileError;
};

/// The input is readable but unusable for the request (no building near a point, ...).
class InputError : public Error {
 public:
  using Error::Error;
};

/// A broken contract: a bad option value, an index out of range. A bug of the caller.
class CheckError : public std::logic_error {
 public:
  explicit CheckError(const std::string& what) : std::logic_error(what), message_(what) {}
  CheckError(const std::string& what, const std::string& message)
      : std::logic_error(what), message_(message) {}
  /// The message without the source location, for users.
  const std::string& message() const { return message_; }

 private:
  std::string message_;
};

namespace internal {
[[noreturn]] void ThrowCheck(const char* file, int line, const std::string& message,
                             const std::string& user_message = "");
}  // namespace internal

}  // namespace indoorkit

#define IK_CHECK(cond)                                                              \
  do {                                                                              \
    if (!(cond)) ::indoorkit::internal::ThrowCheck(__FILE__, __LINE__, "check failed: " #cond); \
  } while (0)

#define IK_CHECK_MSG(cond, msg)                                                     \
  do {                                                                              \
    if (!(cond)) {                                                                  \
      std::ostringstream ik_check_os_;                                              \
      ik_check_os_ << msg;                                                          \
      ::indoorkit::internal::ThrowCheck(__FILE__, __LINE__,                         \
                                        "check failed: " #cond ": " + ik_check_os_.str(), \
                                        ik_check_os_.str());                        \
    }                                                                               \
  } while (0)

#define IK_CHECK_OP_(a, op, b)                                                      \
  do {                                                                              \
    if (!((a)op(b))) {                                                              \
      std::ostringstream ik_check_os_;                                              \
      ik_check_os_ << "check failed: " #a " " #op " " #b " (" << (a) << " vs " << (b) << ")"; \
      ::indoorkit::internal::ThrowCheck(__FILE__, __LINE__, ik_check_os_.str());    \
    }                                                                               \
  } while (0)
#define IK_CHECK_GT(a, b) IK_CHECK_OP_(a, >, b)
#define IK_CHECK_GE(a, b) IK_CHECK_OP_(a, >=, b)
#define IK_CHECK_LT(a, b) IK_CHECK_OP_(a, <, b)
#define IK_CHECK_LE(a, b) IK_CHECK_OP_(a, <=, b)
#define IK_CHECK_EQ(a, b) IK_CHECK_OP_(a, ==, b)
