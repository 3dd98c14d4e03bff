// config.cpp: TOML -> Config, checked key by key (config.h states the rules).
#include "core/config.h"

#include <fmt/format.h>
#include <toml++/toml.h>

#include <cmath>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <initializer_list>
#include <numbers>
#include <optional>
#include <vector>

#include "core/parameters.h"
#include "core/recording.h"
#include "core/toml_support.h"

namespace paa {
namespace {

namespace fs = std::filesystem;

constexpr std::int64_t kMaxCycles = 100000;           // bound on a requested job
constexpr std::uintmax_t kMaxFileBytes = 1ull << 30;  // 1 GiB: refuse anything larger

[[noreturn]] void fail(const std::string& message) { throw ConfigError(message); }

// Shortest text that reads back to the same double.
std::string num(double x) { return fmt::format("{}", x); }

const char* type_name(const toml::node& node) { return toml_type_name(node); }

std::string join_all(const std::vector<std::string>& names) {
  std::string out;
  for (const std::string& n : names) out += (out.empty() ? "" : ", ") + n;
  return out;
}

std::string join(std::initializer_list<std::string_view> names) {
  std::string out;
  for (std::string_view n : names) {
    if (!out.empty()) out += ", ";
    out += n;
  }
  return out;
}

// One [table] of the file: typed, checked access to its keys with messages that name
// "<file>:<line>:<column>: [table] key" (the line and column of the value where the key is in
// the file, so that a study or problem file's config tables are named where they are).
class Section {
 public:
  Section(const std::string& source, std::string_view name, const toml::table* table,
          std::vector<std::string>* warnings)
      : source_(source), name_(name), table_(table), warnings_(warnings) {}

  bool present() const { return table_ != nullptr; }

  std::string where(std::string_view key) const {
    return fmt::format("{}: [{}] {}", source_, name_, key);
  }

  // As where(), with the value's line and column when the key is in the file.
  std::string at(std::string_view key) const {
    const toml::node* node = table_ ? table_->get(key) : nullptr;
    if (node == nullptr || !node->source().begin) return where(key);
    return fmt::format("{}:{}:{}: [{}] {}", source_, node->source().begin.line,
                       node->source().begin.column, name_, key);
  }

  // Every key of the table must be one of `allowed`.
  void allow(std::initializer_list<std::string_view> allowed, std::string_view context = "") {
    for (auto&& [key, node] : *table_) {
      bool known = false;
      for (std::string_view a : allowed) known = known || key.str() == a;
      if (!known) {
        fail(fmt::format("{}: unknown key{} (allowed: {})", at(key.str()), context, join(allowed)));
      }
    }
  }

  std::optional<double> optional_number(std::string_view key) const {
    const toml::node* node = table_->get(key);
    if (node == nullptr) return std::nullopt;
    double value = 0.0;
    if (auto i = node->as_integer()) {
      value = static_cast<double>(i->get());
    } else if (auto f = node->as_floating_point()) {
      value = f->get();
    } else {
      fail(fmt::format("{}: must be a number, got {}", at(key), type_name(*node)));
    }
    if (!std::isfinite(value)) fail(fmt::format("{} = {}: must be finite", at(key), value));
    return value;
  }

  double number(std::string_view key) const {
    std::optional<double> v = optional_number(key);
    if (!v) fail(fmt::format("{}: missing (required key)", where(key)));
    return *v;
  }

  std::int64_t integer(std::string_view key) const {
    const toml::node* node = table_->get(key);
    if (node == nullptr) fail(fmt::format("{}: missing (required key)", where(key)));
    auto i = node->as_integer();
    if (!i) fail(fmt::format("{}: must be an integer, got {}", at(key), type_name(*node)));
    return i->get();
  }

  std::optional<std::string> optional_string(std::string_view key) const {
    const toml::node* node = table_->get(key);
    if (node == nullptr) return std::nullopt;
    auto s = node->as_string();
    if (!s) fail(fmt::format("{}: must be a string, got {}", at(key), type_name(*node)));
    return s->get();
  }

  std::string string(std::string_view key) const {
    std::optional<std::string> s = optional_string(key);
    if (!s) fail(fmt::format("{}: missing (required key)", where(key)));
    return *s;
  }

  // The registry's ranges (core/parameters.h) for [name] key: an error outside the physical
  // range, a warning (kept in the Config) outside the plausible one.
  double ranged(std::string_view key, double v) const {
    const ParameterSpec* spec = find_parameter(fmt::format("{}.{}", name_, key));
    if (spec == nullptr) throw std::logic_error("config: a key without a registry entry");
    if (std::string rule = physical_rule(*spec, v); !rule.empty()) {
      fail(fmt::format("{} = {}: {}", at(key), num(v), rule));
    }
    if (std::string why = plausibility_warning(*spec, v); !why.empty()) {
      warnings_->push_back(fmt::format("{} = {}: {}", at(key), num(v), why));
    }
    return v;
  }
  double ranged_number(std::string_view key) const { return ranged(key, number(key)); }

