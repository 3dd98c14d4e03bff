// optimize.h: the design optimisation of issue 3 as a job (issue 10): read_optimize (a problem
// file or text to the spec), run_optimize (the spec to the result: no file, no stderr) and,
// in app/optimize_report.h, what is written of the result. The command line
// (`paa optimize`, app/optimize_command.h) and the Python module (app/python/jobs.cpp)
// both run it. The steps (studies/optimize.cpp):
//   1. Pre-check (optim/design_problem.h infeasibility_reasons): a deceleration limit below the
//      ideal rectangular force's v_max^2 / (2 stroke_limit) (MODEL.md 6) cannot be met by any
//      design: status kInfeasibleProblem with the reasons, nothing else computed.
//   2. Fixed threshold: NLopt global stage (GN_DIRECT_L by default) on the penalised objective,
//      LN_COBYLA polish with the limits as inequality constraints, 1-D force_ref scan
//      (optim/nlopt_driver.h). Fast path (DOPRI5, rtol of the problem).
//   3. Adaptive threshold: the same stages over the hardware only; force_ref(v) per speed by
//      the inner 1-D search; the schedule is reported. With uncertain parameters both modes
//      run in robust rounds (optim/robust_design.h optimize_robust).
//   4. The measured comparison of the global algorithms (fixed mode, same budgets).
//   5. The paper's device (default_config(): MODEL.md table, p_init 0.5 MPa, dF 10 N) on the
//      same impacts with its F_ref = 600 N, with the best fixed threshold and adaptively.
//   6. Both designs re-simulated on the CVODE path (rtol 1e-9) and checked against every limit
//      (no safety margin there); robust: their worst cases and fresh samples on CVODE; the
//      ideal relay's promise against the controller as built.
//   7. The Ipopt bound (optim/valve_optimal_control.h) at the top speed for both designs'
//      hardware and the paper's device: the least peak deceleration of any valve opening u(t)
//      in [0, 1]; the adaptive hardware's bound again at half the intervals (its error).
//   8. The force-stroke curves of both designs at every speed (fast path, 500 samples).
// Cancel (JobContext::cancel): the NLopt stages stop at their next evaluation and the result's
// status is kCancelled at the next stage (its figures are then incomplete and not to be
// written). Progress stages: "optimize <run label>" per optimisation run (the run labels of
// optim/robust_design.h) and "optimize: global algorithms compared".
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "core/trajectory_recorder.h"
#include "optim/design_problem.h"
#include "optim/nlopt_driver.h"
#include "optim/robust_design.h"
#include "optim/valve_optimal_control.h"
#include "studies/job_context.h"

