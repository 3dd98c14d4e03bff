// simulate_speeds_report.h: what is written of `paa simulate CONFIG --speeds START:STOP:COUNT`
// (studies/simulate_speeds.h): speeds.csv (one row per speed: speed, force_ref, outcome,
// stroke_used, peak_deceleration, absorbed_fraction, force_stroke_efficiency, peak_pressure,
// valve_switches; SI units, the unit in the column name, empty cells for undefined figures),
// summary.json ("paa-simulate-speeds/1", with provenance) and the table shown on the terminal.
// Every number comes from the SimulateSpeedsResult.
#pragma once

#include <nlohmann/json.hpp>
#include <string>

#include "studies/simulate_speeds.h"

namespace paa {

std::string speeds_csv(const SimulateSpeedsResult& result);
// The Markdown table (4 significant figures, the deceleration in g) for the terminal.
std::string speeds_markdown(const SimulateSpeedsResult& result);
nlohmann::json to_json(const SimulateSetup& setup, const SimulateSpeedsResult& result);
// speeds.csv and summary.json into DIR (an existing folder, the command's staging copy).
void write_simulate_speeds(const SimulateSetup& setup, const SimulateSpeedsResult& result,
                           const std::string& dir);

}  // namespace paa
