// nlopt_driver.h: the design optimiser of issue 3 on NLopt: a global stage, a local
// derivative-free polish with the limits as inequality constraints, and (fixed threshold) a
// careful 1-D scan of force_ref with the hardware of the best design.
//
// Contract:
// - optimize_design() searches the free variables of a DesignProblem (mapped to the unit cube:
//   linear, or logarithmic for a variable whose bounds span a factor >= 10) in one of two
//   controller modes: kFixed (one force_ref for every speed) or kAdaptive (force_ref is not an
//   outer variable: DesignEvaluator::best_force_ref() picks it per speed, and the result holds
//   the schedule force_ref(v)).
// - Global stage (GN_DIRECT_L by default, GN_ISRES or GN_CRS2_LM on request) on the penalised
//   objective  -objective + kPenaltyWeight * violation  (every failed simulation is infeasible,
//   never an exception). Local stage: LN_COBYLA maximising the objective subject to one
//   inequality per speed and limit (required margin - margin <= 0), from the best global
//   point (adaptive) or from each of the `starts` best distinct global points after a 1-D
//   force_ref scan of its hardware (fixed); fixed mode ends with a force_ref scan of the best.
// - Deterministic for a given seed (nlopt_srand(seed) before each stochastic stage; the
//   evaluator is deterministic whatever the thread count). NLopt's random generator is global:
//   do not run two optimize_design() calls at the same time.
// - The best design is kept by the rule: feasible beats infeasible, then the larger
//   objective, then the smaller violation. Progress is reported through a callback after
//   every evaluation (optim/ must not print).
#pragma once

#include <atomic>
#include <functional>
#include <string>
#include <vector>

#include "optim/design_problem.h"

