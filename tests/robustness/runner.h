// runner.h: runs the built `paa` binary on bad input in a sandbox folder and judges what it
// did: its exit code, its message, and what it wrote or left alone (the bad-input suite,
// tests/robustness/robustness_test.cpp, and results/robustness.md, robustness_report.cpp).
//
// A run happens with the sandbox as its working folder, stdout and stderr captured to files
// outside the sandbox, an optional file-size limit (RLIMIT_FSIZE with SIGXFSZ ignored: writes
// beyond it fail with EFBIG, as on a full disk), and a timeout after which it is killed
// (a hang). A snapshot of the sandbox before and after (every file's size, time and, below
// 1 MB, its content hash) shows what changed.
#pragma once

#include <sys/types.h>

#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include "core/timer.h"

namespace paa::robustness {

namespace fs = std::filesystem;

struct RunOptions {
  double timeout = 60.0;     // [s] killed after it: a hang
  long file_size_limit = 0;  // [bytes] RLIMIT_FSIZE of the run (and of gnuplot); 0 = none
};

struct RunResult {
  int exit_code = -1;      // when it exited
  int signal = 0;          // when a signal ended it (a crash, or our kill)
  bool timed_out = false;  // killed after the timeout
  std::string out, err;    // stdout, stderr
  double seconds = 0.0;
  std::string text() const { return err + out; }
};

// A started run (for kill -9 and concurrency cases).
struct Child {
  pid_t pid = -1;
  std::string out_file, err_file;
  double start = 0.0;
};

// The paa binary: $PAA_BINARY_DIR/paa, or the path given.
std::string paa_binary();

// Starts `paa args...` in `cwd`; the capture files live in `capture_dir`.
Child spawn_paa(const std::string& paa, const std::vector<std::string>& args, const fs::path& cwd,
                const fs::path& capture_dir, const RunOptions& options = {});
// Waits for it (killing it after options.timeout).
RunResult finish(Child& child, double timeout);
// kill -9, then reaps it.
RunResult kill9(Child& child);
// Start and finish.
RunResult run_paa(const std::string& paa, const std::vector<std::string>& args, const fs::path& cwd,
                  const fs::path& capture_dir, const RunOptions& options = {});

// Every file below `root`, relative path -> a fingerprint (size, modification time, content
// hash for files under 1 MB); folders as "<dir>/" -> "".
using Snapshot = std::map<std::string, std::string>;
Snapshot snapshot(const fs::path& root);
// The paths whose fingerprint differs (added, removed or changed).
std::vector<std::string> changed(const Snapshot& before, const Snapshot& after);

// Writes a file (parents created); throws std::runtime_error on failure.
void write_text(const fs::path& path, const std::string& text);
std::string read_text(const fs::path& path);

}  // namespace paa::robustness
