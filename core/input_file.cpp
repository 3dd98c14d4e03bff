#include "core/input_file.h"

#include <fmt/format.h>

#include <filesystem>
#include <fstream>

#include "core/input_error.h"

namespace paa {

namespace fs = std::filesystem;

std::string read_input_file(const std::string& path, const InputFileKind& kind) {
  std::error_code ec;
  if (!fs::exists(path, ec)) throw InputError(path, fmt::format("{} does not exist", kind.what));
  if (!fs::is_regular_file(path, ec)) {
    throw InputError(path, fmt::format("{} is not a regular file", kind.what));
  }
  // The size first: a huge (or sparse) file is refused before a byte of it is read.
  if (const std::uintmax_t size = fs::file_size(path, ec); !ec && size > kind.max_bytes) {
    throw InputError(path, fmt::format("{} is {} bytes, larger than {} bytes{}", kind.what, size,
                                       kind.max_bytes, kind.size_hint));
  }
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path, fmt::format("cannot open {}", kind.what));
  std::string text;
  char buffer[1 << 16];
  while (in.read(buffer, sizeof buffer) || in.gcount() > 0) {
    text.append(buffer, static_cast<size_t>(in.gcount()));
    if (text.size() > kind.max_bytes) {
      throw InputError(path, fmt::format("{} larger than {} bytes", kind.what, kind.max_bytes));
    }
  }
  if (in.bad()) throw InputError(path, fmt::format("cannot read {}", kind.what));
  return text;
}

}  // namespace paa
