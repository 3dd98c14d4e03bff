// The files of `paa simulate --speeds` (app/simulate_speeds_report.h).
#include "app/simulate_speeds_report.h"

#include <fmt/format.h>

#include "app/io.h"
#include "app/report_json.h"
#include "core/simulate.h"
#include "core/tables.h"
#include "core/text.h"
#include "studies/summary.h"

namespace paa {

std::string speeds_csv(const SimulateSpeedsResult& result) {
  // SI, the unit in each column's name (issue 13 section 3); the Markdown table is for people.
  CsvTable csv({"speed [m/s]", "force_ref [N]", "outcome", "stroke_used [m]",
                "peak_deceleration [m/s^2]", "absorbed_fraction [-]", "force_stroke_efficiency [-]",
                "peak_pressure [Pa]", "valve_switches [-]"});
  for (const SpeedRun& run : result.runs) {
    const SimulationResult& r = run.result;
    const ImpactFigures& f = r.impact_figures;
    csv.add_row({format_number(run.speed), format_number(run.force_ref), outcome_name(r.outcome),
                 figure_cell(f.stroke_used), figure_cell(f.peak_deceleration),
                 figure_cell(f.absorbed_fraction), figure_cell(f.force_stroke_efficiency),
                 figure_cell(f.peak_pressure), std::to_string(r.valve_switches)});
  }
  return csv.str();
}

std::string speeds_markdown(const SimulateSpeedsResult& result) {
  MarkdownTable table({"v [m/s]", "F_ref [N]", "outcome", "stroke [mm]", "a_peak [g]", "absorbed",
                       "efficiency", "p_peak [MPa]", "switches"});
  for (const SpeedRun& run : result.runs) {
    const SimulationResult& r = run.result;
    const ImpactFigures& f = r.impact_figures;
    constexpr double g = 9.80665;  // [m/s^2] standard gravity
    table.add_row({fmt::format("{:.3f}", run.speed), fmt::format("{:.2f}", run.force_ref),
                   outcome_name(r.outcome), figure_cell(f.stroke_used, 1e3, 2),
                   figure_cell(f.peak_deceleration, 1.0 / g, 3),
                   figure_cell(f.absorbed_fraction, 1.0, 4),
                   figure_cell(f.force_stroke_efficiency, 1.0, 4),
                   figure_cell(f.peak_pressure, 1e-6, 3), std::to_string(r.valve_switches)});
  }
  return table.str();
}

nlohmann::json to_json(const SimulateSetup& setup, const SimulateSpeedsResult& result) {
  nlohmann::json rows = nlohmann::json::array();
  for (const SpeedRun& run : result.runs)
    rows.push_back({{"speed", run.speed},
                    {"force_ref", run.force_ref},
                    {"summary", summary_json(run.result)}});
  return {{"format", "paa-simulate-speeds/1"},
          {"provenance", provenance_json(setup.config)},
          {"config_source", setup.config.source},
          {"integrator", integrator_name(setup.options.integrator)},
          {"rtol", setup.options.settings.rtol},
          {"speeds", rows},
          {"warnings", setup.config.warnings}};
}

void write_simulate_speeds(const SimulateSetup& setup, const SimulateSpeedsResult& result,
                           const std::string& dir) {
  write_file_atomic(dir + "/speeds.csv", speeds_csv(result));
  write_file_atomic(dir + "/summary.json", json_text(to_json(setup, result)));
}

}  // namespace paa
