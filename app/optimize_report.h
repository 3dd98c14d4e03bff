// optimize_report.h: what is written of an optimisation's result (studies/optimize.h): the
// JSON (to_json; report.json is its dump), the Markdown report, the CSV tables, the design
// files and the plots. Nothing here computes a figure of the design: every number comes from
// the OptimizeResult.
//
// Files of write_optimize in DIR: design.toml (fixed design, impact at the top speed; only when
// it kept every limit; `paa simulate DIR/design.toml` runs it), design_adaptive.toml (adaptive
// hardware with the top speed's threshold and [controller.force_ref_schedule]; only when
// feasible), report.md, report.json, speeds.csv, history_fixed.csv, history_adaptive.csv,
// curves/{fixed,adaptive}_<i>.csv and, with plots, force_stroke_{fixed,adaptive}.png,
// absorbed_vs_speed.png, deceleration_vs_speed.png, stroke_vs_speed.png, schedule.png,
// history.png. evaluations.csv is written during the run (app/evaluation_log.h
// EvaluationJournal, through JobContext::evaluation_sink). SI units in the files, each numeric CSV
// column's unit in its name ("speed [m/s]", "[-]" dimensionless; curves/*.csv are simulate's
// timeseries.csv, studies/summary.h); the report's tables are for people: 4 significant
// figures (core/text.h table_number) in g, mm, MPa, cm^3, mm^2 (the unit in the header), the
// objective, absorbed fraction and efficiency with 4 fixed decimals. The plots draw the limits
// (stroke on stroke_vs_speed and both force-stroke plots, deceleration on
// deceleration_vs_speed), their keys outside the plot area. Output errors throw std::runtime_error
// naming the file. The result must be of status kDone or kNoFeasibleDesign (a programmer error
// otherwise).
#pragma once

#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "studies/optimize.h"

namespace paa {

nlohmann::json to_json(const OptimizeResult& result);

// report.md; `plot_errors`: the plots that could not be made (counted in the report).
std::string optimize_report_md(const OptimizeResult& result, size_t plot_errors = 0);

// The CSV tables: "speeds" (figures against speed), "history_fixed", "history_adaptive".
std::string speeds_csv(const OptimizeResult& result);
std::string history_csv(const OptimizationResult& run);

// design.toml / design_adaptive.toml, nullopt for a design that broke a limit.
std::optional<std::string> design_toml(const OptimizeResult& result);
std::optional<std::string> design_adaptive_toml(const OptimizeResult& result);

struct OptimizeWriteOptions {
  bool plots = true;
};
// Writes the files above into `dir` (an existing folder; the command line's staging copy,
// app/output_folder.h); returns the messages of the plots not made (gnuplot).
std::vector<std::string> write_optimize(const OptimizeResult& result, const std::string& dir,
                                        const OptimizeWriteOptions& options);

}  // namespace paa
