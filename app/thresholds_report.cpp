// thresholds_report.cpp: the files of `paa thresholds` from its result
// (app/thresholds_report.h).
#include "app/thresholds_report.h"

#include <fmt/format.h>

#include <algorithm>

#include "app/io.h"
#include "app/plots.h"
#include "app/report_json.h"
#include "core/tables.h"
#include "core/text.h"
#include "optim/design_problem.h"

namespace paa {
namespace {

double impact_energy(const ThresholdCell& c) { return 0.5 * c.mass * c.speed * c.speed; }

std::string thresholds_table_md(const ThresholdsResult& res) {
  // 4 significant figures (core/text.h table_number); the deceleration in g as every table
  // of the suite (studies/display_units.h).
  MarkdownTable md({"M [kg]", "v0 [m/s]", "E [J]", "F_ideal [N]", "force_ref [N]", "dF [N]",
                    "peak decel [g]", "stroke used [mm]", "absorbed [-]"});
  const auto n = [](double v) { return table_number(v); };
  for (const ThresholdCell& c : res.cells) {
    const double energy = impact_energy(c);
    const double ideal = energy / res.spec.search.stroke_limit;
    if (c.feasible) {
      md.add_row({n(c.mass), n(c.speed), n(energy), n(ideal), n(c.force_ref), n(c.hysteresis),
                  n(c.peak_deceleration / kStandardGravity), n(1e3 * c.stroke_used),
                  n(c.absorbed_fraction)});
    } else {
      md.add_row({n(c.mass), n(c.speed), n(energy), n(ideal), "infeasible", "", "", "", ""});
    }
  }
  return md.str();
}

std::string thresholds_md(const ThresholdsResult& res) {
  const ThresholdSearch& s = res.spec.search;
  std::string hyst;
  for (double h : s.hysteresis) hyst += (hyst.empty() ? "" : ", ") + table_number(h);
  std::string text = fmt::format(
      "# Optimal relay thresholds\n\n{}\n\nStudy `{}`. For each body mass M and impact speed v0: "
      "the "
      "force_ref and hysteresis dF (candidates {} N) with the lowest peak deceleration among "
      "the runs that stop the body without bottoming out and with stroke_used <= {} mm. "
      "Method: the peak deceleration is a non-smooth (sawtooth-like) function of force_ref, so "
      "force_ref is scanned densely ({} values in [{}, {}] N) and the best scan point refined "
      "by golden-section search on its neighbours' bracket down to {} N. F_ideal = M v0^2 / "
      "(2 stroke_limit) is the constant force that stops the body exactly at the limit. "
      "Ties go to the lowest force_ref: where the table shows 0 N, every force_ref below the "
      "gas preload gives the same run (the valve opens at contact and stays open). "
      "Fast integrator, rtol {}; {} simulations in all.\n\n",
      provenance_text(provenance_json(res.spec.config)),  // deterministic: no seed
      res.spec.path, hyst, table_number(1e3 * s.stroke_limit), s.force_points,
      table_number(s.force_min), table_number(s.force_max), table_number(s.refine_tolerance),
      table_number(s.rtol), res.simulations);
  text += thresholds_table_md(res);
  if (!res.spec.warnings.empty()) {
    text += "\nWarnings (implausible values of the study file):\n\n";
    for (const std::string& w : res.spec.warnings) text += "- " + w + "\n";
  }
  return text;
}

// The ideal line over the cells' energies, 51 points.
std::string ideal_force_csv(const ThresholdsResult& res) {
  CsvTable line({"energy [J]", "ideal_force [N]"});
  double emax = 0;
  for (const ThresholdCell& c : res.cells) emax = std::max(emax, impact_energy(c));
  for (int i = 0; i <= 50; ++i) {
    const double e = emax * i / 50.0;
    line.add_row({format_number(e), format_number(e / res.spec.search.stroke_limit)});
  }
  return line.str();
}

// force_ref against the impact energy, with the ideal line; the Markdown that shows it.
std::string plot_md(const std::string& dir) {
  std::string error;
  Curve optimal;
  optimal.data_file = "thresholds.csv";
  optimal.x = "3";  // impact_energy [J] (thresholds_csv)
  optimal.y = "6";  // force_ref [N]
  optimal.legend = "optimal force_ref";
  optimal.style = "points";
  optimal.options = "pt 7 ps 1.2";
  Curve ideal_line;
  ideal_line.data_file = "ideal_force.csv";
  ideal_line.x = "1";  // energy [J]
  ideal_line.y = "2";  // ideal_force [N]
  ideal_line.legend = "ideal M v0^2 / (2 stroke_limit)";
  PlotStyle style;
  style.key = "outside bottom center horizontal";  // off the data
  if (plot_lines(dir, "force_ref_vs_energy", "Optimal force_ref against impact energy",
                 "impact energy 1/2 M v0^2 [J]", "force_ref [N]", {optimal, ideal_line}, &error,
                 style)) {
    return "\n![force_ref against impact energy](force_ref_vs_energy.png)\n";
  }
  return "\n(plot not drawn: " + error + ")\n";
}

}  // namespace

std::string thresholds_csv(const ThresholdsResult& res) {
  CsvTable csv({"mass [kg]", "speed [m/s]", "impact_energy [J]", "ideal_force [N]", "status",
                "force_ref [N]", "hysteresis [N]", "peak_deceleration [m/s^2]", "stroke_used [m]",
                "peak_force [N]", "absorbed_fraction [-]", "rebound_speed [m/s]",
                "valve_switches [-]", "scan_force_ref [N]", "scan_peak_deceleration [m/s^2]",
                "simulations [-]"});
  for (const ThresholdCell& c : res.cells) {
    const double energy = impact_energy(c);
    const double ideal = energy / res.spec.search.stroke_limit;
    if (c.feasible) {
      csv.add_row({format_number(c.mass), format_number(c.speed), format_number(energy),
                   format_number(ideal), "ok", format_number(c.force_ref),
                   format_number(c.hysteresis), format_number(c.peak_deceleration),
                   format_number(c.stroke_used), format_number(c.peak_force),
                   format_number(c.absorbed_fraction), format_number(c.rebound_speed),
                   std::to_string(c.valve_switches), format_number(c.scan_best_force),
                   format_number(c.scan_best_deceleration), std::to_string(c.simulations)});
    } else {
      csv.add_row({format_number(c.mass), format_number(c.speed), format_number(energy),
                   format_number(ideal), "infeasible: no force_ref in the scan stops the body", "",
                   "", "", "", "", "", "", "", "", "", std::to_string(c.simulations)});
    }
  }
  return csv.str();
}

void write_thresholds(const ThresholdsResult& res, const std::string& dir) {
  write_file_atomic(dir + "/thresholds.csv", thresholds_csv(res));
  write_file_atomic(dir + "/ideal_force.csv", ideal_force_csv(res));
  write_file_atomic(dir + "/thresholds.md", thresholds_md(res) + plot_md(dir));
}

}  // namespace paa
