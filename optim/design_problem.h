// design_problem.h: the design problem of issue 3 (a device that stops a body over a range of
// impact speeds within limits) and the evaluation of one design on the kernel's fast path.
//
// Contract:
// - A DesignProblem is plain data: the device tables (a Config: gas, ambient, friction, the
//   values of fixed variables), the impacts (body mass, sampled speeds), the limits every
//   sampled impact must keep, the six design variables (free within bounds, or fixed) and the
//   objective. parse_design_problem() reads it from TOML ([problem] and [design] beside the
//   device tables of core/config.h) with the same strictness as a device config: unknown key,
//   wrong type, bad bounds -> InputError (a InputError) naming the file, the
//   [table] key and the rule.
// - DesignEvaluator runs simulate() (IntegratorKind::kFast unless told otherwise) for every
//   sampled speed, on a small pool of worker threads (each simulate() call owns its state, so
//   the only shared data is the const problem), and on MPI (core/distributed.h) on every rank:
//   every rank runs the same evaluations (the optimiser's chain of requests is the same on
//   every rank given the same results), each computes its share of the speeds and one
//   collective gives every rank every speed's result bit for bit (distributed_loop). A failed
//   simulation (status != kOk, including
//   kTooManySwitches when the relay chatters past the problem's switch_cap()) is an infeasible
//   impact: its margins are set to -1, never NaN, and it is counted. The valve switches per
//   impact are a limit (max_valve_switches) with a margin like the others.
// - Margins are normalised: margin = (limit - value) / limit, >= 0 when the limit is kept.
//   A design is feasible when every sampled impact ran, did not bottom out, and kept every
//   margin >= required_margin() (the problem's safety_margin on the fast path, 0 on CVODE).
// - Adaptive threshold mode: the hardware is shared, force_ref is chosen per speed by
//   best_force_ref() (an inner 1-D search, see there).
#pragma once

#include <array>
#include <atomic>
#include <functional>
#include <memory>
#include <string>
#include <string_view>
#include <thread>
#include <utility>
#include <vector>

#include "core/config.h"
#include "core/distributed.h"
#include "core/names.h"
#include "core/parallel.h"
#include "core/simulate.h"
#include "optim/uncertainty.h"

