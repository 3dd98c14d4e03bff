// config.cpp: TOML -> Config, checked key by key (config.h states the rules).
#include "core/config.h"

#include <fmt/format.h>
#include <toml++/toml.h>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <initializer_list>
#include <numbers>
#include <optional>
#include <utility>
#include <vector>

#include "core/check.h"
#include "core/input_error.h"
#include "core/input_file.h"
#include "core/parameters.h"
#include "core/recording.h"
#include "core/text.h"
#include "core/toml_reader.h"

namespace paa {
namespace {

namespace fs = std::filesystem;

constexpr std::int64_t kMaxCycles = 100000;  // bound on a requested job
constexpr InputFileKind kDriveRecording{"the kinematic drive's recording", 1ull << 30, ""};

[[noreturn]] void fail(const std::string& message) { throw InputError(message); }

// Shortest text that reads back to the same double.
std::string num(double x) { return fmt::format("{}", x); }

std::string join_all(const std::vector<std::string>& names) {
  std::string out;
  for (const std::string& n : names) out += (out.empty() ? "" : ", ") + n;
  return out;
}

// One [table] of a config file: the strict reader (core/toml_reader.h) and the registry's ranges
// (core/parameters.h) for each key: an error outside the physical range, a warning (kept in the
// Config) outside the plausible one.
class Section : public TomlTable {
 public:
  // `device`: the device read so far (the [device] table comes first), for the rules that
  // depend on it (no controller warnings without a valve); it must outlive the Section.
  Section(const std::string& source, std::string_view name, const toml::table* table,
          std::vector<std::string>* warnings, const Device* device = nullptr)
      : TomlTable(source, std::string(name), table), warnings_(warnings), device_(device) {}

  double ranged(std::string_view key, double v) const {
    const ParameterSpec* spec = find_parameter(fmt::format("{}.{}", name(), key));
    PAA_CHECK(spec != nullptr, "config: a key without a registry entry");
    if (std::string rule = physical_rule(*spec, v); !rule.empty()) fail_value(key, num(v), rule);
    if (std::string why = plausibility_warning(*spec, v, device_); !why.empty()) {
      warnings_->push_back(fmt::format("{} = {}: {}", at(key), num(v), why));
    }
    return v;
  }
  double ranged_number(std::string_view key) const { return ranged(key, number(key)); }

