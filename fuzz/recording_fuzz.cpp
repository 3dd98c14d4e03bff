// recording_fuzz.cpp: libFuzzer target for parse_recording_csv. Any input must either parse or
// throw InputError; a parsed recording must satisfy the format's invariants.
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "core/recording.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  paa::Recording recording;
  try {
    paa::parse_recording_csv(text, "fuzz.csv", &recording);
  } catch (const paa::InputError&) {
    return 0;
  }
  // Invariants of a parsed recording (RECORDINGS.md).
  if (recording.t.size() < 2 || recording.z.size() != recording.t.size()) __builtin_trap();
  for (size_t i = 1; i < recording.t.size(); ++i) {
    if (!(recording.t[i] > recording.t[i - 1])) __builtin_trap();
  }
  for (const auto& [name, channel] : recording.channels) {
    if (channel.t.empty() || channel.t.size() != channel.value.size()) __builtin_trap();
    for (size_t i = 1; i < channel.t.size(); ++i) {
      if (!(channel.t[i] > channel.t[i - 1])) __builtin_trap();
    }
  }
  return 0;
}
