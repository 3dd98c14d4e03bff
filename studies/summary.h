// summary.h: the figures of one simulation as summary.json (the `paa simulate` contract) and
// as flat named columns (for sweep rows), and the trajectory as timeseries.csv.
//
// summary.json: status (core/figures.h outcome_name: completed, separated, returned, at_rest,
// bottomed_out, time_limit, integrator_failure, too_many_switches, non_physical,
// work_budget_exceeded) and message (failed runs); impact: stroke_used, peak_deceleration,
// peak_force, peak_gas_force, rebound_speed, dissipated_energy, absorbed_fraction,
// force_stroke_efficiency, bottomed_out, peak_pressure, work_to_stop, contact_time,
// speed_at_end_stop; kinematic: peak_force, min_force, peak_gas_force, peak_pressure_C,
// peak_pressure_D, energy_per_cycle (list); both: valve_switches, steps, rejected_steps,
// rhs_evaluations. SI units. A figure core/figures.h leaves undefined for the outcome is null,
// never a number; in CSV and Markdown it is an empty cell (figure_cell()).
#pragma once

#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "core/config.h"
#include "core/simulate.h"

namespace paa {

nlohmann::json summary_json(const SimulationResult& result);

// A figure as JSON (null when undefined) and as a CSV / Markdown cell (empty when undefined;
// `scale` multiplies it, `digits` > 0 gives fixed decimals instead of format_number()).
nlohmann::json figure_json(const std::optional<double>& value);
std::string figure_cell(const std::optional<double>& value, double scale = 1.0, int digits = 0);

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

// A recording of a job's input (core/recording.h): its csv and toml with the FNV-1a hashes of
// their text ("" when it was not read from files).
struct RecordingFiles {
  std::string csv, csv_hash, toml, toml_hash;
};

// The "recordings" array of a provenance (the key provenance_text lists): one {"file", "hash",
// "toml", "toml_hash"} per recording, a hash null when it has none.
nlohmann::json recordings_provenance_json(const std::vector<RecordingFiles>& recordings);

// The provenance of a job whose input is a set of recordings rather than one config (`paa
// diagnose`): the keys of provenance_json above with "input" the set's name (`input`, e.g. its
// folder), "input_hash" the Fnv64 over the recordings' csv and toml hashes in order (null when
// one has none), "overrides" [] (no --set), and "recordings" (recordings_provenance_json).
nlohmann::json provenance_json(const std::string& input,
                               const std::vector<RecordingFiles>& recordings,
                               std::optional<unsigned long> seed = {});

// The effects switched on ([effects.<id>] tables, core/effects.h) by id and parameter
// ({"viscous_friction": {"damping": 200}}; {} for the baseline model), and the same as text
// for people ("viscous_friction (damping = 200 N s/m)"; "none: the baseline MODEL.md model").
nlohmann::json effects_json(const EffectValues& effects);
std::string effects_text(const EffectValues& effects);

// A JSON document as the suite writes it: 2-space indent, a final newline, and any text that is
// not UTF-8 (a file name in another encoding) written with U+FFFD in its place rather than an
// exception after the whole run.
std::string json_text(const nlohmann::json& document);

// The figures as (name, value) columns, in a fixed order for a given drive kind (impact or
// kinematic; the same names whatever the outcome). energy_per_cycle becomes
// energy_cycle_1..N plus energy_per_cycle_mean.
std::vector<std::pair<std::string, std::optional<double>>> figure_columns(
    const SimulationResult& result);

// The columns of timeseries.csv, SI with the unit in the name as every CSV of the suite
// (issue 13 section 3): t [s], z [m], zdot [m/s], F_e (reaction) and F_gas (the relay's input)
// [N], p_C, p_D [Pa, absolute], T_C, T_D [K], m_C, m_D [kg], valve [-] (1 open). Its readers
// (the plots of simulate, paper and optimize, the Python module) name the columns through these.
namespace timeseries_column {
inline constexpr const char* kTime = "t [s]";
inline constexpr const char* kDisplacement = "z [m]";
inline constexpr const char* kVelocity = "zdot [m/s]";
inline constexpr const char* kForce = "F_e [N]";
inline constexpr const char* kGasForce = "F_gas [N]";
inline constexpr const char* kPressureC = "p_C [Pa]";
inline constexpr const char* kPressureD = "p_D [Pa]";
inline constexpr const char* kTemperatureC = "T_C [K]";
inline constexpr const char* kTemperatureD = "T_D [K]";
inline constexpr const char* kMassC = "m_C [kg]";
inline constexpr const char* kMassD = "m_D [kg]";
inline constexpr const char* kValve = "valve [-]";
}  // namespace timeseries_column

// timeseries.csv: one row per sample, the columns of timeseries_column in that order.
std::string timeseries_csv(const Trajectory& trajectory);

}  // namespace paa
