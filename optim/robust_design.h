// robust_design.h: design under uncertainty (issue 12 item 2): the worst case of a design over
// the box of its uncertain parameters, the working set of cases the optimiser keeps the
// limits at, and the check of a design by sampling with a confidence bound.
//
// Contract:
// - find_worst_cases() searches, at every sampled speed, the case of the smallest margin of
//   each limit (stroke, deceleration, pressure) and of the smallest absorbed fraction: every
//   corner of the box and its centre first (the margins are monotone in most parameters, so
//   the worst case is usually a corner), then from the worst of them a line search along each
//   parameter in turn (`line_points` interior points; a point below both box ends is refined
//   by golden section), which finds an interior worst case where a margin is non-monotone in
//   a parameter (one pass, coordinate-wise: a local search, not a proof). Deterministic.
// - choose_working_set(): per limit and for the objective the worst case over all speeds,
//   then the centre (distinct cases only; the worst first, so that the evaluator's envelope
//   stops early at an infeasible design).
// - sample_design(): N cases drawn from the distributions (seeded std::mt19937_64; normal
//   ones truncated by rejection), the design run at every speed for each; a case breaks a
//   limit when any speed breaks it (bottoming out breaks the stroke limit; a failed run is
//   counted apart and breaks "any"). The probability of breaking each limit is given with its
//   one-sided 95 % Clopper-Pearson upper bound (exact binomial).
// - Every function runs the speeds x cases on `threads` threads, and on MPI its share on each
//   rank (DesignEvaluator::distributed_loop: every rank gets every result bit for bit); results
//   depend on neither.
#pragma once

#include <array>
#include <string>
#include <vector>

#include "optim/design_problem.h"

namespace paa {

enum WorstKind : int {
  kWorstStroke = 0,
  kWorstDeceleration = 1,
  kWorstPressure = 2,
  kWorstAbsorbed = 3,
};
constexpr int kNumWorstKinds = 4;
const char* worst_kind_name(int kind);  // "stroke", "deceleration", "pressure", "absorbed"

// The value a worst case minimises: the margin of the limit, or the absorbed fraction (0 where
// undefined).
double worst_value(const SpeedEvaluation& e, int kind);

struct WorstCase {
  UncertainCase c;
  SpeedEvaluation e;      // the run of that case
  double value = 0.0;     // worst_value(e, kind)
  bool interior = false;  // found by the line search (not a corner or the centre)
};

struct SpeedWorstCases {
  double speed = 0.0;      // [m/s]
  double force_ref = 0.0;  // [N]
  std::array<WorstCase, kNumWorstKinds> worst;
};

struct WorstCaseSearch {
  std::vector<SpeedWorstCases> speeds;
  long runs = 0;  // simulations
  int corners = 0;
};

// `force_refs`: the threshold per sampled speed. The evaluator's integrator and required
// margin apply (its working cases do not: each case is run alone).
WorstCaseSearch find_worst_cases(const DesignEvaluator& evaluator, const DesignPoint& point,
                                 const std::vector<double>& force_refs, int threads,
                                 int line_points = 6);

// The design's limits hold at every speed's worst case (margins >= the required margin).
bool worst_cases_hold(const WorstCaseSearch& search, double required_margin);

// The centre of the box and the distinct worst cases (per kind, the worst over the speeds),
// plus `keep` (cases already in a working set, first).
std::vector<UncertainCase> choose_working_set(const DesignProblem& problem,
                                              const std::vector<const WorstCaseSearch*>& searches,
                                              const std::vector<UncertainCase>& keep = {});

// The centre of the box (the nominal case when no parameter is uncertain: empty values).
UncertainCase centre_case(const DesignProblem& problem);

// The whole case re-simulated: each worst case of `search` run again with `evaluator`
// (CVODE to check a fast-path search).
WorstCaseSearch rerun_worst_cases(const DesignEvaluator& evaluator, const DesignPoint& point,
                                  const WorstCaseSearch& search, int threads);

// Clopper-Pearson one-sided upper confidence bound of a binomial probability: the p at which
// P(X <= failures | trials, p) = 1 - confidence (1 for failures = trials).
double clopper_pearson_upper(long failures, long trials, double confidence = 0.95);

struct SampleCheck {
  long samples = 0;
  unsigned long seed = 0;
  // Cases (of `samples`) that broke stroke (or bottomed out), deceleration, pressure, switch
  // limit, any of them (or failed), and that failed to run.
  std::array<long, 4> breaks = {0, 0, 0, 0};
  long any = 0;
  long failed = 0;
  std::array<double, 4> upper = {0, 0, 0, 0};  // Clopper-Pearson 95 % upper bounds
  double any_upper = 0.0;
  double min_absorbed = 0.0;   // [-] smallest over samples and speeds
  double mean_absorbed = 0.0;  // [-] mean over samples and speeds
  long runs = 0;
};

// A limit counts as broken below the evaluator's required_margin() (0 on CVODE).
SampleCheck sample_design(const DesignEvaluator& evaluator, const DesignPoint& point,
                          const std::vector<double>& force_refs, long samples, unsigned long seed,
                          int threads);

}  // namespace paa

