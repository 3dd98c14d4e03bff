// force_ref_scan.h: `paa force-ref-scan [PROBLEM.toml] --out DIR`, the optimiser's force_ref
// scan through the valve-opening boundary (issue 9, item 1).
//
// The design optimiser's inner search (optim/design_problem.h, best_force_ref) scans force_ref
// at each impact speed, and the valve starts to open where the threshold F_ref + dF meets the
// peak |F_gas| of the closed-valve impact: F* = peak |F_gas| - dF. A relay crossing that
// grazes the threshold there and is missed puts a false step into that scan. This study runs
// the optimiser's own evaluation (DesignEvaluator::evaluate_speed) on the problem's initial
// design point (the middle of the bounds of the free variables) at every sampled speed:
//   - over the whole force_ref range (`full_points` uniform points);
//   - in a window of +-`window` N around F* (`window_points` uniform points) and at margins
//     from 1 N down to 1e-6 of the peak on both sides of it;
// on the fast path (the problem's rtol) and on CVODE (rtol min(problem rtol, 1e-9)), and
// checks every run: the valve opens exactly where the located peak crosses the threshold.
// At F* itself the exact model has a true step: a valve that opens at the peak stays open
// until |F_gas| has fallen 2 dF (MODEL.md 5, the relay's hysteresis), so the limit of the
// runs that open is not the closed run. The hysteresis table shows that step shrinking with
// dF at the top speed, as the physics says (it vanishes with dF).
//
// Writes, in DIR: force_ref_scan.csv (every run: speed, force_ref, offset = force_ref - F*,
// path, outcome, valve_switches, absorbed_fraction, peak_deceleration, stroke_used,
// expected_open, consistent), force_ref_scan_full.csv and force_ref_scan_boundary.csv (the
// plotted curves, one column per speed), force_ref_scan.md (the boundaries, the checks, the
// step against dF), force_ref_scan.png and force_ref_scan_boundary.png.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "core/figures.h"
#include "optim/design_problem.h"

namespace paa {

struct ForceRefScanSettings {
  int full_points = 200;       // [-] uniform over the force_ref bounds
  double window = 2.0;         // [N] half width of the window around F*
  int window_points = 80;      // [-] uniform over the window (even: none falls on F*)
  int margins_per_decade = 2;  // [-] log-spaced margins from 1 N down to 1e-6 of the peak
  std::vector<double> hysteresis_check = {0.5, 2.0, 10.0};  // [N] step against dF (top speed)
};

// One evaluation of the scan.
struct ForceRefScanRun {
  int series = 0;        // 0 full range, 1 window, 2 margins
  double speed = 0.0;    // [m/s]
  double force_ref = 0;  // [N]
  double offset = 0.0;   // [N] force_ref - F*
  IntegratorKind path = IntegratorKind::kFast;
  Outcome outcome = Outcome::kIntegratorFailure;
  long valve_switches = 0;
  std::optional<double> absorbed_fraction, peak_deceleration, stroke_used;
  bool expected_open = false;  // F_ref + dF below the located peak |F_gas|
  bool consistent() const { return (valve_switches > 0) == expected_open; }
};

// The valve-opening boundary at one speed.
struct ForceRefBoundary {
  double speed = 0.0;                     // [m/s]
  double peak_gas_force = 0.0;            // [N] of the closed-valve impact (fast path)
  double boundary = 0.0;                  // [N] F* = peak - dF
  std::optional<double> closed_absorbed;  // the figure with the valve closed
  std::optional<double> open_limit;       // the figure at the smallest margin below F*
};

// The step at F* against the hysteresis (top speed, both paths).
struct HysteresisStep {
  double hysteresis = 0.0;                      // [N]
  double boundary = 0.0;                        // [N] F*
  std::optional<double> step_fast, step_cvode;  // absorbed fraction, open limit - closed
};

struct ForceRefScan {
  DesignProblem problem;
  DesignPoint point;
  ForceRefScanSettings settings;
  std::vector<ForceRefBoundary> boundaries;
  std::vector<ForceRefScanRun> runs;
  std::vector<HysteresisStep> hysteresis;
};

ForceRefScan run_force_ref_scan(const DesignProblem& problem, const ForceRefScanSettings& settings);

// The files above; plots only when `plots` (a missing gnuplot is a warning in the report).
class OutputFolder;
void write_force_ref_scan(const OutputFolder& folder, const ForceRefScan& scan, bool plots,
                          const std::string& command);

}  // namespace paa