namespace paa {

// The stage settings of `paa optimize` (and of every job that optimises as it does: tradeoffs):
// fixed mode `evaluations` global + N/5 COBYLA per start, adaptive `adaptive_evaluations` global
// + N/3 per start, kAdaptiveStarts starts; the seed and global algorithm of both.
constexpr int kAdaptiveStarts = 3;
struct StageSettings {
  OptimizerSettings fixed, adaptive;
};
StageSettings optimizer_stage_settings(GlobalAlgorithm global, unsigned long seed, long evaluations,
                                       long adaptive_evaluations);

struct OptimizeSpec {
  DesignProblem problem;
  unsigned long seed = 1;           // of the stochastic stages (printed by the caller)
  long evaluations = 3000;          // fixed mode's global stage (COBYLA: N/5 per start)
  long adaptive_evaluations = 300;  // adaptive mode's global stage (COBYLA: N/3)
  GlobalAlgorithm global = GlobalAlgorithm::kDirectL;
  bool bound = true;           // the Ipopt bound
  bool compare_global = true;  // the measured comparison of the global algorithms
  int bound_intervals = 100;   // collocation intervals of the bound
  // Robust design (issue 12): fresh samples of the uncertain parameters each design is checked
  // on (CVODE), and the most robust rounds (optim/robust_design.h optimize_robust).
  long samples = 200;
  int robust_rounds = 2;
  bool ideal = true;  // the ideal relay's promise against the controller as built
};

// The spec of a problem file (path empty: the built-in default problem) or of a TOML text
// named `source` in messages (relative file names inside it resolve in base_dir). Bad input
// throws InputError naming the file, the key and the rule (optim/design_problem.h).
// `overrides`: --set table.key=value (core/overrides.h), applied to the file (or the built-in
// problem) before it is read.
OptimizeSpec read_optimize(const std::string& path, const Overrides& overrides = {});
OptimizeSpec read_optimize_text(std::string_view toml_text, const std::string& source,
                                const std::string& base_dir = ".");

enum class OptimizeStatus {
  kDone,               // a design kept every limit (fixed or adaptive)
  kNoFeasibleDesign,   // computed, but no design kept every limit
  kInfeasibleProblem,  // no design can (reasons); nothing computed
  kCancelled,          // JobContext::cancel was set; the figures are incomplete
};
const char* optimize_status_name(OptimizeStatus status);  // "ok", "no_feasible_design", ...

// One run of the measured comparison of the global stage.
struct GlobalComparisonRun {
  std::string global_algorithm;
  unsigned long seed = 0;
  double objective = 0;
  bool feasible = false;
  double best_after_global = 0;  // the best of the global stage alone (before COBYLA)
  bool best_after_global_feasible = false;
  long evaluations = 0, simulations = 0, too_many_switches = 0;
  double wall_time = 0;  // [s]
};

// The Ipopt bound on one hardware at the top speed, beside the relay on the same impact.
struct BoundRun {
  std::string hardware;  // "fixed design", "adaptive design", "paper device"
  double force_ref = 0;  // [N] of the relay
  ValveBoundResult bound;
  SpeedEvaluation relay;  // the relay as built, centre case
  double wall_time = 0;   // [s] of the bound
};

// Resume (issue 12 item 6): what the run took from the evaluation log of an interrupted run
// (filled by the front-end that keeps the log, app/evaluation_log.h; run_optimize leaves it).
struct OptimizeResume {
  bool resumed = false;
  std::string log;             // the log's path
  long logged = 0;             // evaluations it held
  long replayed = 0;           // of those, taken instead of simulated
  long simulations_saved = 0;  // their simulations
  bool diverged = false;       // the run left the log before its end (the rest simulated)
};

struct OptimizeResult {
  OptimizeSpec spec;  // the problem as given (result.robust.problem: with the working set)
  OptimizeStatus status = OptimizeStatus::kDone;
  std::vector<std::string> reasons;  // kInfeasibleProblem: why no design can do it
  unsigned threads = 0;              // worker threads used (0 resolved to the cores)
  OptimizerSettings fixed_settings, adaptive_settings;
  RobustOptimization robust;  // the optimisation: problem, fixed and adaptive results
  std::vector<GlobalComparisonRun> comparison;
  // The paper's device: its design, with its own threshold, the best fixed threshold for it
  // (paper_best) and adaptively.
  DesignPoint paper_point{}, paper_best_point{};
  DesignEvaluation paper_own, paper_fixed, paper_adaptive;
  DesignEvaluation fixed_cvode, adaptive_cvode;  // CVODE check of both designs
  DesignCheck fixed_check, adaptive_check;       // robust only
  DesignEvaluation adaptive_nominal;             // the adaptive schedule at the centre case
  IdealComparison ideal;
  std::vector<BoundRun> bounds;  // spec.bound only: fixed, adaptive, paper device
  int half_intervals = 0;        // the error estimate: adaptive hardware, half the intervals
  ValveBoundResult half_bound;
  // Force-stroke curves per speed (index as problem.speeds), timeseries columns.
  std::vector<Trajectory> fixed_curves, adaptive_curves;
  long simulations = 0;    // every counted simulation of every stage
  long capped = 0;         // of those, runs that hit the switch cap
  long fast_runs = 0;      // fast-path runs of the evaluators outside the optimisation
  double mean_sim_us = 0;  // [us] mean wall time inside simulate() of a fast-path impact
  double wall_time = 0;    // [s] of the run
  OptimizeResume resume;

  const DesignProblem& problem() const { return robust.problem; }
  bool any_feasible() const {
    return robust.fixed.evaluation.feasible || robust.adaptive.evaluation.feasible;
  }
};

OptimizeResult run_optimize(const OptimizeSpec& spec, const JobContext& context);

// The resume key of the evaluation log (issue 12 item 6): the Fnv64 of the log format, the
// program (core/version.h program_hash: another build is another key), the problem as TOML
// (design_problem_toml: the problem file with its --set overrides) and every spec setting that
// decides which evaluations run (seed, budgets, global algorithm, comparison, robust rounds,
// samples, ideal relay, bound); not the threads (results do not depend on them) nor the
// problem file's name.
std::string optimize_log_key(const OptimizeSpec& spec);

// The work of one optimisation of `problem` (both modes, the robust rounds when it has an
// [uncertainty], the comparison of the global algorithms when asked): the simulations it is
// expected to run and one timed run at the middle of the bounds (work_estimate.h).
struct OptimizeWork {
  double simulations = 0.0;
  double seconds_per_run = 0.0;  // [s]
};
OptimizeWork optimize_work(const DesignProblem& problem, const OptimizerSettings& fixed,
                           const OptimizerSettings& adaptive, bool compare_global);

// The size before work (studies/work_estimate.h check_work): the stages' evaluations x speeds x
// one timed run at the middle of the bounds; throws std::invalid_argument naming `command`
// when the estimate is above 30 min on `threads` (0: every core) and !force.
void check_optimize_work(const OptimizeSpec& spec, unsigned threads, bool force,
                         const std::string& command);

}  // namespace paa
