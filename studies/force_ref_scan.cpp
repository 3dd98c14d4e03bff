// force_ref_scan.cpp: the force_ref scan job (studies/force_ref_scan.h): the runs at every
// speed on both paths, the checks of each boundary and the step against the hysteresis.
#include "studies/force_ref_scan.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

namespace paa {

namespace {

ForceRefScanRun evaluate(const DesignEvaluator& ev, const DesignPoint& x, double speed,
                         double force_ref, double boundary, double peak, int series) {
  DesignPoint y = x;
  y[kVarForceRef] = force_ref;
  const SpeedEvaluation e = ev.evaluate_speed(y, speed);
  ForceRefScanRun r;
  r.series = series;
  r.speed = speed;
  r.force_ref = force_ref;
  r.offset = force_ref - boundary;
  r.outcome = e.outcome;
  r.valve_switches = e.valve_switches;
  r.absorbed_fraction = e.figures.absorbed_fraction;
  r.peak_deceleration = e.figures.peak_deceleration;
  r.stroke_used = e.figures.stroke_used;
  r.expected_open = force_ref + x[kVarHysteresis] < peak;
  return r;
}

// The closed-valve peak |F_gas| of one impact on one path.
double closed_peak(const DesignEvaluator& ev, const DesignPoint& x, double speed,
                   std::optional<double>* absorbed) {
  DesignPoint closed = x;
  closed[kVarForceRef] = 1e12;  // [N] the relay never opens
  const SpeedEvaluation e = ev.evaluate_speed(closed, speed);
  if (!e.figures.peak_gas_force)
    throw std::runtime_error(
        fmt::format("force-ref-scan: the closed-valve impact at {} m/s does "
                    "not stop the body ({}): no boundary to scan",
                    speed, outcome_name(e.outcome)));
  *absorbed = e.figures.absorbed_fraction;
  return *e.figures.peak_gas_force;
}

// The absorbed fraction just below F* (the open limit) minus the closed run's, on one path.
std::optional<double> boundary_step(const DesignEvaluator& ev, const DesignPoint& x, double speed) {
  std::optional<double> closed;
  const double peak = closed_peak(ev, x, speed, &closed);
  DesignPoint open = x;
  open[kVarForceRef] = peak - x[kVarHysteresis] - kUndecidedBand * 10.0 * peak;
  const SpeedEvaluation e = ev.evaluate_speed(open, speed);
  if (!closed || !e.figures.absorbed_fraction) return std::nullopt;
  return *e.figures.absorbed_fraction - *closed;
}

// The checks of the runs at one boundary's speed.
BoundaryCheck check_boundary(const ForceRefScan& scan, const ForceRefBoundary& bd) {
  BoundaryCheck c;
  const ForceRefScanRun* prev = nullptr;
  for (const ForceRefScanRun& r : scan.runs) {
    if (r.speed != bd.speed) continue;
    const bool decidable = std::abs(r.offset) > kUndecidedBand * bd.peak_gas_force;
    if (decidable && !r.consistent())
      ++(r.path == IntegratorKind::kFast ? c.inconsistent_fast : c.inconsistent_cvode);
    if (r.series == 1 && r.path == IntegratorKind::kFast) {
      if (prev && prev->absorbed_fraction && r.absorbed_fraction) {
        const double d = std::abs(*r.absorbed_fraction - *prev->absorbed_fraction);
        if (d > c.largest_window_change) {
          c.largest_window_change = d;
          c.window_lo = prev->offset;
          c.window_hi = r.offset;
        }
      }
      prev = &r;
    }
  }
  // fast against CVODE on the same force_ref values (rows of the two paths in the same order).
  std::vector<const ForceRefScanRun*> f, cv;
  for (const ForceRefScanRun& r : scan.runs) {
    if (r.speed != bd.speed) continue;
    (r.path == IntegratorKind::kFast ? f : cv).push_back(&r);
  }
  for (size_t i = 0; i < std::min(f.size(), cv.size()); ++i) {
    if (std::abs(f[i]->offset) < 1e-4 * bd.peak_gas_force) continue;  // the two F* differ
    if (f[i]->absorbed_fraction && cv[i]->absorbed_fraction)
      c.max_path_difference = std::max(
          c.max_path_difference, std::abs(*f[i]->absorbed_fraction - *cv[i]->absorbed_fraction));
  }
  c.step = bd.open_limit && bd.closed_absorbed
               ? std::optional<double>(*bd.open_limit - *bd.closed_absorbed)
               : std::nullopt;
  return c;
}

}  // namespace

ForceRefScan run_force_ref_scan(const DesignProblem& problem, const ForceRefScanSettings& s,
                                const JobContext& context) {
  ForceRefScan scan;
  scan.problem = problem;
  scan.point = initial_point(problem);
  scan.settings = s;
  const DesignEvaluator fast(problem, 1, IntegratorKind::kFast);
  const DesignEvaluator cvode(problem, 1, IntegratorKind::kCvode);
  const VariableBounds& range = problem.bounds[kVarForceRef];
  const DesignPoint& x = scan.point;
  const long n_speeds = static_cast<long>(problem.speeds.size());
  for (double v : problem.speeds) {
    ForceRefBoundary b;
    b.speed = v;
    b.peak_gas_force = closed_peak(fast, x, v, &b.closed_absorbed);
    b.boundary = b.peak_gas_force - x[kVarHysteresis];
    std::optional<double> cvode_closed;
    const double cvode_peak = closed_peak(cvode, x, v, &cvode_closed);
    for (const DesignEvaluator* ev : {&fast, &cvode}) {
      const double peak = ev == &fast ? b.peak_gas_force : cvode_peak;
      const IntegratorKind path = ev == &fast ? IntegratorKind::kFast : IntegratorKind::kCvode;
      auto add = [&](double force_ref, int series) {
        ForceRefScanRun r = evaluate(*ev, x, v, force_ref, peak - x[kVarHysteresis], peak, series);
        r.offset = force_ref - b.boundary;  // offsets against the fast path's F* everywhere
        r.path = path;
        scan.runs.push_back(r);
      };
      for (int i = 0; i < s.full_points; ++i)
        add(range.min + (range.max - range.min) * i / (s.full_points - 1), 0);
      // The window's points sit between grid nodes: none falls on F* itself.
      for (int i = 0; i < s.window_points; ++i)
        add(b.boundary - s.window + 2.0 * s.window * (i + 0.5) / s.window_points, 1);
      for (double m = 1.0; m >= kUndecidedBand * peak;
           m *= std::pow(10.0, -1.0 / s.margins_per_decade)) {
        add(peak - x[kVarHysteresis] - m, 2);
        add(peak - x[kVarHysteresis] + m, 2);
      }
    }
    // The open limit: the fast path at the smallest margin below F*.
    const ForceRefScanRun* limit = nullptr;
    for (const ForceRefScanRun& r : scan.runs) {
      if (r.speed == v && r.series == 2 && r.path == IntegratorKind::kFast && r.offset < 0.0 &&
          (!limit || r.offset > limit->offset))
        limit = &r;
    }
    if (limit) b.open_limit = limit->absorbed_fraction;
    scan.boundaries.push_back(b);
    context.report("paa force-ref-scan", static_cast<long>(scan.boundaries.size()), n_speeds);
  }
  for (const ForceRefBoundary& bd : scan.boundaries)
    scan.checks.push_back(check_boundary(scan, bd));
  // The step at F* against dF, at the top speed.
  for (double dF : s.hysteresis_check) {
    DesignPoint y = x;
    y[kVarHysteresis] = dF;
    HysteresisStep h;
    h.hysteresis = dF;
    std::optional<double> unused;
    h.boundary = closed_peak(fast, y, problem.speeds.back(), &unused) - dF;
    h.step_fast = boundary_step(fast, y, problem.speeds.back());
    h.step_cvode = boundary_step(cvode, y, problem.speeds.back());
    scan.hysteresis.push_back(h);
  }
  {
    HysteresisStep h;
    h.hysteresis = x[kVarHysteresis];
    h.boundary = scan.boundaries.back().boundary;
    h.step_fast = boundary_step(fast, x, problem.speeds.back());
    h.step_cvode = boundary_step(cvode, x, problem.speeds.back());
    scan.hysteresis.push_back(h);
  }
  return scan;
}

}  // namespace paa
