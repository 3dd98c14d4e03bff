#include "core/version.h"

namespace paa {

std::string version_number() { return PAA_VERSION; }

std::string build_type() {
  const std::string type = PAA_BUILD_TYPE;
  return type.empty() ? "unspecified" : type;
}

std::string version_line() {
  return "paa " + version_number() + " (commit " + build_commit() + ", " + build_type() + " build)";
}

}  // namespace paa
