// summary.h: the figures of one simulation as summary.json (the `paa simulate` contract) and
// as flat named columns (for sweep rows), and the trajectory as timeseries.csv.
//
// summary.json, impact: stroke_used, peak_deceleration, peak_force, rebound_speed,
// dissipated_energy, absorbed_fraction, force_stroke_efficiency, bottomed_out, peak_pressure,
// valve_switches; kinematic: peak_force, min_force, peak_pressure_C, peak_pressure_D,
// energy_per_cycle (list), valve_switches; both: steps, rhs_evaluations, status. SI units.
#pragma once

#include <nlohmann/json.hpp>
#include <string>
#include <utility>
#include <vector>

#include "core/simulate.h"

namespace paa {

nlohmann::json summary_json(const SimulationResult& result);

// A JSON document as the suite writes it: 2-space indent, a final newline, and any text that is
// not UTF-8 (a file name in another encoding) written with U+FFFD in its place rather than an
// exception after the whole run.
std::string json_text(const nlohmann::json& document);

// The figures as (name, value) columns, in a fixed order for a given drive kind (impact or
// kinematic). energy_per_cycle becomes energy_cycle_1..N plus energy_per_cycle_mean.
std::vector<std::pair<std::string, double>> figure_columns(const SimulationResult& result);

// timeseries.csv: t, z, zdot, F_e, p_C, p_D, T_C, T_D, m_C, m_D, valve (SI units).
std::string timeseries_csv(const Trajectory& trajectory);

}  // namespace paa
