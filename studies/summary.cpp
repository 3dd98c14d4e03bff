#include "studies/summary.h"

#include <fmt/format.h>

#include <cstdio>

#include "core/effects.h"
#include "core/tables.h"
#include "core/text.h"

namespace paa {

std::string figure_cell(const std::optional<double>& value, double scale, int digits) {
  if (!value) return "";
  if (digits <= 0) return format_number(*value * scale);
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", digits, *value * scale);
  return buf;
}

std::string effects_text(const EffectValues& effects) {
  std::string out;
  for (int e = 0; e < kEffectCount; ++e) {
    if (!effects.active(e)) continue;
    const ParameterSpan span = effect_parameters(e);
    std::string values;
    for (int i = span.first; i < span.first + span.count; ++i) {
      values += fmt::format("{}{} = {:.4g} {}", values.empty() ? "" : ", ",
                            kEffectParameters[i].name, effects[i], kEffectParameters[i].unit);
    }
    out += fmt::format("{}{} ({})", out.empty() ? "" : "; ", kEffects[e].id, values);
  }
  return out.empty() ? "none: the baseline MODEL.md model" : out;
}

std::vector<std::pair<std::string, std::optional<double>>> figure_columns(
    const SimulationResult& r) {
  std::vector<std::pair<std::string, std::optional<double>>> c;
  if (r.impact) {
    const ImpactFigures& f = r.impact_figures;
    c = {{"stroke_used", f.stroke_used},
         {"peak_deceleration", f.peak_deceleration},
         {"peak_force", f.peak_force},
         {"rebound_speed", f.rebound_speed},
         {"dissipated_energy", f.dissipated_energy},
         {"absorbed_fraction", f.absorbed_fraction},
         {"force_stroke_efficiency", f.force_stroke_efficiency},
         {"bottomed_out", f.bottomed_out ? 1.0 : 0.0},
         {"peak_pressure", f.peak_pressure},
         {"peak_temperature_C", f.peak_temperature_C},
         {"peak_temperature_D", f.peak_temperature_D}};
  } else {
    const KinematicFigures& k = r.kinematic_figures;
    c = {{"peak_force", k.peak_force},
         {"min_force", k.min_force},
         {"peak_pressure_C", k.peak_pressure_C},
         {"peak_pressure_D", k.peak_pressure_D},
         {"peak_temperature_C", k.peak_temperature_C},
         {"peak_temperature_D", k.peak_temperature_D}};
    const bool defined = static_cast<int>(k.energy_per_cycle.size()) == k.cycles;
    double sum = 0;
    for (int i = 0; i < k.cycles; ++i) {
      std::optional<double> e;
      if (defined) {
        e = k.energy_per_cycle[i];
        sum += *e;
      }
      c.emplace_back("energy_cycle_" + std::to_string(i + 1), e);
    }
    std::optional<double> mean;
    if (defined && k.cycles > 0) mean = sum / k.cycles;
    c.emplace_back("energy_per_cycle_mean", mean);
  }
  c.emplace_back("valve_switches", static_cast<double>(r.valve_switches));
  c.emplace_back("steps", static_cast<double>(r.stats.steps));
  c.emplace_back("rhs_evaluations", static_cast<double>(r.stats.rhs_evaluations));
  return c;
}

std::string timeseries_csv(const Trajectory& trajectory) {
  namespace c = timeseries_column;
  CsvTable t({c::kTime, c::kDisplacement, c::kVelocity, c::kForce, c::kGasForce, c::kPressureC,
              c::kPressureD, c::kTemperatureC, c::kTemperatureD, c::kMassC, c::kMassD, c::kValve});
  for (const Sample& s : trajectory.samples) {
    t.add_row({format_number(s.t), format_number(s.z), format_number(s.zdot), format_number(s.F_e),
               format_number(s.F_gas), format_number(s.p_C), format_number(s.p_D),
               format_number(s.T_C), format_number(s.T_D), format_number(s.m_C),
               format_number(s.m_D), std::to_string(s.valve)});
  }
  return t.str();
}

}  // namespace paa
