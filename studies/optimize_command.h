// optimize_command.h: `paa optimize` (studies/optimize_command.cpp states what it does and
// writes) as a function, so that tests run it in-process.
//
// Contract: run_optimize() returns the process exit code: 0 done; 3 the problem is
// infeasible before optimising (a message on stderr names the limit and by how much, nothing
// is written); 4 no design kept every limit (report written, no design.toml). The output
// folder is locked before the work and written all at once at the end
// (studies/output_folder.h); a job estimated above 30 min needs force (work_estimate.h). Bad
// problem files throw InputError naming the file, the key and the rule.
#pragma once

#include <atomic>
#include <functional>
#include <optional>
#include <string>

#include "optim/design_problem.h"

namespace paa {

struct OptimizeArgs {
  std::string problem_path;  // empty: the built-in default problem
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
  // Hooks of in-process callers (the Python module). on_progress(stage, done, total) is called
  // on the calling thread after every evaluation of the fixed and adaptive stages and after
  // each run of the global-algorithm comparison; it must not throw (it runs inside NLopt).
  // cancel: when another thread sets it, the NLopt stages stop (OptimizerSettings::stop) and
  // run_optimize returns kOptimizeCancelled at its next stage, with nothing written.
  std::function<void(const std::string& stage, long done, long total)> on_progress;
  std::optional<DesignProblem> problem;  // a problem already read, used instead of problem_path
  const std::atomic<bool>* cancel = nullptr;
  // Robust design (issue 12): fresh samples of the uncertain parameters each design is checked
  // on (CVODE), and the most robust rounds (optim/robust_design.h optimize_robust).
  long samples = 200;
  int robust_rounds = 2;
  bool ideal = true;  // the ideal relay's promise against the controller as built
};

// run_optimize's exit code when OptimizeArgs::cancel was set (as a shell reports SIGINT).
constexpr int kOptimizeCancelled = 130;

int run_optimize(const OptimizeArgs& args);

}  // namespace paa
