#include "indoorkit/navmodel/error.h"

namespace indoorkit::internal {

void ThrowCheck(const char* file, int line, const std::string& message,
                const std::string& user_message) {
  std::string f(file);
  auto slash = f.find_last_of('/');
  if (slash != std::string::npos) f = f.substr(slash + 1);
  throw CheckError(f + ":" + std::to_string(line) + ": " + message,
                   user_message.empty() ? message : user_message);
}

}  // namespace indoorkit::internal