namespace paa {

// The six design variables, in this order everywhere (TOML keys of [design]).
enum DesignVariable : int {
  kVarVolumeC0 = 0,         // [m^3] volume_C0
  kVarVolumeD0 = 1,         // [m^3] volume_D0
  kVarInitialPressure = 2,  // [Pa] initial_pressure (absolute, both chambers)
  kVarValveArea = 3,        // [m^2] valve_area
  kVarForceRef = 4,         // [N] force_ref
  kVarHysteresis = 5,       // [N] hysteresis
};
constexpr int kNumDesignVariables = 6;

// Each design variable is a registry key (core/parameters.h): the value it sets on the device
// tables, its unit, the physical range its bounds must keep and its value when [design] leaves
// it out are the registry entry's. Adding one is naming its key here (and in the enum above).
struct DesignVariableSpec {
  const char* name;  // the [design] key (the key's name, but initial_pressure for both chambers)
  const char* key;   // the registry key
};
inline constexpr std::array<DesignVariableSpec, kNumDesignVariables> kDesignVariables{{
    {"volume_C0", "device.volume_C0"},
    {"volume_D0", "device.volume_D0"},
    {"initial_pressure", "initial.pressure"},
    {"valve_area", "device.valve_area"},
    {"force_ref", "controller.force_ref"},
    {"hysteresis", "controller.hysteresis"},
}};
// The [design] keys, the one table the reader parses and the reports print.
inline constexpr NameTable<DesignVariable, kNumDesignVariables> kDesignVariableNames = [] {
  std::array<NameEntry<DesignVariable>, kNumDesignVariables> entries{};
  for (int i = 0; i < kNumDesignVariables; ++i)
    entries[static_cast<size_t>(i)] = {static_cast<DesignVariable>(i),
                                       kDesignVariables[static_cast<size_t>(i)].name};
  return NameTable<DesignVariable, kNumDesignVariables>(entries);
}();
const char* design_variable_name(int index);  // the [design] key
const char* design_variable_unit(int index);  // the registry's unit: "m^3", "Pa", ...
// The config key of the parameter registry (core/parameters.h) a variable sets, whose physical
// range its bounds must keep: "device.volume_C0", "initial.pressure", ...
const char* design_variable_key(int index);

struct VariableBounds {
  double min = 0.0;  // [unit of the variable]
  double max = 0.0;  // [unit of the variable]; min == max: the variable is fixed
  bool free() const { return max > min; }
};

enum class Objective {
  kMinAbsorbed,   // the smallest absorbed fraction over the sampled speeds (robust; default)
  kMeanAbsorbed,  // the mean absorbed fraction over the sampled speeds
  kMaxSpeed,      // the largest sampled speed up to which every impact keeps every limit
};
constexpr NameTable<Objective, 3> kObjectiveNames{{{
    {Objective::kMinAbsorbed, "min_absorbed"},
    {Objective::kMeanAbsorbed, "mean_absorbed"},
    {Objective::kMaxSpeed, "max_speed"},
}}};
const char* objective_name(Objective objective);  // the [problem] objective value

using DesignPoint = std::array<double, kNumDesignVariables>;  // physical values, units above

struct DesignProblem {
  Config base;                 // device tables; [controller] sample_period and delay apply
  double mass = 3.0;           // [kg] body mass M
  std::vector<double> speeds;  // [m/s] impact speeds, strictly increasing, > 0
  double stroke_limit = 0.09;  // [m] the body must stop before this (<= device stroke)
  double deceleration_limit = 15.0 * 9.80665;  // [m/s^2] peak (F_gas + F_f) / M
  double pressure_limit = 3.0e6;               // [Pa] peak absolute chamber pressure
  std::array<VariableBounds, kNumDesignVariables> bounds;
  Objective objective = Objective::kMinAbsorbed;
  // A limit like the others: an impact whose valve switches more than this is infeasible
  // (margin_switches < 0, a violation with a slope). The simulation itself stops at
  // switch_cap() (kTooManySwitches: a failed run, counted). Assumption (default 1000): tens
  // of kHz over a 20-50 ms impact is no buildable valve.
  long max_valve_switches = 1000;  // [-] per impact
  // The simulation's cap: twice the limit plus 10, so that a design a little past the limit
  // still runs to the end and gives the optimiser a slope.
  long switch_cap() const { return 2 * max_valve_switches + 10; }
  double rtol = 1e-7;  // [-] fast-path relative tolerance
  // [-] margin the optimiser keeps on every limit on the fast path, so that the design still
  // keeps them on the CVODE reference (the two paths agree to ~1e-6 relative at rtol 1e-7).
  double safety_margin = 1e-4;
  // Robust design (issue 12): the uncertain parameters ([uncertainty] table, [problem] mass =
  // [min, max]); `mass` is then the centre of its range. `cases` is the working set the
  // evaluator takes the worst case (envelope) over at every speed; empty: the nominal case
  // only (optim/robust_design.h chooses it and checks the design beyond it).
  std::vector<UncertainParameter> uncertainty;
  std::vector<UncertainCase> cases;
  // [kg] the smallest and largest body mass over the uncertainty box.
  std::pair<double, double> mass_range() const;
  std::string source = "<built-in default>";
};

constexpr double kStandardGravity = 9.80665;  // [m/s^2]

// The built-in default problem of issue 3: the paper's bore and rod (default_config()),
// M = 3 kg, 1..5 m/s at 9 points, stroke limit 0.09 m, 15 g, 3 MPa; bounds p_init 0.15..1 MPa,
// valve area 0.5..40 mm^2, force_ref 20..1500 N, hysteresis 1..100 N; volume_C0 from
// 1.1 A1 s to 5 A1 s (s = device stroke: chamber C keeps at least 10 % of A1 s at the end
// stop, so it never empties) and volume_D0 from 2e-6 to 5e-5 m^3 (chamber D only grows).
DesignProblem default_design_problem();
// The problem of issues 3 and 9 before issue 12: the built-in one with the ideal relay
// (sample_period = delay = 0), one mass of 3 kg (no uncertainty) and 1..5 m/s at 9 points
// (the kernel studies of the relay's threshold use it: paa force-ref-scan).
DesignProblem ideal_relay_design_problem();

// TOML: [problem] and [design] tables beside the device tables of core/config.h ([test] is
// not allowed: the impacts come from [problem]). Throws InputError.
//   [problem] mass, stroke_limit, deceleration_limit [m/s^2], pressure_limit [Pa]  (required)
//             speeds = N (integer >= 1, with speed_min and speed_max) or a list of speeds
//             objective = "min_absorbed" | "mean_absorbed" | "max_speed" (optional)
//             max_valve_switches (optional integer >= 1), rtol (optional, in (0, 1e-3]),
//             safety_margin (optional, in [0, 0.1])
//   [design]  each of the six variables: a number (fixed) or [min, max] (free); an absent
//             variable is fixed at the device tables' value.
// `overrides` (core/overrides.h: --set table.key=value) replace values of the file before it
// is read, under the same rules.
DesignProblem parse_design_problem(std::string_view toml_text, const std::string& source,
                                   const std::string& base_dir = ".",
                                   const Overrides& overrides = {});
DesignProblem load_design_problem(const std::string& path, const Overrides& overrides = {});
// load_design_problem(path, overrides), or for an empty path `fallback()` (a built-in problem)
// with the overrides applied to its written form (design_problem_toml) under the same rules.
DesignProblem load_design_problem_or(const std::string& path, const Overrides& overrides,
                                     DesignProblem (*fallback)());
// The problem written back as TOML that parse_design_problem() accepts.
std::string design_problem_toml(const DesignProblem& problem);

// A limit that no design can meet, found before optimising (empty when none is known).
// Rule: the ideal rectangular force stops v_max within stroke_limit at a = v_max^2 /
// (2 stroke_limit) (MODEL.md 6); no absorber decelerates less. (Objective max_speed: v_min,
// the only speed that must be stopped.) Also: a pressure limit below
// the smallest initial pressure.
std::vector<std::string> infeasibility_reasons(const DesignProblem& problem);

// The scenario of one impact of a design (force_ref taken from the point).
Scenario design_scenario(const DesignProblem& problem, const DesignPoint& point, double speed);
// The design as a Config (impact drive at `speed`), loadable by `paa simulate` via to_toml.
Config design_config(const DesignProblem& problem, const DesignPoint& point, double speed);

// The middle of the bounds (free variables) / the fixed values.
DesignPoint initial_point(const DesignProblem& problem);

struct SpeedEvaluation {
  double speed = 0.0;      // [m/s]
  double force_ref = 0.0;  // [N] the threshold used at this speed
  Status status = Status::kOk;
  Outcome outcome = Outcome::kIntegratorFailure;  // what happened (core/figures.h)
  ImpactFigures figures;  // undefined figures (core/figures.h) leave their margins at -1
  long valve_switches = 0;
  double margin_stroke = -1.0;        // [-] (limit - stroke_used) / limit
  double margin_deceleration = -1.0;  // [-]
  double margin_pressure = -1.0;      // [-]
  // [-] (max_valve_switches - switches) / max_valve_switches; -1 for a failed run.
  double margin_switches = -1.0;
  bool feasible = false;
  // Sum of the constraint violations below the required margin (>= 0; a failed run adds 3,
  // bottoming adds 1 + the speed hitting the end stop / v0): 0 when feasible. Gives the
  // penalised objective a slope.
  double violation() const;
  double required_margin = 0.0;  // [-] the evaluator's required_margin()
  // Over the problem's working cases (one case: that run): the figures and margins above are
  // the envelope (largest stroke, deceleration, pressure and switch count, smallest absorbed
  // fraction and efficiency, smallest margins, the status of a failed case), the mean
  // absorbed fraction over the cases (0 for a failed or bottomed-out case), and the index of
  // the case of the smallest stroke, deceleration, pressure margin and absorbed fraction.
  double mean_absorbed = 0.0;
  int cases = 1;
  std::array<int, 4> worst_case = {0, 0, 0, 0};
};

struct DesignEvaluation {
  std::vector<SpeedEvaluation> speeds;
  double objective = 0.0;  // [-] or [m/s] for kMaxSpeed, larger is better
  double violation = 0.0;  // [-] sum over speeds (0 for kMaxSpeed: no constraint)
  bool feasible = false;
  double mean_absorbed = 0.0;  // [-] mean over speeds and working cases
};

// Counts of what the evaluator ran (thread-safe).
struct EvaluationCounters {
  std::atomic<long> simulations{0};
  std::atomic<long> too_many_switches{0};  // runs that hit max_valve_switches
  std::atomic<long> failures{0};           // every status != kOk (too many switches included)
  std::atomic<long> microseconds{0};       // CPU-side wall time inside simulate(), summed
};

class DesignEvaluator {
 public:
  // threads = 0: std::thread::hardware_concurrency().
  explicit DesignEvaluator(const DesignProblem& problem, unsigned threads = 0,
                           IntegratorKind integrator = IntegratorKind::kFast);
  ~DesignEvaluator();

