// process.h: starting an external program (gnuplot) without a shell.
//
// Contract: run_process() starts argv[0] (looked up on PATH) with the argument vector as given,
// by posix_spawn: no shell ever sees the arguments, so no file or folder name can act as a
// command, whatever it holds (quotes, $(), backquotes, ; & |, spaces, newlines). The child's
// working folder is set in the child (the parent's stays as it was), its stdin is /dev/null and
// its stdout and stderr are captured together. Thread-safe (the pipe is close-on-exec, so a
// program started by another thread at the same time does not inherit it).
#pragma once

#include <string>
#include <vector>

namespace paa {

struct ProcessResult {
  bool started = false;  // false: the program could not be started (`error` says why)
  int exit_code = -1;    // the exit status when the program exited normally
  int signal = 0;        // the signal that ended it, 0 when it exited normally
  std::string output;    // stdout and stderr, merged, at most `max_output` bytes kept
  std::string error;     // why it could not be started, e.g. "gnuplot: No such file or directory"
  bool ok() const { return started && signal == 0 && exit_code == 0; }
};

// Runs argv (argv[0] searched on PATH) in `working_dir` (empty: the current folder) and waits
// for it. Never throws for a program that cannot start: started = false.
ProcessResult run_process(const std::vector<std::string>& argv, const std::string& working_dir = "",
                          size_t max_output = 1 << 20);

}  // namespace paa
