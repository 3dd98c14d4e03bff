#include "core/check.h"

#include <fmt/format.h>

namespace paa {

void fail_check(const char* file, int line, const char* condition, const std::string& message) {
  throw ProgrammerError(fmt::format("{}:{}: check failed: {}: {}", file, line, condition, message));
}

}  // namespace paa