  const DesignProblem& problem() const { return problem_; }
  const EvaluationCounters& counters() const { return counters_; }
  // Resume (optim/nlopt_driver.h OptimizerSettings::replay): the counts of an evaluation taken
  // from a log instead of simulated, added so that the figures are those of an uninterrupted
  // run (the time inside simulate() is not: it was not spent).
  void count_replayed(long simulations, long too_many_switches, long failures) const {
    counters_.simulations += simulations;
    counters_.too_many_switches += too_many_switches;
    counters_.failures += failures;
  }

  // One impact, its envelope over the problem's working cases (the trajectory: of the first
  // case).
  SpeedEvaluation evaluate_speed(const DesignPoint& point, double speed,
                                 Trajectory* trajectory = nullptr) const;
  // One impact of one case (null: nominal).
  SpeedEvaluation evaluate_case(const DesignPoint& point, double speed, const UncertainCase* c,
                                Trajectory* trajectory = nullptr) const;
  // Fixed threshold: the point's force_ref at every speed (speeds in parallel).
  DesignEvaluation evaluate_fixed(const DesignPoint& point) const;
  // Given thresholds, one per sampled speed.
  DesignEvaluation evaluate_schedule(const DesignPoint& point,
                                     const std::vector<double>& force_refs) const;
  // Adaptive threshold: best_force_ref() at every speed (speeds in parallel).
  DesignEvaluation evaluate_adaptive(const DesignPoint& point) const;

