// report_json.cpp: the JSON every report carries (app/report_json.h).
#include "app/report_json.h"

#include <fmt/format.h>

#include "core/effects.h"
#include "core/text.h"
#include "core/version.h"

namespace paa {

nlohmann::json figure_json(const std::optional<double>& value) {
  return value ? nlohmann::json(*value) : nlohmann::json(nullptr);
}

std::string json_text(const nlohmann::json& document) {
  return document.dump(2, ' ', false, nlohmann::json::error_handler_t::replace) + "\n";
}

nlohmann::json provenance_json(const Config& input, std::optional<unsigned long> seed) {
  nlohmann::json j;
  j["paa"] = version_line();
  j["version"] = version_number();
  j["commit"] = build_commit();
  j["build_type"] = build_type();
  j["input"] = input.source;
  j["input_hash"] =
      input.source_hash.empty() ? nlohmann::json() : nlohmann::json(input.source_hash);
  j["overrides"] = input.overrides;
  j["seed"] = seed ? nlohmann::json(*seed) : nlohmann::json();
  return j;
}

std::string provenance_text(const nlohmann::json& p) {
  auto text = [&p](const char* key) -> std::string {
    return p.contains(key) && p[key].is_string() ? p[key].get<std::string>() : std::string();
  };
  std::string out = "Made by " + (text("paa").empty() ? std::string("paa") : text("paa"));
  if (!text("input").empty()) {
    out += " from " + text("input");
    if (!text("input_hash").empty()) out += " (FNV-1a " + text("input_hash") + ")";
  }
  if (p.contains("recordings") && p["recordings"].is_array() && !p["recordings"].empty()) {
    std::string list;
    for (const nlohmann::json& r : p["recordings"]) {
      if (!r.is_object()) continue;
      list += fmt::format("{}{}", list.empty() ? "" : ", ", r.value("file", std::string("?")));
      if (r.contains("hash") && r["hash"].is_string())
        list += " (FNV-1a " + r["hash"].get<std::string>() + ")";
    }
    out += fmt::format(" on {} recording{}: {}", p["recordings"].size(),
                       p["recordings"].size() == 1 ? "" : "s", list);
  }
  if (p.contains("overrides") && p["overrides"].is_array() && !p["overrides"].empty()) {
    std::string sets;
    for (const nlohmann::json& o : p["overrides"])
      sets += (sets.empty() ? "" : " ") + std::string("--set ") +
              (o.is_string() ? o.get<std::string>() : o.dump());
    out += ", with " + sets;
  }
  if (p.contains("seed") && p["seed"].is_number_unsigned())
    out += fmt::format("; seed {}", p["seed"].get<unsigned long>());
  return out + ".";
}

nlohmann::json recordings_provenance_json(const std::vector<RecordingFiles>& recordings) {
  auto hash = [](const std::string& h) { return h.empty() ? nlohmann::json() : nlohmann::json(h); };
  nlohmann::json list = nlohmann::json::array();
  for (const RecordingFiles& r : recordings)
    list.push_back({{"file", r.csv},
                    {"hash", hash(r.csv_hash)},
                    {"toml", r.toml},
                    {"toml_hash", hash(r.toml_hash)}});
  return list;
}

nlohmann::json provenance_json(const std::string& input,
                               const std::vector<RecordingFiles>& recordings,
                               std::optional<unsigned long> seed) {
  Config described;
  described.source = input;
  nlohmann::json j = provenance_json(described, seed);
  Fnv64 set_hash;
  bool hashed = !recordings.empty();
  for (const RecordingFiles& r : recordings) {
    hashed = hashed && !r.csv_hash.empty() && !r.toml_hash.empty();
    set_hash.add(r.csv_hash);
    set_hash.add(r.toml_hash);
  }
  j["input_hash"] = hashed ? nlohmann::json(set_hash.hex()) : nlohmann::json();
  j["overrides"] = nlohmann::json::array();
  j["recordings"] = recordings_provenance_json(recordings);
  return j;
}

nlohmann::json effects_json(const EffectValues& effects) {
  nlohmann::json j = nlohmann::json::object();
  for (int e = 0; e < kEffectCount; ++e) {
    if (!effects.active(e)) continue;
    const ParameterSpan span = effect_parameters(e);
    for (int i = span.first; i < span.first + span.count; ++i)
      j[kEffects[e].id][kEffectParameters[i].name] = effects[i];
  }
  return j;
}

nlohmann::json summary_json(const SimulationResult& r) {
  nlohmann::json j;
  j["units"] = "SI: m, m/s, m/s^2, N, Pa, J, s, K";
  j["status"] = outcome_name(r.outcome);
  if (!r.ok()) j["message"] = r.message;
  j["drive"] = r.impact ? "impact" : "kinematic";
  if (r.impact) {
    const ImpactFigures& f = r.impact_figures;
    j["stroke_used"] = figure_json(f.stroke_used);
    j["peak_deceleration"] = figure_json(f.peak_deceleration);
    j["peak_force"] = figure_json(f.peak_force);
    j["peak_gas_force"] = figure_json(f.peak_gas_force);
    j["rebound_speed"] = figure_json(f.rebound_speed);
    j["dissipated_energy"] = figure_json(f.dissipated_energy);
    j["absorbed_fraction"] = figure_json(f.absorbed_fraction);
    j["force_stroke_efficiency"] = figure_json(f.force_stroke_efficiency);
    j["bottomed_out"] = f.bottomed_out;
    j["peak_pressure"] = figure_json(f.peak_pressure);
    j["peak_temperature_C"] = figure_json(f.peak_temperature_C);
    j["peak_temperature_D"] = figure_json(f.peak_temperature_D);
    j["work_to_stop"] = figure_json(f.work_to_stop);
    j["contact_time"] = figure_json(f.contact_time);
    j["speed_at_end_stop"] = figure_json(f.speed_at_end_stop);
  } else {
    const KinematicFigures& k = r.kinematic_figures;
    j["peak_force"] = figure_json(k.peak_force);
    j["min_force"] = figure_json(k.min_force);
    j["peak_gas_force"] = figure_json(k.peak_gas_force);
    j["peak_pressure_C"] = figure_json(k.peak_pressure_C);
    j["peak_pressure_D"] = figure_json(k.peak_pressure_D);
    j["peak_temperature_C"] = figure_json(k.peak_temperature_C);
    j["peak_temperature_D"] = figure_json(k.peak_temperature_D);
    if (r.ok())
      j["energy_per_cycle"] = k.energy_per_cycle;
    else
      j["energy_per_cycle"] = nullptr;
  }
  j["valve_switches"] = r.valve_switches;
  j["steps"] = r.stats.steps;
  j["rejected_steps"] = r.stats.rejected_steps;
  j["rhs_evaluations"] = r.stats.rhs_evaluations;
  return j;
}

}  // namespace paa
