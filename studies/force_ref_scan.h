// force_ref_scan.h: the optimiser's force_ref scan through the valve-opening boundary (issue 9,
// item 1) as a job: run_force_ref_scan (problem and settings to the scan: no file, no stderr);
// what is written of it: app/force_ref_scan_report.h; the command `paa force-ref-scan
// [PROBLEM.toml] --out DIR`: app/force_ref_scan_command.cpp.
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
// Files (app/force_ref_scan_report.h), in DIR: force_ref_scan.csv (every run: speed, force_ref,
// offset = force_ref - F*, path, outcome, valve_switches, absorbed_fraction, peak_deceleration,
// stroke_used, expected_open, consistent), force_ref_scan_full.csv and force_ref_scan_boundary.csv
// (the plotted curves, one column per speed), force_ref_scan.md (the boundaries, the checks, the
// step against dF), force_ref_scan.png and force_ref_scan_boundary.png.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "core/figures.h"
#include "optim/design_problem.h"
#include "studies/job_context.h"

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

// Runs within this fraction of the peak of F*, where the located peak and the threshold
// coincide to the integration error, are not held to the open / closed decision.
constexpr double kUndecidedBand = 1e-6;

// The checks of the runs at one speed (index as ForceRefScan::boundaries).
struct BoundaryCheck {
  long inconsistent_fast = 0, inconsistent_cvode = 0;  // decidable runs that disagree
  // The largest change of the absorbed fraction between neighbouring window points (fast
  // path), between the offsets window_lo and window_hi; < 0: none.
  double largest_window_change = -1.0;
  double window_lo = 0.0, window_hi = 0.0;  // [N]
  double max_path_difference = 0.0;         // max |fast - cvode| absorbed fraction, same force_ref
  std::optional<double> step;               // open limit - closed absorbed fraction
  bool step_at_boundary() const {
    return largest_window_change >= 0.0 && window_lo < 0.0 && window_hi > 0.0;
  }
};

struct ForceRefScan {
  DesignProblem problem;
  DesignPoint point;
  ForceRefScanSettings settings;
  std::vector<ForceRefBoundary> boundaries;
  std::vector<BoundaryCheck> checks;  // per boundary
  std::vector<ForceRefScanRun> runs;
  std::vector<HysteresisStep> hysteresis;
};

// Progress: stage "paa force-ref-scan", one step per speed.
ForceRefScan run_force_ref_scan(const DesignProblem& problem, const ForceRefScanSettings& settings,
                                const JobContext& context = JobContext{});

}  // namespace paa