 private:
  std::vector<std::string>* warnings_;
  const Device* device_;
};

void read_device(const Section& s, Device* d) {
  Geometry& g = d->geometry;
  g.bore = s.ranged_number("bore");
  if (auto a = s.optional_number("piston_area")) {
    g.piston_area = s.ranged("piston_area", *a);
  } else {
    g.piston_area = std::numbers::pi * g.bore * g.bore / 4.0;  // bore >= 1 mm: no underflow
  }
  g.rod_area = s.ranged_number("rod_area");
  g.volume_C0 = s.ranged_number("volume_C0");
  g.volume_D0 = s.ranged_number("volume_D0");
  g.stroke = s.ranged_number("stroke");
  d->valve_area = s.ranged_number("valve_area");
  d->discharge_coefficient = s.ranged_number("discharge_coefficient");
  d->friction = s.ranged_number("friction");
  d->heat_transfer_coefficient = s.ranged_number("heat_transfer_coefficient");
}

void read_gas(const Section& s, Gas* gas) {
  gas->R = s.ranged_number("R");
  gas->cv = s.ranged_number("cv");
  gas->cp = s.ranged_number("cp");
  gas->kappa = s.ranged_number("kappa");
}

void read_ambient(const Section& s, Ambient* a) {
  a->pressure = s.ranged_number("pressure");
  a->temperature = s.ranged_number("temperature");
}

void read_initial(const Section& s, InitialState* init) {
  const double p = s.ranged_number("pressure");
  const double T = s.ranged_number("temperature");
  auto per_chamber = [&](std::string_view key, double fallback) {
    std::optional<double> v = s.optional_number(key);
    return v ? s.ranged(key, *v) : fallback;
  };
  init->pressure_C = per_chamber("pressure_C", p);
  init->pressure_D = per_chamber("pressure_D", p);
  init->temperature_C = per_chamber("temperature_C", T);
  init->temperature_D = per_chamber("temperature_D", T);
}

void read_controller(const Section& s, Controller* c) {
  c->force_ref = s.ranged_number("force_ref");
  c->hysteresis = s.ranged_number("hysteresis");
  c->sample_period = s.ranged("sample_period", s.optional_number("sample_period").value_or(0));
  c->delay = s.ranged("delay", s.optional_number("delay").value_or(0));
  c->min_dwell = s.ranged("min_dwell", s.optional_number("min_dwell").value_or(0));
  c->speed_error = s.ranged("speed_error", s.optional_number("speed_error").value_or(0));
  // [controller.force_ref_schedule]: "speed" = force_ref, the keys quoted speeds [m/s].
  const TomlTable t = s.subtable("force_ref_schedule");
  if (!t.present()) return;
  std::vector<std::pair<double, double>> points;
  for (auto&& [key, node] : *t.table()) {
    const std::string k(key.str());
    double v = 0.0;
    const auto [end, ec] = std::from_chars(k.data(), k.data() + k.size(), v);
    if (ec != std::errc() || end != k.data() + k.size() || !std::isfinite(v)) {
      t.fail(k, "must be a measured impact speed [m/s] as a quoted number (\"2.5\" = 400.0)");
    }
    if (std::string rule = physical_rule(*find_parameter("test.speed"), v); !rule.empty())
      t.fail(k, rule);
    const double f = toml_number(node, t.at(k));
    if (std::string rule = physical_rule(*find_parameter("controller.force_ref"), f); !rule.empty())
      t.fail_value(k, num(f), rule);
    points.emplace_back(v, f);
  }
  if (points.empty())
    fail(fmt::format("{}: must list at least one speed", s.at("force_ref_schedule")));
  std::sort(points.begin(), points.end());
  for (size_t i = 1; i < points.size(); ++i) {
    if (points[i].first == points[i - 1].first)
      fail(fmt::format("{}: speed {} listed twice", s.at("force_ref_schedule"),
                       num(points[i].first)));
  }
  for (const auto& [v, f] : points) {
    c->schedule_speed.push_back(v);
    c->schedule_force_ref.push_back(f);
  }
}

// [effects]: a sub-table per effect id, its parameters by their RECORDINGS.md names.
void read_effects(const TomlTable& effects, Config* c) {
  for (auto&& [key, node] : *effects.table()) {
    const int e = find_effect(key.str());
    if (e < 0) {
      std::string ids;
      for (const EffectSpec& spec : kEffects)
        ids += (ids.empty() ? "" : ", ") + std::string(spec.id);
      effects.fail(key.str(), fmt::format("unknown effect (RECORDINGS.md ids: {})", ids));
    }
    if (!node.is_table()) {
      effects.fail(key.str(), fmt::format("must be a table of the effect's parameters, got {}",
                                          toml_type_name(node)));
    }
    const Section s(effects.source(), "effects." + std::string(key.str()), node.as_table(),
                    &c->warnings);
    const ParameterSpan span = effect_parameters(e);
    std::vector<std::string> names;
    for (int i = span.first; i < span.first + span.count; ++i)
      names.emplace_back(kEffectParameters[i].name);
    s.allow(names);
    for (int i = span.first; i < span.first + span.count; ++i) {
      if (auto v = s.optional_number(kEffectParameters[i].name))
        c->effects.set(i, s.ranged(kEffectParameters[i].name, *v));
    }
    // A table that sets values of an effect whose needed parameter is 0 describes no term.
    if (c->effects.active(e) || !c->effects.given(e)) continue;
    std::string needed;
    for (int i = span.first; i < span.first + span.count; ++i) {
      if (kEffectParameters[i].needed && c->effects[i] == 0.0)
        needed += (needed.empty() ? "" : ", ") + std::string(kEffectParameters[i].name);
    }
    c->warnings.push_back(fmt::format(
        "{}: {} is 0 or not given, so the effect is off and its other values are ignored",
        effects.at(key.str()), needed));
  }
}

int read_cycles(const Section& s) {
  const std::int64_t n = s.integer("cycles");
  if (n < 1 || n > kMaxCycles) {
    fail(fmt::format("{} = {}: must be an integer in [1, {}]", s.at("cycles"), n, kMaxCycles));
  }
  return static_cast<int>(n);
}

Config parse_tables(const toml::table& root, const std::string& source, const std::string& base_dir,
                    bool strict, const ConfigTableOptions& options) {
  std::vector<std::string> tables = {"device", "gas", "ambient", "initial", "controller"};
  if (!strict) tables.push_back("effects");  // a recording describes the nominal device only
  if (options.test_table) tables.push_back("test");
  std::vector<std::string> listed = tables;
  listed.insert(listed.end(), options.other_tables.begin(), options.other_tables.end());
  auto is_in = [](const std::vector<std::string>& v, std::string_view k) {
    for (const std::string& x : v)
      if (x == k) return true;
    return false;
  };
  for (auto&& [key, node] : root) {
    if (is_in(options.other_tables, key.str())) continue;  // the caller's own tables
    const bool known = is_in(tables, key.str());
    if (!known && node.is_table()) {
      fail(fmt::format("{}: [{}]: unknown table (allowed: {})", source, key.str(),
                       join_all(listed)));
    }
    if (!known) {
      fail(fmt::format("{}: {}: unknown key outside any table (tables: {})", source, key.str(),
                       join_all(listed)));
    }
    if (!node.is_table()) {
      fail(fmt::format("{}: {}: must be a table, got {}", source, key.str(), toml_type_name(node)));
    }
  }
  Config c = default_config();
  c.source = source;
  auto section = [&](std::string_view name) {
    const toml::table* t = root.get_as<toml::table>(name);
    if (t == nullptr && strict) {
      fail(fmt::format("{}: [{}]: missing table (required in a recording)", source, name));
    }
    return Section(source, name, t, &c.warnings, &c.device);
  };

  if (Section s = section("device"); s.present()) {
    s.allow({"bore", "piston_area", "rod_area", "volume_C0", "volume_D0", "stroke", "valve_area",
             "discharge_coefficient", "friction", "heat_transfer_coefficient"});
    read_device(s, &c.device);
  }
  if (Section s = section("gas"); s.present()) {
    s.allow({"R", "cv", "cp", "kappa"});
    read_gas(s, &c.device.gas);
  }
  if (Section s = section("ambient"); s.present()) {
    s.allow({"pressure", "temperature"});
    read_ambient(s, &c.device.ambient);
  }
  if (Section s = section("initial"); s.present()) {
    s.allow(
        {"pressure", "temperature", "pressure_C", "pressure_D", "temperature_C", "temperature_D"});
    read_initial(s, &c.initial);
  }
  if (Section s = section("controller"); s.present()) {
    s.allow({"force_ref", "hysteresis", "sample_period", "delay", "min_dwell", "speed_error",
             "force_ref_schedule"});
    read_controller(s, &c.controller);
  }
  if (!strict) {
    if (const toml::table* t = root.get_as<toml::table>("effects")) {
      read_effects(TomlTable(source, "effects", t), &c);
    }
  }

  if (Section s = options.test_table ? section("test") : Section(source, "test", nullptr, nullptr);
      s.present()) {
    const std::optional<std::string> drive = s.optional_string("drive");
    if (!drive) fail(fmt::format("{}: missing (required key)", s.where("drive")));
    if (*drive == "sine" && !strict) {
      s.allow({"drive", "note", "amplitude", "frequency", "cycles"}, " for drive = \"sine\"");
      c.drive.kind = DriveKind::kSine;
      c.drive.sine.amplitude = s.ranged_number("amplitude");
      c.drive.sine.frequency = s.ranged_number("frequency");
      c.drive.sine.cycles = read_cycles(s);
    } else if (*drive == "triangle" && !strict) {
      s.allow({"drive", "note", "amplitude", "speed", "cycles"}, " for drive = \"triangle\"");
      c.drive.kind = DriveKind::kTriangle;
      c.drive.triangle.amplitude = s.ranged_number("amplitude");
      c.drive.triangle.speed = s.ranged_number("speed");
      c.drive.triangle.cycles = read_cycles(s);
    } else if (*drive == "impact" && !strict) {
      s.allow({"drive", "note", "mass", "speed", "max_time"}, " for drive = \"impact\"");
      c.drive.kind = DriveKind::kImpact;
      c.drive.impact.mass = s.ranged_number("mass");
      c.drive.impact.speed = s.ranged_number("speed");
      if (auto t = s.optional_number("max_time"))
        c.drive.impact.max_time = s.ranged("max_time", *t);
    } else if (*drive == "kinematic") {
      if (strict) {
        s.allow({"drive", "note", "acquisition"},
                " in a recording (z(t) is the csv beside the toml)");
      } else {
        s.allow({"drive", "note", "recording", "acquisition"}, " for drive = \"kinematic\"");
      }
      c.acquisition = s.optional_string("acquisition").value_or("");
      fs::path csv = fs::path(source).stem();
      csv += ".csv";
      if (auto r = s.optional_string("recording")) {
        if (r->empty()) fail(fmt::format("{} = \"\": must name a csv file", s.at("recording")));
        csv = *r;
      }
      if (csv.is_relative()) csv = fs::path(base_dir.empty() ? "." : base_dir) / csv;
      if (!strict) {
        // A recording's own csv is read by load_recording (once); a kinematic config reads it.
        Recording table;
        try {
          parse_recording_csv(read_input_file(csv.string(), kDriveRecording), csv.string(), &table);
        } catch (const InputError& e) {
          fail(fmt::format("{}: {}", s.where("drive = \"kinematic\""), e.what()));
        }
        c.drive.table.t = std::move(table.t);
        c.drive.table.z = std::move(table.z);
        for (const std::string& w : table.warnings) c.warnings.push_back(w);
      }
      c.drive.kind = DriveKind::kTable;
      c.drive.table.source = csv.string();
    } else if (strict) {
      fail(
          fmt::format("{} = \"{}\": must be \"kinematic\" in a recording (z(t) comes from the csv)",
                      s.at("drive"), *drive));
    } else {
      kDriveNames.parse(*drive, s.at("drive"));  // an unknown name: its InputError
      PAA_CHECK(false, "every drive name has its branch above");
    }
    c.note = s.optional_string("note").value_or("");
  }

  // The rules between keys (core/parameters.h), named where the key is in the file.
  PhysicsCheck cross;
  check_cross_rules(c, &cross);
  if (!cross.errors.empty()) {
    const PhysicsIssue& e = cross.errors.front();
    fail(fmt::format("{} = {}: {}", toml_position(root, source, e.key), num(e.value), e.rule));
  }
  for (const PhysicsIssue& w : cross.warnings) {
    c.warnings.push_back(
        fmt::format("{} = {}: {}", toml_position(root, source, w.key), num(w.value), w.rule));
  }
  // The per-key rules above imply the device rules; this only guards against them drifting.
  if (std::string broken = validate(c.device); !broken.empty()) {
    fail(fmt::format("{}: device: {}", source, broken));
  }
  return c;
}

}  // namespace

Config default_config() {
  Config c;
  c.initial = InitialState{0.5e6, 0.5e6, 292.0, 292.0};
  c.controller.force_ref = 600.0;
  c.controller.hysteresis = 10.0;
  c.controller.sample_period = 0.0;
  c.controller.delay = 0.0;
  c.drive.kind = DriveKind::kImpact;
  c.drive.impact.mass = 5.0;
  c.drive.impact.speed = 5.0;
  c.source = "<built-in default>";
  return c;
}

Config parse_config(std::string_view toml_text, const std::string& source,
                    const std::string& base_dir, const Overrides& overrides) {
  toml::table root = parse_toml(toml_text, source, TomlSyntax::kScalars);
  apply_overrides(root, overrides, source);
  Config c = parse_tables(root, source, base_dir, /*strict=*/false, {});
  c.source_hash = text_hash(toml_text);
  for (const Override& o : overrides) c.overrides.push_back(o.text);
  if (root.empty()) {
    c.warnings.push_back(source +
                         ": no table at all (an empty file?): every value is the built-in default "
                         "(the paper's device, impact M = 5 kg at 5 m/s)");
  }
  return c;
}

Config parse_config_strict(std::string_view toml_text, const std::string& source,
                           const std::string& base_dir, const Overrides& overrides) {
  toml::table root = parse_toml(toml_text, source, TomlSyntax::kScalars);
  apply_overrides(root, overrides, source);
  Config c = parse_tables(root, source, base_dir, /*strict=*/true, {});
  for (const Override& o : overrides) c.overrides.push_back(o.text);
  return c;
}

Config parse_config_table(const toml::table& root, const std::string& source,
                          const std::string& base_dir, const ConfigTableOptions& options) {
  return parse_tables(root, source, base_dir, /*strict=*/false, options);
}

Config load_config(const std::string& path, const Overrides& overrides) {
  const fs::path p(path);
  const std::string text = read_input_file(path, kConfigFile);
  const fs::path dir = p.parent_path();
  return parse_config(text, path, dir.empty() ? "." : dir.string(), overrides);
}

Config load_config_or_default(const std::string& path, const Overrides& overrides) {
  if (!path.empty()) return load_config(path, overrides);
  if (overrides.empty()) return default_config();
  Config c = parse_config(to_toml(default_config()), "<built-in default>", ".", overrides);
  c.source_hash.clear();  // not a file
  return c;
}

std::string to_toml(const Config& config, const std::string& recording_path) {
  const Device& d = config.device;
  const Geometry& g = d.geometry;
  std::string out;
  auto line = [&out](std::string_view key, const std::string& value) {
    out += fmt::format("{} = {}\n", key, value);
  };
  auto real = [&](std::string_view key, double v) { line(key, toml_float(v)); };

  out += "[device]\n";
  real("bore", g.bore);
  real("piston_area", g.piston_area);
  real("rod_area", g.rod_area);
  real("volume_C0", g.volume_C0);
  real("volume_D0", g.volume_D0);
  real("stroke", g.stroke);
  real("valve_area", d.valve_area);
  real("discharge_coefficient", d.discharge_coefficient);
  real("friction", d.friction);
  real("heat_transfer_coefficient", d.heat_transfer_coefficient);

  out += "\n[gas]\n";
  real("R", d.gas.R);
  real("cv", d.gas.cv);
  real("cp", d.gas.cp);
  real("kappa", d.gas.kappa);

  out += "\n[ambient]\n";
  real("pressure", d.ambient.pressure);
  real("temperature", d.ambient.temperature);

  const InitialState& init = config.initial;
  out += "\n[initial]\n";
  real("pressure", init.pressure_C);
  real("temperature", init.temperature_C);
  if (init.pressure_D != init.pressure_C) real("pressure_D", init.pressure_D);
  if (init.temperature_D != init.temperature_C) real("temperature_D", init.temperature_D);

  out += "\n[controller]\n";
  real("force_ref", config.controller.force_ref);
  real("hysteresis", config.controller.hysteresis);
  real("sample_period", config.controller.sample_period);
  real("delay", config.controller.delay);
  // Written only when set: files of the relay without a dwell stay as they were.
  if (config.controller.min_dwell > 0) real("min_dwell", config.controller.min_dwell);
  if (config.controller.speed_error != 0) real("speed_error", config.controller.speed_error);
  if (!config.controller.schedule_speed.empty()) {
    out +=
        "\n[controller.force_ref_schedule]  # measured impact speed [m/s] = F_ref [N], linear "
        "between, clamped\n";
    for (size_t i = 0; i < config.controller.schedule_speed.size(); ++i) {
      out += fmt::format("\"{}\" = {}\n", toml_float(config.controller.schedule_speed[i]),
                         toml_float(config.controller.schedule_force_ref[i]));
    }
  }

  for (int e = 0; e < kEffectCount; ++e) {
    if (!config.effects.given(e)) continue;  // an effect that is off but given round-trips too
    out += fmt::format("\n[effects.{}]\n", kEffects[e].id);
    const ParameterSpan span = effect_parameters(e);
    for (int i = span.first; i < span.first + span.count; ++i)
      real(kEffectParameters[i].name, config.effects[i]);
  }

  out += "\n[test]\n";
  const DriveSpec& drive = config.drive;
  line("drive", toml_string(drive_name(drive.kind)));
  switch (drive.kind) {
    case DriveKind::kSine:
      real("amplitude", drive.sine.amplitude);
      real("frequency", drive.sine.frequency);
      line("cycles", fmt::format("{}", drive.sine.cycles));
      break;
    case DriveKind::kTriangle:
      real("amplitude", drive.triangle.amplitude);
      real("speed", drive.triangle.speed);
      line("cycles", fmt::format("{}", drive.triangle.cycles));
      break;
    case DriveKind::kImpact:
      real("mass", drive.impact.mass);
      real("speed", drive.impact.speed);
      real("max_time", drive.impact.max_time);
      break;
    case DriveKind::kTable:
      if (!recording_path.empty()) line("recording", toml_string(recording_path));
      break;
  }
  line("note", toml_string(config.note));
  if (!config.acquisition.empty()) line("acquisition", toml_string(config.acquisition));
  return out;
}

}  // namespace paa
