// report_json.h: the JSON every report carries, built by the writers (app/) from the jobs'
// structured results (studies/): a simulation's summary.json, a figure, the provenance (and its
// paragraph for people), the recordings read and the effects switched on, and the suite's JSON
// text. The non-JSON parts the jobs use (figure_columns, figure_cell, effects_text,
// RecordingFiles, timeseries_csv) are studies/summary.h.
//
// summary.json: status (core/figures.h outcome_name: completed, separated, returned, at_rest,
// bottomed_out, time_limit, integrator_failure, too_many_switches, non_physical,
// work_budget_exceeded) and message (failed runs); impact: stroke_used, peak_deceleration,
// peak_force, peak_gas_force, rebound_speed, dissipated_energy, absorbed_fraction,
// force_stroke_efficiency, bottomed_out, peak_pressure, work_to_stop, contact_time,
// speed_at_end_stop; kinematic: peak_force, min_force, peak_gas_force, peak_pressure_C,
// peak_pressure_D, energy_per_cycle (list); both: valve_switches, steps, rejected_steps,
// rhs_evaluations. SI units. A figure core/figures.h leaves undefined for the outcome is null,
// never a number.
#pragma once

#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "core/config.h"
#include "core/simulate.h"
#include "studies/summary.h"

namespace paa {

nlohmann::json summary_json(const SimulationResult& result);

// A figure as JSON (null when undefined).
nlohmann::json figure_json(const std::optional<double>& value);

// The provenance every report's JSON carries (issue 13 section 3): {"paa": version line,
// "version", "commit", "build_type" (core/version.h), "input" (the config's source), its
// "input_hash" (FNV-1a of the file's text; null for the built-in default), the --set
// "overrides" applied to it, and "seed" when the job draws random numbers (null otherwise)}.
nlohmann::json provenance_json(const Config& input, std::optional<unsigned long> seed = {});

// The same for people, one Markdown paragraph every report.md carries: "Made by paa 0.1.0
// (commit ..., Release build) from INPUT (FNV-1a ...), with --set a.b=1; seed 1." Reads the keys
// of provenance_json (any absent or null key is left out), and a "recordings" array of
// {"file", "hash"} where a job's input is a set of recordings.
std::string provenance_text(const nlohmann::json& provenance);

// The "recordings" array of a provenance (the key provenance_text lists): one {"file", "hash",
// "toml", "toml_hash"} per recording (studies/summary.h RecordingFiles), a hash null when it has
// none.
nlohmann::json recordings_provenance_json(const std::vector<RecordingFiles>& recordings);

// The provenance of a job whose input is a set of recordings rather than one config (`paa
// diagnose`): the keys of provenance_json above with "input" the set's name (`input`, e.g. its
// folder), "input_hash" the Fnv64 over the recordings' csv and toml hashes in order (null when
// one has none), "overrides" [] (no --set), and "recordings" (recordings_provenance_json).
nlohmann::json provenance_json(const std::string& input,
                               const std::vector<RecordingFiles>& recordings,
                               std::optional<unsigned long> seed = {});

// The effects switched on ([effects.<id>] tables, core/effects.h) by id and parameter
// ({"viscous_friction": {"damping": 200}}; {} for the baseline model; as text:
// studies/summary.h effects_text).
nlohmann::json effects_json(const EffectValues& effects);

// A JSON document as the suite writes it: 2-space indent, a final newline, and any text that is
// not UTF-8 (a file name in another encoding) written with U+FFFD in its place rather than an
// exception after the whole run.
std::string json_text(const nlohmann::json& document);

}  // namespace paa