 private:
  const std::string& source_;
  std::string name_;
  const toml::table* table_;
  std::vector<std::string>* warnings_;
};

std::string read_file(const fs::path& path, const std::string& what) {
  std::error_code ec;
  if (!fs::exists(path, ec)) fail(fmt::format("{}: {} does not exist", path.string(), what));
  if (!fs::is_regular_file(path, ec)) {
    fail(fmt::format("{}: {} is not a regular file", path.string(), what));
  }
  // The size first: a huge (or sparse) file is refused before a byte of it is read.
  if (const std::uintmax_t size = fs::file_size(path, ec); !ec && size > kMaxFileBytes) {
    fail(fmt::format("{}: {} is {} bytes, larger than {} bytes", path.string(), what, size,
                     kMaxFileBytes));
  }
  std::ifstream in(path, std::ios::binary);
  if (!in) fail(fmt::format("{}: cannot open {}", path.string(), what));
  std::string text;
  char buffer[1 << 16];
  while (in.read(buffer, sizeof buffer) || in.gcount() > 0) {
    text.append(buffer, static_cast<size_t>(in.gcount()));
    if (text.size() > kMaxFileBytes) {
      fail(fmt::format("{}: {} larger than {} bytes", path.string(), what, kMaxFileBytes));
    }
  }
  if (in.bad()) fail(fmt::format("{}: cannot read {}", path.string(), what));
  return text;
}

bool is_bare_key_char(char c) {
  return (c >= 'A' && c <= 'Z') || (c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') || c == '_' ||
         c == '-';
}

// Guards against three toml++ 3.3.0 bugs that fuzzing found (libtomlplusplus-dev 3.3.0):
// - a table header whose key starts with a character that cannot start a key ("[[[a]]]", "[[=",
//   "[\x7f") trips an assertion (aborts where assertions are on; fixed upstream by
//   marzer/tomlplusplus PR #301; the release library reports a parse error);
// - a non-ASCII character where the parser tests for whitespace (right after a bare key or a
//   value, or after a backslash in a multi-line basic string, including the first character
//   after a line-ending backslash) reaches TOML_UNREACHABLE in is_non_ascii_horizontal_whitespace:
//   undefined behaviour.
// - an array whose closing bracket is wrong ("a = [}") trips an assertion in parse_value.
// This scan follows strings and comments as TOML 1.0 does and reports those cases as syntax
// errors before toml++ sees the text. Non-ASCII text is still fine in strings and comments.
// Valid TOML refused: arrays and inline tables (no key of this format takes one), and a
// line-ending backslash followed by a non-ASCII character; each message says so.
void prescan_toml(std::string_view s, const std::string& source, bool allow_arrays) {
  const size_t n = s.size();
  // A UTF-8 byte order mark (Windows editors write one) starts the file: skipped, as toml++ does.
  size_t i = s.rfind("\xEF\xBB\xBF", 0) == 0 ? 3 : 0, line = 1, line_start = i;
  bool statement_start = true;  // at the start of a line outside any value
  std::string brackets;         // open arrays and inline tables (allow_arrays only)
  bool in_header = false;
  bool in_value = false;  // after the '=' of a key-value line
  char prev = '\n';       // the last character outside strings, comments and blanks
  auto error = [&](size_t at, std::string_view what) {
    fail(fmt::format("{}:{}:{}: TOML syntax error: {}", source, line, at - line_start + 1, what));
  };
  auto newline = [&](size_t at) {
    ++line;
    line_start = at + 1;
  };
  auto skip_string = [&] {
    const char q = s[i];
    const bool multi = i + 2 < n && s[i + 1] == q && s[i + 2] == q;
    i += multi ? 3 : 1;
    while (i < n) {
      const char c = s[i];
      if (c == '\\' && q == '"') {
        if (!multi) {
          i += 2;
          continue;
        }
        size_t j = i + 1;
        if (j < n && static_cast<unsigned char>(s[j]) >= 0x80) {
          error(j, "invalid escape sequence in a string");
        }
        if (j < n && (s[j] == ' ' || s[j] == '\t' || s[j] == '\r' || s[j] == '\n')) {
          // A line-ending backslash: toml++ skips the whitespace that follows.
          while (j < n && (s[j] == ' ' || s[j] == '\t' || s[j] == '\r' || s[j] == '\n')) {
            if (s[j] == '\n') newline(j);
            ++j;
          }
          if (j < n && static_cast<unsigned char>(s[j]) >= 0x80) {
            error(j,
                  "a non-ASCII character right after a line-ending backslash is not supported "
                  "(toml++ 3.3 bug): put it on the backslash's line or escape it");
          }
          i = j;
          continue;
        }
        i += 2;
      } else if (c == q && (!multi || (i + 2 < n && s[i + 1] == q && s[i + 2] == q))) {
        i += multi ? 3 : 1;
        for (int extra = 0; multi && extra < 2 && i < n && s[i] == q; ++extra) ++i;
        return;
      } else if (c == '\n') {
        if (!multi) return;  // unterminated: toml++ reports it
        newline(i);
        ++i;
      } else {
        ++i;
      }
    }
  };
  while (i < n) {
    const char c = s[i];
    if (c == '\n') {
      newline(i);
      ++i;
      in_header = false;
      in_value = false;
      statement_start = true;
      continue;
    }
    if (c == ' ' || c == '\t' || c == '\r') {
      ++i;
      continue;
    }
    if (c == '#') {
      while (i < n && s[i] != '\n') ++i;
      continue;
    }
    if (static_cast<unsigned char>(c) >= 0x80) {
      error(i, "non-ASCII character outside a string or comment");
    }
    if (statement_start && c == '[') {
      size_t j = i + 1;
      while (j < n && (s[j] == ' ' || s[j] == '\t')) ++j;
      if (j == i + 1 && j < n && s[j] == '[') {
        ++j;
        while (j < n && (s[j] == ' ' || s[j] == '\t')) ++j;
      }
      if (j < n && !(is_bare_key_char(s[j]) || s[j] == '"' || s[j] == '\'' || s[j] == ']')) {
        error(j, "a table header must start with a key");
      }
      statement_start = false;
      in_header = true;
      prev = '[';
      i = j;
      continue;
    }
    // A quote opens a string only where a key or a value starts; elsewhere (e.g. "60e'x") it
    // is part of a malformed token that toml++ reads on, character by character.
    const bool token_start =
        statement_start || prev == '=' || (!in_value && (prev == '.' || prev == '[')) ||
        (allow_arrays && in_value && (prev == '[' || prev == ',' || prev == '{'));
    statement_start = false;
    if ((c == '"' || c == '\'') && token_start) {
      skip_string();
      prev = '"';
      continue;
    }
    prev = c;
    if (c == '=' && !in_header) in_value = true;
    if (!in_header && (c == '[' || c == '{')) {
      // toml++ 3.3.0 asserts on malformed ones ("[}"): where arrays are allowed, every
      // bracket must close with its own kind.
      if (!allow_arrays) error(i, "an array or inline table: no key of this format takes one");
      brackets.push_back(c);
    } else if (!in_header && allow_arrays && (c == ']' || c == '}')) {
      if (brackets.empty() || brackets.back() != (c == ']' ? '[' : '{'))
        error(i, "a bracket that closes nothing, or the wrong kind of bracket");
      brackets.pop_back();
    }
    ++i;
  }
}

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
}

int read_cycles(const Section& s) {
  const std::int64_t n = s.integer("cycles");
  if (n < 1 || n > kMaxCycles) {
    fail(fmt::format("{} = {}: must be an integer in [1, {}]", s.at("cycles"), n, kMaxCycles));
  }
  return static_cast<int>(n);
}

// Where a key of a cross-key rule is in the file ("file:line:col: [table] key", or the table's
// name without a position when the key kept its default).
std::string located(const toml::table& root, const std::string& source, const std::string& key) {
  const toml::node* node = root.at_path(key).node();
  if (node == nullptr || !node->source().begin)
    return fmt::format("{}: {}", source, key_where(key));
  return fmt::format("{}:{}:{}: {}", source, node->source().begin.line, node->source().begin.column,
                     key_where(key));
}

Config parse_tables(const toml::table& root, const std::string& source, const std::string& base_dir,
                    bool strict, const ConfigTableOptions& options) {
  std::vector<std::string> tables = {"device", "gas", "ambient", "initial", "controller"};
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
      fail(fmt::format("{}: {}: must be a table, got {}", source, key.str(), type_name(node)));
    }
  }
  Config c = default_config();
  c.source = source;
  auto section = [&](std::string_view name) {
    const toml::table* t = root.get_as<toml::table>(name);
    if (t == nullptr && strict) {
      fail(fmt::format("{}: [{}]: missing table (required in a recording)", source, name));
    }
    return Section(source, name, t, &c.warnings);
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
    s.allow({"force_ref", "hysteresis", "sample_period", "delay"});
    read_controller(s, &c.controller);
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
        s.allow({"drive", "note"}, " in a recording (z(t) is the csv beside the toml)");
      } else {
        s.allow({"drive", "note", "recording"}, " for drive = \"kinematic\"");
      }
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
          parse_recording_csv(read_file(csv, "the kinematic drive's recording"), csv.string(),
                              &table);
        } catch (const RecordingError& e) {
          fail(fmt::format("{}: {}", s.where("drive = \"kinematic\""), e.what()));
        } catch (const ConfigError& e) {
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
      fail(
          fmt::format("{} = \"{}\": must be one of \"sine\", \"triangle\", \"impact\", "
                      "\"kinematic\"",
                      s.at("drive"), *drive));
    }
    c.note = s.optional_string("note").value_or("");
  }

  // The rules between keys (core/parameters.h), named where the key is in the file.
  PhysicsCheck cross;
  check_cross_rules(c, &cross);
  if (!cross.errors.empty()) {
    const PhysicsIssue& e = cross.errors.front();
    fail(fmt::format("{} = {}: {}", located(root, source, e.key), num(e.value), e.rule));
  }
  for (const PhysicsIssue& w : cross.warnings) {
    c.warnings.push_back(
        fmt::format("{} = {}: {}", located(root, source, w.key), num(w.value), w.rule));
  }
  // The per-key rules above imply the device rules; this only guards against them drifting.
  if (std::string broken = validate(c.device); !broken.empty()) {
    fail(fmt::format("{}: device: {}", source, broken));
  }
  return c;
}

