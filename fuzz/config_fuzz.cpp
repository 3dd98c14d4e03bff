// config_fuzz.cpp: libFuzzer target for parse_config. Any input must either parse or throw
// InputError; a parsed Config must survive to_toml -> parse_config unchanged.
#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>

#include "core/config.h"
#include "core/recording.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  paa::Config config;
  try {
    config = paa::parse_config(text, "fuzz.toml", ".");
  } catch (const paa::InputError&) {
    return 0;
  }
  if (config.drive.kind == paa::DriveKind::kTable) return 0;  // names a file: not re-read here
  // Round trip: what parse_config accepted, to_toml must write back exactly.
  const std::string written = paa::to_toml(config);
  const paa::Config back = paa::parse_config(written, "fuzz-roundtrip.toml", ".");
  if (paa::to_toml(back) != written) __builtin_trap();
  return 0;
}
