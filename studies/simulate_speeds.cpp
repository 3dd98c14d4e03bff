// simulate_speeds.cpp: one impact design at many speeds (simulate_speeds.h).
#include "studies/simulate_speeds.h"

#include <fmt/format.h>

#include <cmath>
#include <iostream>
#include <nlohmann/json.hpp>
#include <ostream>

#include "core/input_error.h"
#include "core/parameters.h"
#include "core/relay_controller.h"
#include "core/simulate.h"
#include "core/text.h"
#include "studies/io.h"
#include "studies/output_folder.h"
#include "studies/summary.h"

namespace paa {

std::vector<double> parse_speed_range(const std::string& text) {
  const std::vector<double> speeds = parse_start_stop_count(text, "--speeds");
  const ParameterSpec& spec = *find_parameter("test.speed");
  for (double v : {speeds.front(), speeds.back()}) {
    if (std::string rule = physical_rule(spec, v); !rule.empty())
      throw InputError(fmt::format("--speeds {}: {} m/s: {}", text, format_number(v), rule));
  }
  return speeds;
}

int run_simulate_speeds(const SimulateArgs& args, const std::vector<double>& speeds,
                        std::ostream& out) {
  const SimulateSetup setup = simulate_setup(args);  // throws before anything is written
  if (setup.config.drive.kind != DriveKind::kImpact) {
    throw InputError(
        fmt::format("{}: --speeds needs an impact drive ([test] drive = \"impact\"), "
                    "got \"{}\"",
                    setup.config.source, drive_name(setup.config.drive.kind)));
  }
  for (const std::string& w : setup.config.warnings)
    std::cerr << "paa simulate: warning: " << w << "\n";
  OutputFolder folder(args.out_dir, "simulate");
  // SI, the unit in each column's name (issue 13 section 3); the Markdown table is for people.
  CsvTable csv({"speed [m/s]", "force_ref [N]", "outcome", "stroke_used [m]",
                "peak_deceleration [m/s^2]", "absorbed_fraction [-]", "force_stroke_efficiency [-]",
                "peak_pressure [Pa]", "valve_switches [-]"});
  MarkdownTable table({"v [m/s]", "F_ref [N]", "outcome", "stroke [mm]", "a_peak [g]", "absorbed",
                       "efficiency", "p_peak [MPa]", "switches"});
  nlohmann::json rows = nlohmann::json::array();
  int code = 0;
  for (double v : speeds) {
    Scenario sc = setup.scenario;
    sc.drive.impact.speed = v;
    const double force_ref = scheduled_force_ref(sc.controller, v);
    const SimulationResult r = simulate(sc, setup.options);
    const ImpactFigures& f = r.impact_figures;
    const char* outcome = outcome_name(r.outcome);
    csv.add_row({format_number(v), format_number(force_ref), outcome, figure_cell(f.stroke_used),
                 figure_cell(f.peak_deceleration), figure_cell(f.absorbed_fraction),
                 figure_cell(f.force_stroke_efficiency), figure_cell(f.peak_pressure),
                 std::to_string(r.valve_switches)});
    constexpr double g = 9.80665;  // [m/s^2] standard gravity
    table.add_row({fmt::format("{:.3f}", v), fmt::format("{:.2f}", force_ref), outcome,
                   figure_cell(f.stroke_used, 1e3, 2), figure_cell(f.peak_deceleration, 1.0 / g, 3),
                   figure_cell(f.absorbed_fraction, 1.0, 4),
                   figure_cell(f.force_stroke_efficiency, 1.0, 4),
                   figure_cell(f.peak_pressure, 1e-6, 3), std::to_string(r.valve_switches)});
    rows.push_back({{"speed", v}, {"force_ref", force_ref}, {"summary", summary_json(r)}});
    if (!r.ok()) {
      code = 2;
    } else if (!stopped_the_body(r.outcome) && code == 0) {
      code = 3;
    }
  }
  nlohmann::json summary = {{"format", "paa-simulate-speeds/1"},
                            {"provenance", provenance_json(setup.config)},
                            {"config_source", setup.config.source},
                            {"integrator", integrator_name(setup.options.integrator)},
                            {"rtol", setup.options.settings.rtol},
                            {"speeds", rows},
                            {"warnings", setup.config.warnings}};
  folder.write("speeds.csv", csv.str());
  folder.write("summary.json", json_text(summary));
  folder.commit();
  out << "paa simulate " << setup.config.source << " at " << speeds.size() << " speeds ("
      << integrator_name(setup.options.integrator) << ", rtol " << setup.options.settings.rtol
      << ")\n\n"
      << table.str() << "\n  wrote " << args.out_dir << "/speeds.csv, " << args.out_dir
      << "/summary.json\n";
  return code;
}

}  // namespace paa
