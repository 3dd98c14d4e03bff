// thresholds.h: the thresholds study as a job (issue 10): read_thresholds (study file to
// spec), run_thresholds (spec to result: no file, no stderr) and, in
// app/thresholds_report.h, what is written of it. `paa thresholds STUDY.toml [--out DIR]
// [--threads N]` (app/thresholds_command.cpp) runs it.
// The lookup table a controller holds: for each body mass M and impact speed v0 of a grid, the
// relay threshold force_ref (and the hysteresis dF, from a list) that gives the lowest peak
// deceleration while stopping the body within the stroke limit: feasible = simulation ok, not
// bottomed out, stroke_used <= stroke_limit.
//
// Search (per cell and hysteresis): the peak deceleration is a non-smooth, sawtooth-like
// function of force_ref (each extra valve switch adds a tooth), so a local optimiser alone
// would stop on any tooth. We scan force_ref densely on [min, max] (`points` values), take the
// best feasible one, then refine it by golden-section search on the bracket of its two scan
// neighbours (infeasible = +inf), keeping the best point ever evaluated: the result is never
// worse than the scan, and is a local minimum within refine_tolerance of the tooth it is on.
//
// Study file: config tables (base device; [test] must be an impact), then
//   [thresholds]
//   masses = [1, 2, 3]            # [kg]
//   speeds = [1, 2, 3]            # [m/s]
//   stroke_limit = 0.095          # [m] default: the device stroke
//   hysteresis = [5.0, 10.0]      # [N] candidates, default: [controller] hysteresis
//   force_ref = { min = 0, max = 2500, points = 126 }   # [N] the scan
//   refine_tolerance = 0.5        # [N] golden-section bracket width at the end, >= 1e-6 N
//                                 #   (at most kMaxRefineSteps steps whatever it is)
//   rtol = 1e-8
// Masses, speeds, hysteresis and force_ref values are checked against the parameter registry
// (core/parameters.h); a table estimated to run longer than 30 min needs --force
// (work_estimate.h); progress per cell (stage "paa thresholds", reported from the worker
// threads). Output: app/thresholds_report.h.
#pragma once

#include <string>
#include <vector>

#include "core/config.h"
#include "studies/job_context.h"
#include "studies/study_file.h"

namespace paa {

// Golden-section steps allowed per cell and hysteresis (a cap that the tolerance cannot defeat).
constexpr int kMaxRefineSteps = 100;

struct ThresholdSearch {
  double stroke_limit = 0.095;             // [m]
  std::vector<double> hysteresis;          // [N] candidates
  double force_min = 0, force_max = 2500;  // [N] scan range
  int force_points = 126;
  double refine_tolerance = 0.5;  // [N]
  double rtol = 1e-8;
};

struct ThresholdCell {
  double mass = 0, speed = 0;            // [kg], [m/s]
  bool feasible = false;                 // a feasible force_ref was found
  double force_ref = 0, hysteresis = 0;  // [N]
  double peak_deceleration = 0;          // [m/s^2]
  double stroke_used = 0;                // [m]
  double peak_force = 0;                 // [N]
  double absorbed_fraction = 0;          // [-]
  double rebound_speed = 0;              // [m/s]
  long valve_switches = 0;
  long simulations = 0;               // runs spent on this cell
  double scan_best_force = 0;         // [N] best of the scan before refinement
  double scan_best_deceleration = 0;  // [m/s^2]
};

// One cell: the base config with mass and speed set (its controller is overwritten).
ThresholdCell find_threshold(const Config& base, double mass, double speed,
                             const ThresholdSearch& search);

struct ThresholdsSpec {
  std::string path;                    // the study file as given (the report names it)
  Config config;                       // the base device ([test]: an impact)
  std::vector<double> masses, speeds;  // [kg], [m/s] the grid
  ThresholdSearch search;
  std::vector<std::string> warnings;  // implausible values (the config's and the study's)
};
// Throws InputError naming the file, the key and the rule for a bad study file.
ThresholdsSpec read_thresholds(const std::string& path, const Overrides& overrides = {});
// The same on a study file already parsed (studies/study_file.h parse_study; the fuzzer's way in).
ThresholdsSpec read_thresholds_study(const StudyFile& file);

struct ThresholdsResult {
  ThresholdsSpec spec;
  std::vector<ThresholdCell> cells;  // mass-major: cells[i * speeds + j]
  long simulations = 0;              // of every cell
};
ThresholdsResult run_thresholds(const ThresholdsSpec& spec, const JobContext& context);

// The size before work (studies/work_estimate.h check_work; threads 0: every core): scan +
// golden-section steps per cell and hysteresis.
void check_thresholds_work(const ThresholdsSpec& spec, int threads, bool force);

}  // namespace paa