  // The inner 1-D search of the adaptive mode at one speed: the force_ref within its bounds
  // that maximises the absorbed fraction with every limit kept (or, when none keeps them, the
  // one of least violation). The absorbed fraction is a sawtooth in force_ref (jumps where the
  // number of switches changes), so: a scan of `scan_points` uniform over the bounds plus as
  // many over the window where the ideal force lies ([M v^2/(2 s_lim) - f_f - 3 dF,
  // M a_lim - f_f + dF] clipped to the bounds), then two rounds of 8 points around the best,
  // then a golden-section refinement inside the last bracket. Deterministic.
  SpeedEvaluation best_force_ref(const DesignPoint& point, double speed) const;

  // Fixed threshold, nested: the one force_ref shared by every speed that maximises the
  // objective (feasible first, then least violation), by the same 1-D search with the window
  // of the top speed. `best_point` (optional) receives x with that force_ref.
  DesignEvaluation best_shared_force_ref(const DesignPoint& point,
                                         DesignPoint* best_point = nullptr) const;
  // [lo, hi] of the physics window of the inner search at one speed, within the bounds.
  std::pair<double, double> force_window(const DesignPoint& point, double speed) const;

  // Objective and total violation from per-speed results (problem's objective).
  void aggregate(DesignEvaluation* evaluation) const;

  // Smallest normalised margin counted as feasible: problem.safety_margin on the fast path,
  // 0 on the CVODE path (the check of a returned design against the true limits).
  double required_margin() const { return required_margin_; }

  // The one distributed loop of the robust evaluation (core/distributed.h distributed_for):
  // body(i) for this process's share of [0, n) on `local_for`'s threads (null: the evaluator's
  // pool), every result on every process through encode/decode, and what the share's
  // simulations added to the counters summed over the processes (the counters are then those
  // of a run in one process). One process: local_for(n, body) only.
  void distributed_loop(long n, const LocalFor& local_for, const std::function<void(long)>& body,
                        const std::function<std::string(long)>& encode,
                        const std::function<void(long, std::string_view)>& decode) const;

  int scan_points = 24;   // [-] per half of the inner scan
  int golden_steps = 10;  // [-] golden-section iterations of the inner search

 private:
  // body(i) for every speed i, each into (*out)[i], by distributed_loop on the pool.
  void for_each_speed(std::vector<SpeedEvaluation>* out,
                      const std::function<void(long)>& body) const;

  DesignProblem problem_;
  IntegratorKind integrator_;
  double required_margin_ = 0.0;
  std::unique_ptr<WorkerPool> pool_;
  mutable EvaluationCounters counters_;
};

}  // namespace paa
