#include "core/version.h"

#include <fstream>

#include "core/text.h"

namespace paa {

std::string version_number() { return PAA_VERSION; }

std::string build_type() {
  const std::string type = PAA_BUILD_TYPE;
  return type.empty() ? "unspecified" : type;
}

std::string version_line() {
  return "paa " + version_number() + " (commit " + build_commit() + ", " + build_type() + " build)";
}

const std::string& program_hash() {
  static const std::string hash = [] {
    std::ifstream in("/proc/self/exe", std::ios::binary);
    if (!in) return std::string("unknown");
    Fnv64 f;
    char buf[1 << 16];
    while (in.read(buf, sizeof buf) || in.gcount() > 0)
      f.add(buf, static_cast<size_t>(in.gcount()));
    return f.hex();
  }();
  return hash;
}

}  // namespace paa
