// input_file.h: the one reader of a user's input file (config, recording, study and problem
// files). Everything is checked before a byte is read: the file exists, is a regular file and
// is not larger than its limit (a huge or sparse file is refused, naming its size), so a job
// never starts on a file it cannot hold.
#pragma once

#include <cstdint>
#include <string>

namespace paa {

struct InputFileKind {
  const char* what;          // "the configuration file", "the study file", ...
  std::uintmax_t max_bytes;  // larger files are refused
  const char* size_hint;     // appended to the size message ("" for none)
};

// The kinds of the suite. Assumed limits: a config or recording may be large (a long recording
// at a high rate: 1 GiB); a study or problem file is a few kB of TOML (16 MiB).
constexpr InputFileKind kConfigFile{"the configuration file", 1ull << 30, ""};
constexpr InputFileKind kRecordingFile{"the recording file", 1ull << 30, ""};
constexpr InputFileKind kStudyFile{"the study file", 16u << 20,
                                   " (a study is a few kB of TOML; list values as a grid range)"};
constexpr InputFileKind kProblemFile{"the problem file", 16u << 20, ""};

// The whole file. Throws InputError "<path>: <what> does not exist" (is not a regular file,
// is N bytes, larger than M bytes, cannot be read).
std::string read_input_file(const std::string& path, const InputFileKind& kind);

}  // namespace paa