namespace paa {

enum class ThresholdMode { kFixed, kAdaptive };
constexpr NameTable<ThresholdMode, 2> kThresholdModeNames{{{
    {ThresholdMode::kFixed, "fixed"},
    {ThresholdMode::kAdaptive, "adaptive"},
}}};
inline const char* threshold_mode_name(ThresholdMode mode) {
  return kThresholdModeNames.name(mode);
}

enum class GlobalAlgorithm { kIsres, kCrs2, kDirectL };
// NLopt's own names of the global algorithms (the --global values).
constexpr NameTable<GlobalAlgorithm, 3> kGlobalAlgorithmNames{{{
    {GlobalAlgorithm::kDirectL, "GN_DIRECT_L"},
    {GlobalAlgorithm::kIsres, "GN_ISRES"},
    {GlobalAlgorithm::kCrs2, "GN_CRS2_LM"},
}}};
inline const char* global_algorithm_name(GlobalAlgorithm algorithm) {
  return kGlobalAlgorithmNames.name(algorithm);
}

constexpr double kPenaltyWeight = 10.0;  // [-] per unit of normalised violation

// One design evaluation of a run as the evaluation log holds it (issue 12 item 6).
struct EvaluationRecord {
  long number = 0;      // 1-based over the run
  std::string stage;    // "global", "local", "scan", "single"
  DesignPoint point{};  // as recorded (adaptive: force_ref as given; nested fixed: the shared one)
  DesignEvaluation evaluation;
  // What simulating it counted (DesignEvaluator::counters() before and after).
  long simulations = 0, too_many_switches = 0, failures = 0;
  // It became the run's or its start's best when it was made: its every field is needed (the
  // result holds it). Otherwise the driver reads of it only objective, violation, feasible and
  // per speed what the local stage's constraints and SpeedEvaluation::violation() read (a log
  // may keep only those).
  bool best = false;
};

struct OptimizerSettings {
  GlobalAlgorithm global_algorithm = GlobalAlgorithm::kDirectL;
  long global_evaluations = 1500;  // [-] outer design evaluations of the global stage
  long local_evaluations = 300;    // [-] of the COBYLA polish
  // Fixed mode: true = nested (the outer stages search the hardware, each evaluation finds
  // the best shared force_ref by DesignEvaluator::best_shared_force_ref); false = force_ref
  // is an outer variable and a final 1-D scan of `scan_evaluations` follows COBYLA.
  // Measured on the default problem (seed 1, loaded machine): non-nested DIRECT-L 1500 +
  // COBYLA 300 + scan 120 reached min absorbed 0.825 with 17k simulations; nested with
  // 300 + 100 outer evaluations reached 0.655 with 250k. Hence the default.
  bool nested_fixed = false;
  long scan_evaluations = 120;  // [-] non-nested fixed mode: the final 1-D force_ref scan
  // Multistart (both modes): the local stage starts from this many distinct best points of the
  // global stage (fixed mode: each first gets a force_ref scan of its hardware); the best result
  // is kept, and each start's own best is in OptimizationResult::starts (the spread of optima).
  int starts = 4;
  unsigned long seed = 1;
  double local_initial_step = 0.05;  // [-] COBYLA's first step on the unit cube
  double local_xtol = 1e-5;          // [-] COBYLA's stop on the unit cube
  // Cancel (the Python module's KeyboardInterrupt): when another thread sets it, every later
  // evaluation request is answered with the best evaluation so far without simulating, and
  // the running NLopt stage is stopped (nlopt_force_stop); the result is then the best so far.
  // Null: never stopped. The flag must outlive optimize_design().
  const std::atomic<bool>* stop = nullptr;
  // Called after every simulated design evaluation, in order, on the optimiser's thread (issue
  // 12: the evaluation log); an evaluation taken from `replay` is not passed again.
  std::function<void(const EvaluationRecord&)> on_evaluation;
  // Resume (issue 12 item 6): asked before each evaluation is simulated, with the request (its
  // number, stage and design); true and `out` filled: the logged record is used instead of
  // simulating (its simulation counts are added to the evaluator's counters, so the run's
  // figures are those of an uninterrupted run). The driver takes it only when `out` has the
  // request's number and stage and the same free design variables bit for bit (the caller
  // checks this too) and, for a record without every field (best false), when it does not
  // become the run's or the start's best; otherwise it calls `replay_rejected` with the reason
  // and simulates (the run diverged from the log). Null: every evaluation is simulated.
  std::function<bool(const EvaluationRecord& request, const std::vector<int>& free_variables,
                     EvaluationRecord* out)>
      replay;
  std::function<void(const EvaluationRecord& request, const std::string& why)> replay_rejected;
};

struct ProgressInfo {
  ThresholdMode mode;
  std::string stage;    // "global", "local", "scan"
  long evaluation = 0;  // evaluations done in this run (all stages)
  long budget = 0;      // all stages
  double best_objective = 0.0;
  bool best_feasible = false;
};
using ProgressCallback = std::function<void(const ProgressInfo&)>;

struct HistoryEntry {
  long evaluation = 0;          // 1-based over the whole run
  std::string stage;            // "global", "local", "scan"
  double objective = 0.0;       // of this evaluation
  double violation = 0.0;       // of this evaluation
  double best_objective = 0.0;  // of the best design so far
  bool best_feasible = false;
};

// One start of the local stage: the global point it began from and the best design its own
// evaluations (fixed mode: its force_ref scan and polish; adaptive: its polish) reached.
struct StartResult {
  DesignPoint start{};
  DesignPoint point{};
  DesignEvaluation evaluation;  // of `point`
  long evaluations = 0;         // outer evaluations of this start
};

struct OptimizationResult {
  ThresholdMode mode = ThresholdMode::kFixed;
  DesignPoint point{};             // the best design (adaptive: force_ref unused)
  std::vector<double> force_refs;  // [N] per sampled speed (fixed: all the same)
  DesignEvaluation evaluation;     // of the best design
  std::vector<HistoryEntry> history;
  std::vector<StartResult> starts;  // the local stage's starts, in the order they ran
  long evaluations = 0;             // outer design evaluations
  long simulations = 0;             // simulate() calls of this run
  long too_many_switches = 0;       // runs of this run that hit max_valve_switches
  long failures = 0;                // runs of this run with status != kOk
  double wall_time = 0.0;           // [s]
  std::string global_algorithm;
  int global_code = 0, local_code = 0;  // nlopt_result of each stage
  unsigned long seed = 0;
};

// The most outer evaluations optimize_design() makes with these settings.
long evaluation_budget(const OptimizerSettings& settings, ThresholdMode mode);

OptimizationResult optimize_design(const DesignEvaluator& evaluator, ThresholdMode mode,
                                   const OptimizerSettings& settings,
                                   const ProgressCallback& progress = {});

// The unit-cube mapping of the free variables of a mode (force_ref excluded in kAdaptive).
class DesignSpace {
 public:
  // inner_force_ref: force_ref is searched inside each evaluation, not by the outer optimiser.
  DesignSpace(const DesignProblem& problem, bool inner_force_ref);
  int dimension() const { return static_cast<int>(free_.size()); }
  const std::vector<int>& free_variables() const { return free_; }
  bool log_scale(int variable) const;
  DesignPoint point(const double* unit) const;  // unit cube -> physical (fixed ones as given)
  void unit(const DesignPoint& point, double* unit) const;  // physical -> unit cube

 private:
  std::array<VariableBounds, kNumDesignVariables> bounds_;
  std::vector<int> free_;
};

}  // namespace paa
