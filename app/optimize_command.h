// optimize_command.h: `paa optimize [PROBLEM.toml] [--out DIR] [--seed N] [--evaluations N]`:
// the flags to the job's spec (studies/optimize.h states the steps), the run, the files
// (app/optimize_report.h) and the exit code, as a function so that tests run it
// in-process.
//
// Contract: optimize_command() returns the process exit code (studies/exit_code.h ExitCode):
// 0 done; 3 the problem is infeasible before optimising (a message on stderr names the limit
// and by how much, nothing is written) or no design kept every limit (report written, no
// design.toml). The output folder is locked before the work and written all at once at the end
// (app/output_folder.h) except the evaluation log (app/evaluation_log.h:
// evaluations.partial.csv, appended to as the run goes, evaluations.csv after the commit). A
// rerun on a folder that holds the log of an interrupted run of the same problem resumes from
// it (the same result bit for bit, the logged evaluations not simulated again); the log of
// another problem is refused (InputError) unless restart. A job estimated
// above 30 min needs force (work_estimate.h). Bad problem files throw InputError naming the
// file, the key and the rule.
#pragma once

#include <string>
#include <vector>

#include "studies/optimize.h"

namespace paa {

struct OptimizeArgs {
  std::string problem_path;       // empty: the built-in default problem
  std::vector<std::string> sets;  // --set table.key=value (core/overrides.h)
  std::string out_dir = "out/optimize";
  unsigned long seed = 1;              // of the stochastic stages (printed)
  long evaluations = 3000;             // fixed mode's global stage (COBYLA: N/5 per start)
  long adaptive_evaluations = 300;     // adaptive mode's global stage (COBYLA: N/3)
  std::string global = "GN_DIRECT_L";  // NLopt global algorithm
  unsigned threads = 0;                // 0: all cores
  bool plots = true;
  bool bound = true;           // the Ipopt bound
  bool compare_global = true;  // the measured comparison of the global algorithms
  int bound_intervals = 100;   // collocation intervals of the bound
  std::string write_problem;   // write the problem as TOML here and stop
  bool force = false;          // start a job estimated above 30 min (work_estimate.h)
  long samples = 200;          // robust design: CVODE samples of each design
  int robust_rounds = 2;       // robust design: most rounds
  bool ideal = true;           // the ideal relay's promise against the controller as built
  bool restart = false;        // discard an interrupted run's evaluation log (no resume)
};

// The job's spec of the flags (the problem file read, the flags applied).
OptimizeSpec optimize_spec(const OptimizeArgs& args);

int optimize_command(const OptimizeArgs& args);  // register_optimize: app/commands.h

}  // namespace paa
