// force_ref_scan_report.cpp: the files of `paa force-ref-scan` from its scan
// (app/force_ref_scan_report.h).
#include "app/force_ref_scan_report.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <optional>

#include "app/io.h"
#include "app/plots.h"
#include "app/report_json.h"
#include "core/tables.h"
#include "core/text.h"
#include "studies/summary.h"

namespace paa {
namespace {

const char* path_name(IntegratorKind k) { return integrator_name(k); }

std::string runs_csv(const ForceRefScan& scan) {
  CsvTable all({"series", "speed [m/s]", "force_ref [N]", "offset [N]", "path", "outcome",
                "valve_switches [-]", "absorbed_fraction [-]", "peak_deceleration [m/s^2]",
                "stroke_used [m]", "expected_open [-]", "consistent [-]"});
  const char* series_name[] = {"full", "window", "margins"};
  for (const ForceRefScanRun& r : scan.runs) {
    all.add_row({series_name[r.series], format_number(r.speed), format_number(r.force_ref),
                 format_number(r.offset), path_name(r.path), outcome_name(r.outcome),
                 std::to_string(r.valve_switches), figure_cell(r.absorbed_fraction),
                 figure_cell(r.peak_deceleration), figure_cell(r.stroke_used),
                 r.expected_open ? "1" : "0", r.consistent() ? "1" : "0"});
  }
  return all.str();
}

// The plotted curves of one series: one column per speed (and path), rows in scan order.
std::string wide_csv(const ForceRefScan& scan, int series, const std::string& x_name, bool offset,
                     bool both) {
  const std::vector<double>& speeds = scan.problem.speeds;
  std::vector<std::string> header = {x_name};
  std::vector<std::vector<const ForceRefScanRun*>> columns;
  for (IntegratorKind k : {IntegratorKind::kFast, IntegratorKind::kCvode}) {
    if (k == IntegratorKind::kCvode && !both) continue;
    for (double v : speeds) {
      header.push_back(fmt::format("absorbed_fraction_{}_v{:g} [-]", path_name(k), v));
      columns.emplace_back();
      for (const ForceRefScanRun& r : scan.runs)
        if (r.series == series && r.speed == v && r.path == k) columns.back().push_back(&r);
    }
  }
  CsvTable t(header);
  for (size_t i = 0; !columns.empty() && i < columns[0].size(); ++i) {
    const ForceRefScanRun& first = *columns[0][i];
    std::vector<std::string> row = {format_number(offset ? first.offset : first.force_ref)};
    for (const auto& c : columns)
      row.push_back(i < c.size() ? figure_cell(c[i]->absorbed_fraction) : "");
    t.add_row(row);
  }
  return t.str();
}

std::string header_md(const ForceRefScan& scan, const std::string& command) {
  const ForceRefScanSettings& s = scan.settings;
  const std::vector<double>& speeds = scan.problem.speeds;
  std::string md;
  md += "# The optimiser's force_ref scan through the valve-opening boundary\n\n";
  md += provenance_text(provenance_json(scan.problem.base)) + "\n\n";  // deterministic: no seed
  md += "Written by `" + command + "` (app/force_ref_scan_report.cpp); do not edit by hand.\n\n";
  md += fmt::format(
      "Problem: {} (M = {} kg, speeds {} to {} m/s). Design point: the problem's initial point "
      "(the middle of the bounds): V_C0 = {} cm^3, V_D0 = {} cm^3, p_init = {} kPa, "
      "A_v = {} mm^2, dF = {} N. Every run is the optimiser's own evaluation "
      "(DesignEvaluator::evaluate_speed): the fast path at rtol {}, CVODE at rtol {}.\n\n",
      scan.problem.source, table_number(scan.problem.mass), table_number(speeds.front()),
      table_number(speeds.back()), table_number(1e6 * scan.point[kVarVolumeC0]),
      table_number(1e6 * scan.point[kVarVolumeD0]),
      table_number(1e-3 * scan.point[kVarInitialPressure]),
      table_number(1e6 * scan.point[kVarValveArea]), table_number(scan.point[kVarHysteresis]),
      table_number(scan.problem.rtol), table_number(std::min(scan.problem.rtol, 1e-9)));
  md += fmt::format(
      "The valve starts to open where the threshold F_ref + dF meets the peak |F_gas| of the "
      "closed-valve impact: F* = peak - dF. Scanned: {} force_ref values over [{}, {}] N, "
      "{} in F* +- {} N, and margins from 1 N down to {} of the peak on both sides of F*. "
      "A run is consistent when its valve opens exactly when F_ref + dF is below the located "
      "peak (runs within {} of the peak of F* are not counted).\n\n",
      s.full_points, table_number(scan.problem.bounds[kVarForceRef].min),
      table_number(scan.problem.bounds[kVarForceRef].max), s.window_points, table_number(s.window),
      table_number(kUndecidedBand), table_number(kUndecidedBand));
  return md;
}

// The boundaries with their checks, and the verdict over every speed.
std::string boundaries_md(const ForceRefScan& scan) {
  // 4 significant figures (core/text.h table_number); the CSV files keep every digit.
  const auto n = [](const std::optional<double>& v) { return v ? table_number(*v) : ""; };
  MarkdownTable b({"v [m/s]", "peak abs(F_gas) [N]", "F* [N]", "absorbed, closed [-]",
                   "absorbed, open limit [-]", "step at F* [-]", "inconsistent runs (fast / cvode)",
                   "largest window change at offset [N]", "max abs(fast - cvode), absorbed [-]"});
  long inconsistent_total = 0;
  size_t step_at_boundary = 0;  // speeds whose largest window change is across F*
  for (size_t i = 0; i < scan.boundaries.size(); ++i) {
    const ForceRefBoundary& bd = scan.boundaries[i];
    const BoundaryCheck& c = scan.checks[i];
    inconsistent_total += c.inconsistent_fast + c.inconsistent_cvode;
    if (c.step_at_boundary()) ++step_at_boundary;
    b.add_row({table_number(bd.speed), table_number(bd.peak_gas_force), table_number(bd.boundary),
               n(bd.closed_absorbed), n(bd.open_limit), n(c.step),
               fmt::format("{} / {}", c.inconsistent_fast, c.inconsistent_cvode),
               table_number(c.window_lo) + " .. " + table_number(c.window_hi),
               table_number(c.max_path_difference)});
  }
  return b.str() + "\n" +
         fmt::format(
             "Inconsistent runs in all: {}. The largest change between neighbouring window points "
             "(fast path) lies in the interval that holds F* (offset 0) at {} of {} speeds{}.\n\n",
             inconsistent_total, step_at_boundary, scan.boundaries.size(),
             inconsistent_total == 0 && step_at_boundary == scan.boundaries.size()
                 ? ": the scan's only step is where the located peak meets the threshold, on both "
                   "paths alike"
                 : "");
}

std::string hysteresis_md(const ForceRefScan& scan) {
  std::string md =
      "## The step at F* is the relay's hysteresis (MODEL.md 5), not a numerical one\n\n";
  md += fmt::format(
      "A valve that opens at the force peak stays open until |F_gas| has fallen below F_ref - "
      "dF, 2 dF below the opening threshold: the runs that open keep a finite open phase as the "
      "margin goes to zero, so their limit is not the closed run. The step shrinks with dF "
      "(top speed, {} m/s; absorbed fraction just below F* minus the closed run's):\n\n",
      table_number(scan.problem.speeds.back()));
  const auto n = [](const std::optional<double>& v) { return v ? table_number(*v) : ""; };
  MarkdownTable h({"dF [N]", "F* [N]", "step, fast [-]", "step, cvode [-]"});
  for (const HysteresisStep& st : scan.hysteresis)
    h.add_row({table_number(st.hysteresis), table_number(st.boundary), n(st.step_fast),
               n(st.step_cvode)});
  md += h.str() + "\n";
  md +=
      "Plots: force_ref_scan.png (absorbed fraction against force_ref, the whole range, "
      "fast path), force_ref_scan_boundary.png (against force_ref - F* in the window: fast "
      "path lines, CVODE points).\n";
  return md;
}

// The colour of speed i of n: a ramp (viridis, dark = slow, light = fast, the last stop kept
// darker than viridis' yellow to stay visible on white), so that more than 8 speeds never repeat
// gnuplot's 8 default colours.
std::string speed_colour(size_t i, size_t n) {
  static const double stops[][3] = {
      {68, 1, 84}, {59, 82, 139}, {33, 145, 140}, {94, 201, 98}, {200, 190, 20}};
  const double t = n > 1 ? static_cast<double>(i) / static_cast<double>(n - 1) : 0.0;
  const double pos = t * 4.0;
  const size_t k = std::min<size_t>(static_cast<size_t>(pos), 3);
  const double f = pos - static_cast<double>(k);
  int rgb[3];
  for (int c = 0; c < 3; ++c)
    rgb[c] = static_cast<int>(std::lround(stops[k][c] + f * (stops[k + 1][c] - stops[k][c])));
  return fmt::format("lc rgb '#{:02x}{:02x}{:02x}'", rgb[0], rgb[1], rgb[2]);
}

std::vector<std::string> write_plots(const ForceRefScan& scan, const std::string& dir) {
  const std::vector<double>& speeds = scan.problem.speeds;
  const size_t n = speeds.size();
  std::string err;
  std::vector<Curve> full, window;
  int column = 2;
  for (size_t i = 0; i < n; ++i)
    full.push_back({"force_ref_scan_full.csv", "1", std::to_string(column++),
                    fmt::format("{:g} m/s", speeds[i]), 1.0, 1.0, "lines", speed_colour(i, n)});
  for (size_t i = 0; i < n; ++i)
    window.push_back({"force_ref_scan_boundary.csv", "1", std::to_string(i + 2),
                      fmt::format("{:g} m/s", speeds[i]), 1.0, 1.0, "lines", speed_colour(i, n)});
  for (size_t i = 0; i < n; ++i)
    window.push_back({"force_ref_scan_boundary.csv", "1", std::to_string(column++), "", 1.0, 1.0,
                      "points", speed_colour(i, n) + " pt 7 ps 0.4"});
  std::vector<std::string> errors;
  if (!plot_lines(dir, "force_ref_scan", "absorbed fraction against force_ref (fast path)",
                  "force_ref [N]", "absorbed fraction [-]", full, &err, {900, 600, "outside"}))
    errors.push_back(err);
  if (!plot_lines(dir, "force_ref_scan_boundary",
                  "at the valve-opening boundary F* (lines: fast path, points: CVODE)",
                  "force_ref - F* [N]", "absorbed fraction [-]", window, &err,
                  {900, 600, "outside"}))
    errors.push_back(err);
  return errors;
}

}  // namespace

std::vector<std::string> write_force_ref_scan(const ForceRefScan& scan, const std::string& dir,
                                              const ForceRefScanWriteOptions& options) {
  write_file_atomic(dir + "/force_ref_scan.csv", runs_csv(scan));
  write_file_atomic(dir + "/force_ref_scan_full.csv",
                    wide_csv(scan, 0, "force_ref [N]", false, false));
  write_file_atomic(dir + "/force_ref_scan_boundary.csv",
                    wide_csv(scan, 1, "offset [N]", true, true));
  std::string md = header_md(scan, options.command) + boundaries_md(scan) + hysteresis_md(scan);
  const std::vector<std::string> errors =
      options.plots ? write_plots(scan, dir) : std::vector<std::string>{};
  for (const std::string& e : errors) md += "\nPlot failed: " + e + "\n";
  write_file_atomic(dir + "/force_ref_scan.md", md);
  return errors;
}

}  // namespace paa
