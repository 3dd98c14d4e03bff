// summary.h: the figures of one simulation as flat named columns (for sweep rows and the
// paper's figures) and as table cells, the effects switched on as text, the recordings a job
// read (their files and hashes), and the trajectory as timeseries.csv. The JSON of all of it
// (summary.json, provenance, effects) is the writers': app/report_json.h.
//
// A figure core/figures.h leaves undefined for the outcome is an empty cell (figure_cell()),
// null in JSON, never a number.
#pragma once

#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "core/config.h"
#include "core/simulate.h"

namespace paa {

// A figure as a CSV / Markdown cell (empty when undefined; `scale` multiplies it, `digits` > 0
// gives fixed decimals instead of format_number()).
std::string figure_cell(const std::optional<double>& value, double scale = 1.0, int digits = 0);

// A recording of a job's input (core/recording.h): its csv and toml with the FNV-1a hashes of
// their text ("" when it was not read from files).
struct RecordingFiles {
  std::string csv, csv_hash, toml, toml_hash;
};

// The effects switched on ([effects.<id>] tables, core/effects.h) as text for people
// ("viscous_friction (damping = 200 N s/m)"; "none: the baseline MODEL.md model").
std::string effects_text(const EffectValues& effects);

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
