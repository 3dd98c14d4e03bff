#include "studies/force_ref_scan.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <iostream>
#include <memory>

#include "studies/commands.h"
#include "studies/io.h"
#include "studies/output_folder.h"
#include "studies/plots.h"
#include "studies/summary.h"

namespace paa {

namespace {

// Runs within this fraction of the peak of F*, where the located peak and the threshold
// coincide to the integration error, are not held to the open / closed decision.
constexpr double kUndecidedBand = 1e-6;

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

const char* path_name(IntegratorKind k) { return integrator_name(k); }

}  // namespace

ForceRefScan run_force_ref_scan(const DesignProblem& problem, const ForceRefScanSettings& s) {
  ForceRefScan scan;
  scan.problem = problem;
  scan.point = initial_point(problem);
  scan.settings = s;
  const DesignEvaluator fast(problem, 1, IntegratorKind::kFast);
  const DesignEvaluator cvode(problem, 1, IntegratorKind::kCvode);
  const VariableBounds& range = problem.bounds[kVarForceRef];
  const DesignPoint& x = scan.point;
  Progress progress("paa force-ref-scan", static_cast<long>(problem.speeds.size()));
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
    progress.advance();
  }
  progress.finish();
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

void write_force_ref_scan(const OutputFolder& folder, const ForceRefScan& scan, bool plots,
                          const std::string& command) {
  const std::string& dir = folder.staging();
  const ForceRefScanSettings& s = scan.settings;
  const std::vector<double>& speeds = scan.problem.speeds;
  CsvTable all({"series", "speed", "force_ref", "offset", "path", "outcome", "valve_switches",
                "absorbed_fraction", "peak_deceleration", "stroke_used", "expected_open",
                "consistent"});
  const char* series_name[] = {"full", "window", "margins"};
  for (const ForceRefScanRun& r : scan.runs) {
    all.add_row({series_name[r.series], format_number(r.speed), format_number(r.force_ref),
                 format_number(r.offset), path_name(r.path), outcome_name(r.outcome),
                 std::to_string(r.valve_switches), figure_cell(r.absorbed_fraction),
                 figure_cell(r.peak_deceleration), figure_cell(r.stroke_used),
                 r.expected_open ? "1" : "0", r.consistent() ? "1" : "0"});
  }
  folder.write("force_ref_scan.csv", all.str());

  // The plotted curves: one column per speed (and path), rows in scan order.
  auto wide = [&](int series, const std::string& x_name, bool offset, bool both) {
    std::vector<std::string> header = {x_name};
    for (IntegratorKind k : {IntegratorKind::kFast, IntegratorKind::kCvode}) {
      if (k == IntegratorKind::kCvode && !both) continue;
      for (double v : speeds) header.push_back(fmt::format("{}_{:g}", path_name(k), v));
    }
    CsvTable t(header);
    std::vector<std::vector<const ForceRefScanRun*>> columns;
    for (IntegratorKind k : {IntegratorKind::kFast, IntegratorKind::kCvode}) {
      if (k == IntegratorKind::kCvode && !both) continue;
      for (double v : speeds) {
        columns.emplace_back();
        for (const ForceRefScanRun& r : scan.runs)
          if (r.series == series && r.speed == v && r.path == k) columns.back().push_back(&r);
      }
    }
    for (size_t i = 0; !columns.empty() && i < columns[0].size(); ++i) {
      const ForceRefScanRun& first = *columns[0][i];
      std::vector<std::string> row = {format_number(offset ? first.offset : first.force_ref)};
      for (const auto& c : columns)
        row.push_back(i < c.size() ? figure_cell(c[i]->absorbed_fraction) : "");
      t.add_row(row);
    }
    return t.str();
  };
  folder.write("force_ref_scan_full.csv", wide(0, "force_ref", false, false));
  folder.write("force_ref_scan_boundary.csv", wide(1, "offset", true, true));

  std::string md;
  md += "# The optimiser's force_ref scan through the valve-opening boundary\n\n";
  md += "Written by `" + command + "` (studies/force_ref_scan.cpp); do not edit by hand.\n\n";
  md += fmt::format(
      "Problem: {} (M = {} kg, speeds {} to {} m/s). Design point: the problem's initial point "
      "(the middle of the bounds): V_C0 = {:.4g} m^3, V_D0 = {:.4g} m^3, p_init = {:.4g} Pa, "
      "A_v = {:.4g} m^2, dF = {:.4g} N. Every run is the optimiser's own evaluation "
      "(DesignEvaluator::evaluate_speed): the fast path at rtol {:g}, CVODE at rtol {:g}.\n\n",
      scan.problem.source, format_number(scan.problem.mass), format_number(speeds.front()),
      format_number(speeds.back()), scan.point[kVarVolumeC0], scan.point[kVarVolumeD0],
      scan.point[kVarInitialPressure], scan.point[kVarValveArea], scan.point[kVarHysteresis],
      scan.problem.rtol, std::min(scan.problem.rtol, 1e-9));
  md += fmt::format(
      "The valve starts to open where the threshold F_ref + dF meets the peak |F_gas| of the "
      "closed-valve impact: F* = peak - dF. Scanned: {} force_ref values over [{:g}, {:g}] N, "
      "{} in F* +- {:g} N, and margins from 1 N down to {:g} of the peak on both sides of F*. "
      "A run is consistent when its valve opens exactly when F_ref + dF is below the located "
      "peak (runs within {:g} of the peak of F* are not counted).\n\n",
      s.full_points, scan.problem.bounds[kVarForceRef].min, scan.problem.bounds[kVarForceRef].max,
      s.window_points, s.window, kUndecidedBand, kUndecidedBand);
  MarkdownTable b({"v [m/s]", "peak abs(F_gas) [N]", "F* [N]", "absorbed, closed",
                   "absorbed, open limit", "step at F*", "inconsistent runs (fast / cvode)",
                   "largest window change at offset [N]", "max abs(fast - cvode), absorbed"});
  long inconsistent_total = 0;
  size_t step_at_boundary = 0;  // speeds whose largest window change is across F*
  for (const ForceRefBoundary& bd : scan.boundaries) {
    long bad[2] = {0, 0};
    double worst_diff = 0.0;
    const ForceRefScanRun* prev = nullptr;
    double biggest = -1.0, where_lo = 0.0, where_hi = 0.0;
    for (const ForceRefScanRun& r : scan.runs) {
      if (r.speed != bd.speed) continue;
      const bool decidable = std::abs(r.offset) > kUndecidedBand * bd.peak_gas_force;
      if (decidable && !r.consistent()) ++bad[r.path == IntegratorKind::kFast ? 0 : 1];
      if (r.series == 1 && r.path == IntegratorKind::kFast) {
        if (prev && prev->absorbed_fraction && r.absorbed_fraction) {
          const double d = std::abs(*r.absorbed_fraction - *prev->absorbed_fraction);
          if (d > biggest) {
            biggest = d;
            where_lo = prev->offset;
            where_hi = r.offset;
          }
        }
        prev = &r;
      }
    }
    // fast against CVODE on the same force_ref values (rows of the two paths in the same order).
    std::vector<const ForceRefScanRun*> f, c;
    for (const ForceRefScanRun& r : scan.runs) {
      if (r.speed != bd.speed) continue;
      (r.path == IntegratorKind::kFast ? f : c).push_back(&r);
    }
    for (size_t i = 0; i < std::min(f.size(), c.size()); ++i) {
      if (std::abs(f[i]->offset) < 1e-4 * bd.peak_gas_force) continue;  // the two F* differ
      if (f[i]->absorbed_fraction && c[i]->absorbed_fraction)
        worst_diff =
            std::max(worst_diff, std::abs(*f[i]->absorbed_fraction - *c[i]->absorbed_fraction));
    }
    inconsistent_total += bad[0] + bad[1];
    if (biggest >= 0.0 && where_lo < 0.0 && where_hi > 0.0) ++step_at_boundary;
    const std::optional<double> step =
        bd.open_limit && bd.closed_absorbed
            ? std::optional<double>(*bd.open_limit - *bd.closed_absorbed)
            : std::nullopt;
    b.add_row({format_number(bd.speed), fmt::format("{:.6f}", bd.peak_gas_force),
               fmt::format("{:.6f}", bd.boundary), figure_cell(bd.closed_absorbed, 1.0, 6),
               figure_cell(bd.open_limit, 1.0, 6), figure_cell(step, 1.0, 6),
               fmt::format("{} / {}", bad[0], bad[1]),
               fmt::format("{:.4f} .. {:.4f}", where_lo, where_hi),
               fmt::format("{:.2e}", worst_diff)});
  }
  md += b.str() + "\n";
  md += fmt::format(
      "Inconsistent runs in all: {}. The largest change between neighbouring window points "
      "(fast path) lies in the interval that holds F* (offset 0) at {} of {} speeds{}.\n\n",
      inconsistent_total, step_at_boundary, scan.boundaries.size(),
      inconsistent_total == 0 && step_at_boundary == scan.boundaries.size()
          ? ": the scan's only step is where the located peak meets the threshold, on both "
            "paths alike"
          : "");
  md += "## The step at F* is the relay's hysteresis (MODEL.md 5), not a numerical one\n\n";
  md += fmt::format(
      "A valve that opens at the force peak stays open until |F_gas| has fallen below F_ref - "
      "dF, 2 dF below the opening threshold: the runs that open keep a finite open phase as the "
      "margin goes to zero, so their limit is not the closed run. The step shrinks with dF "
      "(top speed, {} m/s; absorbed fraction just below F* minus the closed run's):\n\n",
      format_number(speeds.back()));
  MarkdownTable h({"dF [N]", "F* [N]", "step, fast", "step, cvode"});
  for (const HysteresisStep& st : scan.hysteresis)
    h.add_row({format_number(st.hysteresis), fmt::format("{:.4f}", st.boundary),
               figure_cell(st.step_fast, 1.0, 6), figure_cell(st.step_cvode, 1.0, 6)});
  md += h.str() + "\n";
  md +=
      "Plots: force_ref_scan.png (absorbed fraction against force_ref, the whole range, "
      "fast path), force_ref_scan_boundary.png (against force_ref - F* in the window: fast "
      "path lines, CVODE points).\n";

  if (plots) {
    std::string err;
    std::vector<Curve> full, window;
    int column = 2;
    for (double v : speeds)
      full.push_back(
          {"force_ref_scan_full.csv", "1", std::to_string(column++), fmt::format("{:g} m/s", v)});
    for (size_t i = 0; i < speeds.size(); ++i)
      window.push_back({"force_ref_scan_boundary.csv", "1", std::to_string(i + 2),
                        fmt::format("{:g} m/s", speeds[i]), 1.0, 1.0, "lines",
                        fmt::format("lc {}", i + 1)});
    for (size_t i = 0; i < speeds.size(); ++i)
      window.push_back({"force_ref_scan_boundary.csv", "1", std::to_string(column++), "", 1.0, 1.0,
                        "points", fmt::format("lc {} pt 7 ps 0.4", i + 1)});
    std::vector<std::string> errors;
    if (!plot_lines(dir, "force_ref_scan", "absorbed fraction against force_ref (fast path)",
                    "force_ref [N]", "absorbed fraction [-]", full, &err, {900, 600, "outside"}))
      errors.push_back(err);
    if (!plot_lines(dir, "force_ref_scan_boundary",
                    "at the valve-opening boundary F* (lines: fast path, points: CVODE)",
                    "force_ref - F* [N]", "absorbed fraction [-]", window, &err,
                    {900, 600, "outside"}))
      errors.push_back(err);
    for (const std::string& e : errors) {
      std::cerr << "paa force-ref-scan: warning: plots: " << e << "\n";
      md += "\nPlot failed: " + e + "\n";
    }
  }
  folder.write("force_ref_scan.md", md);
}

void register_force_ref_scan(CLI::App& app) {
  auto problem_path = std::make_shared<std::string>();
  auto out = std::make_shared<std::string>("out/force-ref-scan");
  auto plots = std::make_shared<bool>(true);
  CLI::App* cmd = app.add_subcommand(
      "force-ref-scan",
      "the optimiser's force_ref scan through the valve-opening boundary, both paths (issue 9)");
  cmd->add_option(
      "problem", *problem_path,
      "problem file (TOML, as paa optimize); default: the issue-3 problem with the ideal relay");
  cmd->add_option("--out", *out, "output folder")->capture_default_str();
  cmd->add_flag("--no-plots{false}", *plots, "skip the PNG plots");
  cmd->callback([problem_path, out, plots]() {
    const DesignProblem problem =
        problem_path->empty() ? ideal_relay_design_problem() : load_design_problem(*problem_path);
    std::string command = "paa force-ref-scan";
    if (!problem_path->empty()) command += " " + *problem_path;
    command += " --out " + *out;
    OutputFolder folder(*out, "force-ref-scan");  // locked before the work, written at the end
    const ForceRefScan scan = run_force_ref_scan(problem, ForceRefScanSettings{});
    write_force_ref_scan(folder, scan, *plots, command);
    folder.commit();
    std::cout << "paa force-ref-scan: wrote " << *out
              << "/force_ref_scan.md, force_ref_scan.csv, force_ref_scan_full.csv, "
                 "force_ref_scan_boundary.csv"
              << (*plots ? ", force_ref_scan.png, force_ref_scan_boundary.png" : "") << "\n";
  });
}

}  // namespace paa