toml::table parse_text(std::string_view toml_text, const std::string& source) {
  prescan_toml(toml_text, source, false);
  try {
    return toml::parse(toml_text, source);
  } catch (const toml::parse_error& e) {
    fail(fmt::format("{}:{}:{}: TOML syntax error: {}", source, e.source().begin.line,
                     e.source().begin.column, e.description()));
  }
}

// TOML basic string with the escapes the spec requires.
std::string toml_string(std::string_view s) {
  std::string out = "\"";
  for (char ch : s) {
    const auto u = static_cast<unsigned char>(ch);
    if (ch == '"') {
      out += "\\\"";
    } else if (ch == '\\') {
      out += "\\\\";
    } else if (ch == '\n') {
      out += "\\n";
    } else if (ch == '\t') {
      out += "\\t";
    } else if (u < 0x20 || u == 0x7f) {
      out += fmt::format("\\u{:04X}", u);
    } else {
      out += ch;
    }
  }
  return out + "\"";
}

// A TOML float that reads back to exactly x (shortest round-trip digits, always a float).
std::string toml_float(double x) {
  if (std::isnan(x)) return "nan";
  if (std::isinf(x)) return x > 0 ? "inf" : "-inf";
  std::string s = fmt::format("{}", x);
  if (s.find_first_of(".e") == std::string::npos) s += ".0";
  return s;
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
                    const std::string& base_dir) {
  const toml::table root = parse_text(toml_text, source);
  Config c = parse_tables(root, source, base_dir, /*strict=*/false, {});
  if (root.empty()) {
    c.warnings.push_back(source +
                         ": no table at all (an empty file?): every value is the built-in default "
                         "(the paper's device, impact M = 5 kg at 5 m/s)");
  }
  return c;
}

