// tradeoffs_report.h: the report of `paa tradeoffs` (studies/tradeoffs.h says what it holds).
#pragma once

#include <nlohmann/json.hpp>
#include <string>

#include "studies/tradeoffs.h"

namespace paa {

// Writes in `dir` (the command's staging folder, app/study_command.h): tradeoffs.csv,
// tradeoffs.json, tradeoffs.md, tradeoffs_deceleration.csv / tradeoffs_stroke.csv (the plots'
// data), the PNG plots (when `plots`) and designs/*.toml. `command` is the command line the report
// names.
// tradeoffs.json: {"format": "paa-tradeoffs/1", "provenance" (app/report_json.h), "units",
// "problem", "seed", "wall_time_s", "points": [{"axis", "limit", "infeasible", "fixed",
// "adaptive" (each mode's feasible, holds, objective, own_objective, design, force_refs, ...,
// and for a feasible one "threshold" (fixed | per_speed), "violation", "mean_absorbed" and
// "speeds": each speed's force_ref, feasible, absorbed_fraction and four margins, its evaluation
// on the working set), "working_set" (an optimised point: mass, speeds, limits, objective,
// max_valve_switches, rtol, safety_margin, controller {sample_period, delay, min_dwell},
// uncertainty, cases: what re-evaluating its designs needs beside their files), "wall_time_s"}]}.
nlohmann::json to_json(const TradeoffResult& result);

void write_tradeoffs(const TradeoffResult& result, const std::string& dir, bool plots,
                     const std::string& command);

}  // namespace paa