#include <functional>

#include "optim/nlopt_driver.h"

namespace paa {

// The robust optimisation of both threshold modes (issue 12 item 2), as rounds:
//   round 0 (only with uncertain parameters): the nominal problem (centre of the box), the
//     fixed mode; the worst cases of its optimum start the working set (choose_working_set);
//   round k >= 1: both modes on the working set (the evaluator's envelope); the worst-case
//     search at their optima (fast path); where a limit breaks there (below the safety
//     margin), those worst cases join the set and the next round runs, up to max_rounds.
// `optimize` runs one mode on one evaluator (the caller's progress and logging around
// optimize_design). Without uncertainty: one round, the nominal problem. The robust rounds
// evaluators scan `robust_scan_points` per half in the adaptive inner search.
struct RobustOptimization {
  DesignProblem problem;  // with the final working set (problem.cases)
  bool robust = false;
  OptimizationResult nominal_fixed;                  // round 0 (robust only)
  WorstCaseSearch nominal_worst;                     // its worst cases (fast path)
  OptimizationResult fixed, adaptive;                // the last round
  WorstCaseSearch fixed_worst, adaptive_worst;       // at the last round's optima (fast)
  bool fixed_holds = false, adaptive_holds = false;  // worst_cases_hold() there
  std::vector<int> cases_per_round;                  // working-set size of each round >= 1
  long simulations = 0;                              // every run of every round and search
};

// The problem whose controller reads the adaptive design's schedule at the measured impact
// speed ([controller.force_ref_schedule], core/relay_controller.h scheduled_force_ref): the
// adaptive design as built, where an uncertain controller.speed_error acts.
DesignProblem with_schedule(const DesignProblem& problem, const OptimizationResult& adaptive);

using ModeOptimizer =
    std::function<OptimizationResult(const std::string& label, const DesignEvaluator& evaluator,
                                     ThresholdMode mode, const OptimizerSettings& settings)>;

RobustOptimization optimize_robust(const DesignProblem& problem,
                                   const OptimizerSettings& fixed_settings,
                                   const OptimizerSettings& adaptive_settings, unsigned threads,
                                   const ModeOptimizer& optimize, int max_rounds = 2,
                                   int robust_scan_points = 12);

}  // namespace paa

namespace paa {

// The check of a returned design on the CVODE path (rtol 1e-9, no safety margin): its
// fast-path worst cases re-simulated, and `samples` fresh cases (seed printed by the caller).
struct DesignCheck {
  WorstCaseSearch cvode_worst;
  SampleCheck samples;
  bool worst_holds = false;  // worst_cases_hold(cvode_worst, 0)
};
DesignCheck check_design(const DesignProblem& problem, const DesignPoint& point,
                         const std::vector<double>& force_refs, const WorstCaseSearch& fast_worst,
                         long samples, unsigned long seed, int threads);

// What the ideal relay promises against what the controller as built keeps (issue 12 item 1):
// the problem's designs re-simulated with an ideal relay (T_s = 0, no dead time, no dwell; the
// adaptive one with its schedule), and the optimum of the nominal ideal problem (both modes)
// re-simulated with the problem's controller, at the centre case and over the working set
// (the ideal adaptive optimum with a third of the adaptive budget).
struct IdealComparison {
  bool done = false;  // false: the problem's controller is already the ideal relay
  DesignEvaluation fixed_ideal, adaptive_ideal;    // the problem's designs, ideal relay
  OptimizationResult ideal_fixed, ideal_adaptive;  // optima of the nominal ideal problem
  // Those optima with the problem's controller: nominal (centre) and over the working set.
  DesignEvaluation ideal_fixed_real, ideal_adaptive_real;
  DesignEvaluation ideal_fixed_real_cases, ideal_adaptive_real_cases;
  long simulations = 0;
};
// The problem with an ideal relay (sample_period, delay and min_dwell 0).
DesignProblem ideal_relay_problem(const DesignProblem& problem);
IdealComparison compare_ideal_relay(const DesignProblem& problem, const OptimizationResult& fixed,
                                    const OptimizationResult& adaptive,
                                    const OptimizerSettings& fixed_settings,
                                    const OptimizerSettings& adaptive_settings, unsigned threads,
                                    const ModeOptimizer& optimize);

}  // namespace paa
