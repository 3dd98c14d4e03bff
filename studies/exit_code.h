// exit_code.h: the one exit-code rule of `paa`, which the jobs apply to their results (e.g.
// simulate_exit_code, paper_exit_code); the flags' checks and the command's exit code:
// app/cli_checks.h.
#pragma once

namespace paa {

// The one exit-code rule of `paa` (README "Exit codes", `paa --help`), for every command:
enum class ExitCode : int {
  kDone = 0,       // the command did what was asked
  kRefused = 1,    // bad input (a flag, a file, an output folder) or an error, named on stderr
  kRunFailed = 2,  // a simulation failed: its status is written (simulate, paper)
  kNegative = 3,   // done, but the answer is no: an impact bottomed out or hit its time limit
                   // (simulate), an infeasible problem or no feasible design (optimize)
};
constexpr int exit_code(ExitCode c) { return static_cast<int>(c); }
// The rule as `paa --help` and README state it.
extern const char* const kExitCodeRule;

}  // namespace paa
