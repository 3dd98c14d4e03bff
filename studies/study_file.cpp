#include "studies/study_file.h"

#include <fmt/format.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <exception>
#include <mutex>
#include <sstream>
#include <thread>

#include "core/device.h"
#include "studies/io.h"

namespace paa {

namespace {
const std::vector<std::string> kConfigTables = {"device",  "gas",        "ambient",
                                                "initial", "controller", "test"};

std::string join(const std::vector<std::string>& v) {
  std::string s;
  for (const auto& x : v) s += (s.empty() ? "" : ", ") + x;
  return s;
}
}  // namespace

StudyFile parse_study(const std::string& text, const std::string& source,
                      const std::vector<std::string>& study_tables) {
  try {
    check_toml_text(text, source);
  } catch (const ConfigError& e) {
    throw StudyError(e.what());
  }
  toml::table root;
  try {
    root = toml::parse(text, source);
  } catch (const toml::parse_error& e) {
    throw StudyError(fmt::format("{}:{}:{}: TOML syntax error: {}", source, e.source().begin.line,
                                 e.source().begin.column, e.description()));
  }
  StudyFile f;
  f.path = source;
  f.text = text;
  toml::table config_tables;
  for (auto&& [key, node] : root) {
    const std::string k(key.str());
    bool is_config = false, is_study = false;
    for (const auto& t : kConfigTables) is_config = is_config || k == t;
    for (const auto& t : study_tables) is_study = is_study || k == t;
    if (is_config) {
      config_tables.insert(k, node);
    } else if (is_study) {
      if (!node.is_table()) {
        throw StudyError(fmt::format("{}: {}: must be a table", source, k));
      }
      f.study.insert(k, node);
    } else {
      std::vector<std::string> all = kConfigTables;
      all.insert(all.end(), study_tables.begin(), study_tables.end());
      throw StudyError(fmt::format("{}: [{}]: unknown table for this study (allowed: {})", source,
                                   k, join(all)));
    }
  }
  // The config tables go to parse_config as TOML text: every rule of config.h applies.
  std::ostringstream os;
  os << config_tables;
  const std::string dir = [&] {
    const auto slash = source.find_last_of('/');
    return slash == std::string::npos ? std::string(".") : source.substr(0, slash);
  }();
  f.config = parse_config(os.str(), source, dir);
  return f;
}

StudyFile read_study(const std::string& path, const std::vector<std::string>& study_tables) {
  std::string text;
  try {
    text = read_file(path);
  } catch (const std::exception& e) {
    throw StudyError(fmt::format("{}: cannot read the study file ({})", path, e.what()));
  }
  return parse_study(text, path, study_tables);
}

StudyTable::StudyTable(std::string source, std::string name, const toml::table* table)
    : source_(std::move(source)), name_(std::move(name)), table_(table) {}

std::string StudyTable::where(const std::string& key) const {
  return fmt::format("{}: [{}] {}", source_, name_, key);
}

void StudyTable::fail(const std::string& key, const std::string& rule) const {
  throw StudyError(fmt::format("{}: {}", where(key), rule));
}

void StudyTable::allow(const std::vector<std::string>& keys) const {
  if (!table_) return;
  for (auto&& [key, node] : *table_) {
    bool ok = false;
    for (const auto& k : keys) ok = ok || key.str() == k;
    if (!ok) fail(std::string(key.str()), "unknown key (allowed: " + join(keys) + ")");
  }
}

bool StudyTable::has(const std::string& key) const { return table_ && table_->get(key) != nullptr; }

namespace {
std::optional<double> as_number(const toml::node& n) {
  if (auto i = n.as_integer()) return static_cast<double>(i->get());
  if (auto f = n.as_floating_point()) return f->get();
  return std::nullopt;
}
}  // namespace

double StudyTable::number(const std::string& key) const {
  if (!has(key)) fail(key, "missing (required key)");
  auto v = as_number(*table_->get(key));
  if (!v) fail(key, "must be a number");
  if (!std::isfinite(*v)) fail(key, "must be finite");
  return *v;
}

double StudyTable::number_or(const std::string& key, double fallback) const {
  return has(key) ? number(key) : fallback;
}

int64_t StudyTable::integer_or(const std::string& key, int64_t fallback, int64_t min,
                               int64_t max) const {
  if (!has(key)) return fallback;
  auto i = table_->get(key)->as_integer();
  if (!i) fail(key, "must be an integer");
  const int64_t v = i->get();
  if (v < min || v > max) fail(key, fmt::format("= {}: must be in [{}, {}]", v, min, max));
  return v;
}

std::string StudyTable::string_or(const std::string& key, const std::string& fallback) const {
  if (!has(key)) return fallback;
  auto s = table_->get(key)->as_string();
  if (!s) fail(key, "must be a string");
  return s->get();
}

std::vector<double> StudyTable::numbers(const std::string& key) const {
  if (!has(key)) fail(key, "missing (required key)");
  auto a = table_->get(key)->as_array();
  if (!a) fail(key, "must be an array of numbers");
  std::vector<double> v;
  for (auto&& n : *a) {
    auto x = as_number(n);
    if (!x || !std::isfinite(*x)) fail(key, "must be an array of finite numbers");
    v.push_back(*x);
  }
  if (v.empty()) fail(key, "must not be empty");
  return v;
}

const toml::table* StudyTable::subtable(const std::string& key) const {
  if (!has(key)) return nullptr;
  auto t = table_->get(key)->as_table();
  if (!t) fail(key, "must be a table");
  return t;
}

const toml::array* StudyTable::array_of_tables(const std::string& key) const {
  if (!has(key)) return nullptr;
  auto a = table_->get(key)->as_array();
  if (!a || !a->is_array_of_tables()) fail(key, "must be an array of tables ([[...]])");
  return a;
}

const std::vector<std::string>& parameter_names() {
  static const std::vector<std::string> names = {"device.bore",
                                                 "device.rod_area",
                                                 "device.volume_C0",
                                                 "device.volume_D0",
                                                 "device.stroke",
                                                 "device.valve_area",
                                                 "device.discharge_coefficient",
                                                 "device.friction",
                                                 "device.heat_transfer_coefficient",
                                                 "initial.pressure",
                                                 "initial.pressure_C",
                                                 "initial.pressure_D",
                                                 "initial.temperature",
                                                 "controller.force_ref",
                                                 "controller.hysteresis",
                                                 "controller.sample_period",
                                                 "controller.delay",
                                                 "test.mass",
                                                 "test.speed",
                                                 "test.amplitude",
                                                 "test.frequency"};
  return names;
}

namespace {
double* parameter_slot(Config* c, const std::string& name, bool* both) {
  Device& d = c->device;
  *both = false;
  if (name == "device.bore") return &d.geometry.bore;
  if (name == "device.rod_area") return &d.geometry.rod_area;
  if (name == "device.volume_C0") return &d.geometry.volume_C0;
  if (name == "device.volume_D0") return &d.geometry.volume_D0;
  if (name == "device.stroke") return &d.geometry.stroke;
  if (name == "device.valve_area") return &d.valve_area;
  if (name == "device.discharge_coefficient") return &d.discharge_coefficient;
  if (name == "device.friction") return &d.friction;
  if (name == "device.heat_transfer_coefficient") return &d.heat_transfer_coefficient;
  if (name == "initial.pressure") return *both = true, &c->initial.pressure_C;
  if (name == "initial.pressure_C") return &c->initial.pressure_C;
  if (name == "initial.pressure_D") return &c->initial.pressure_D;
  if (name == "initial.temperature") return *both = true, &c->initial.temperature_C;
  if (name == "controller.force_ref") return &c->controller.force_ref;
  if (name == "controller.hysteresis") return &c->controller.hysteresis;
  if (name == "controller.sample_period") return &c->controller.sample_period;
  if (name == "controller.delay") return &c->controller.delay;
  const DriveKind k = c->drive.kind;
  if (name == "test.mass" || name == "test.speed") {
    if (k == DriveKind::kImpact) {
      return name == "test.mass" ? &c->drive.impact.mass : &c->drive.impact.speed;
    }
    if (name == "test.speed" && k == DriveKind::kTriangle) return &c->drive.triangle.speed;
    throw StudyError("parameter " + name + " needs [test] drive = \"impact\"" +
                     (name == "test.speed" ? " or \"triangle\"" : ""));
  }
  if (name == "test.amplitude") {
    if (k == DriveKind::kSine) return &c->drive.sine.amplitude;
    if (k == DriveKind::kTriangle) return &c->drive.triangle.amplitude;
    throw StudyError("parameter test.amplitude needs [test] drive = \"sine\" or \"triangle\"");
  }
  if (name == "test.frequency") {
    if (k == DriveKind::kSine) return &c->drive.sine.frequency;
    throw StudyError("parameter test.frequency needs [test] drive = \"sine\"");
  }
  throw StudyError("unknown parameter \"" + name + "\" (known: " + join(parameter_names()) + ")");
}
}  // namespace

void apply_parameter(Config* c, const std::string& name, double value) {
  bool both = false;
  double* slot = parameter_slot(c, name, &both);
  *slot = value;
  if (both && name == "initial.pressure") c->initial.pressure_D = value;
  if (both && name == "initial.temperature") c->initial.temperature_D = value;
  // The piston area follows the bore (config.h default pi D^2 / 4) when the bore is swept.
  if (name == "device.bore") c->device.geometry.piston_area = 0.25 * M_PI * value * value;
}

double get_parameter(const Config& config, const std::string& name) {
  Config c = config;
  bool both = false;
  return *parameter_slot(&c, name, &both);
}

std::string parameter_unit(const std::string& n) {
  if (n == "device.bore" || n == "device.stroke" || n == "test.amplitude") return "m";
  if (n == "device.rod_area" || n == "device.valve_area") return "m^2";
  if (n == "device.volume_C0" || n == "device.volume_D0") return "m^3";
  if (n == "device.discharge_coefficient") return "-";
  if (n == "device.friction" || n == "controller.force_ref" || n == "controller.hysteresis") {
    return "N";
  }
  if (n == "device.heat_transfer_coefficient") return "W/(m^2 K)";
  if (n.rfind("initial.pressure", 0) == 0) return "Pa";
  if (n == "initial.temperature") return "K";
  if (n == "controller.sample_period" || n == "controller.delay") return "s";
  if (n == "test.mass") return "kg";
  if (n == "test.speed") return "m/s";
  if (n == "test.frequency") return "Hz";
  return "SI";
}

std::string check_config(const Config& c) {
  if (std::string broken = validate(c.device); !broken.empty()) return broken;
  const InitialState& i = c.initial;
  if (!(i.pressure_C > 0 && i.pressure_D > 0)) return "initial pressures must be > 0";
  if (!(i.temperature_C > 0 && i.temperature_D > 0)) return "initial temperatures must be > 0";
  const Controller& k = c.controller;
  if (!(k.force_ref >= 0 && k.hysteresis >= 0 && k.sample_period >= 0 && k.delay >= 0)) {
    return "force_ref, hysteresis, sample_period, delay must be >= 0";
  }
  if (k.sample_period == 0 && c.device.valve_area > 0 && !(k.hysteresis > 0)) {
    return "hysteresis must be > 0 for an ideal relay on an open-able valve";
  }
  const double s = c.device.geometry.stroke;
  switch (c.drive.kind) {
    case DriveKind::kImpact:
      if (!(c.drive.impact.mass > 0 && c.drive.impact.speed > 0)) return "mass, speed must be > 0";
      break;
    case DriveKind::kSine:
      if (!(c.drive.sine.amplitude > 0 && c.drive.sine.frequency > 0)) {
        return "amplitude, frequency must be > 0";
      }
      if (2 * c.drive.sine.amplitude > s) return "2 amplitude must be <= stroke";
      break;
    case DriveKind::kTriangle:
      if (!(c.drive.triangle.amplitude > 0 && c.drive.triangle.speed > 0)) {
        return "amplitude, speed must be > 0";
      }
      if (2 * c.drive.triangle.amplitude > s) return "2 amplitude must be <= stroke";
      break;
    case DriveKind::kTable:
      break;
  }
  return "";
}

int default_threads() {
  const unsigned n = std::thread::hardware_concurrency();
  return n == 0 ? 1 : static_cast<int>(n);
}

void parallel_for(long n, int threads, const std::function<void(long)>& body) {
  if (threads <= 0) threads = default_threads();
  threads = static_cast<int>(std::min<long>(threads, std::max<long>(n, 1)));
  std::atomic<long> next{0};
  std::exception_ptr error;
  std::mutex error_mutex;
  auto work = [&] {
    for (;;) {
      const long i = next.fetch_add(1);
      if (i >= n) return;
      try {
        body(i);
      } catch (...) {
        std::lock_guard<std::mutex> lock(error_mutex);
        if (!error) error = std::current_exception();
        next = n;  // stop handing out work
      }
    }
  };
  if (threads == 1) {
    work();
  } else {
    std::vector<std::thread> pool;
    for (int t = 0; t < threads; ++t) pool.emplace_back(work);
    for (auto& t : pool) t.join();
  }
  if (error) std::rethrow_exception(error);
}

std::string text_hash(const std::string& text) {
  uint64_t h = 1469598103934665603ull;
  for (unsigned char ch : text) {
    h ^= ch;
    h *= 1099511628211ull;
  }
  return fmt::format("{:016x}", h);
}

}  // namespace paa