Config parse_config_strict(std::string_view toml_text, const std::string& source,
                           const std::string& base_dir) {
  return parse_tables(parse_text(toml_text, source), source, base_dir, /*strict=*/true, {});
}

Config parse_config_table(const toml::table& root, const std::string& source,
                          const std::string& base_dir, const ConfigTableOptions& options) {
  return parse_tables(root, source, base_dir, /*strict=*/false, options);
}

Config load_config(const std::string& path) {
  const fs::path p(path);
  const std::string text = read_file(p, "the configuration file");
  const fs::path dir = p.parent_path();
  return parse_config(text, path, dir.empty() ? "." : dir.string());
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

  out += "\n[test]\n";
  const DriveSpec& drive = config.drive;
  switch (drive.kind) {
    case DriveKind::kSine:
      line("drive", toml_string("sine"));
      real("amplitude", drive.sine.amplitude);
      real("frequency", drive.sine.frequency);
      line("cycles", fmt::format("{}", drive.sine.cycles));
      break;
    case DriveKind::kTriangle:
      line("drive", toml_string("triangle"));
      real("amplitude", drive.triangle.amplitude);
      real("speed", drive.triangle.speed);
      line("cycles", fmt::format("{}", drive.triangle.cycles));
      break;
    case DriveKind::kImpact:
      line("drive", toml_string("impact"));
      real("mass", drive.impact.mass);
      real("speed", drive.impact.speed);
      real("max_time", drive.impact.max_time);
      break;
    case DriveKind::kTable:
      line("drive", toml_string("kinematic"));
      if (!recording_path.empty()) line("recording", toml_string(recording_path));
      break;
  }
  line("note", toml_string(config.note));
  return out;
}

void check_toml_text(std::string_view toml_text, const std::string& source) {
  prescan_toml(toml_text, source, true);
}

}  // namespace paa
