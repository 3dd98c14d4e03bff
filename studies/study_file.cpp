#include "studies/study_file.h"

#include <fmt/format.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <exception>
#include <filesystem>
#include <mutex>
#include <sstream>
#include <thread>

#include "core/device.h"
#include "core/parameters.h"
#include "core/toml_support.h"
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
  for (auto&& [key, node] : root) {
    const std::string k(key.str());
    bool is_study = false;
    for (const auto& t : study_tables) is_study = is_study || k == t;
    if (!is_study) continue;
    if (!node.is_table()) {
      throw StudyError(
          fmt::format("{}: {}: must be a table, got {}", source, k, toml_type_name(node)));
    }
    f.study.insert(k, node);
  }
  // The config tables are read from the parsed file itself (core/toml_support.h): every rule of
  // config.h applies, with this file's lines and columns; an unknown table is named with every
  // table this study's file may hold.
  const std::string dir = [&] {
    const auto slash = source.find_last_of('/');
    return slash == std::string::npos ? std::string(".") : source.substr(0, slash);
  }();
  ConfigTableOptions options;
  options.other_tables = study_tables;
  f.config = parse_config_table(root, source, dir, options);
  return f;
}

StudyFile read_study(const std::string& path, const std::vector<std::string>& study_tables) {
  std::string text;
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec)) {
    throw StudyError(path + ": the study file does not exist or is not a regular file");
  }
  if (const auto size = std::filesystem::file_size(path, ec); !ec && size > kMaxStudyFileBytes) {
    throw StudyError(
        fmt::format("{}: the study file is {} bytes, more than {} (a study is a few "
                    "kB of TOML; list values as a grid range)",
                    path, size, kMaxStudyFileBytes));
  }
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
  static const std::vector<std::string> names = [] {
    std::vector<std::string> n;
    for (const ParameterSpec& p : parameter_registry())
      if (p.study) n.push_back(p.key);
    return n;
  }();
  return names;
}

namespace {
// The registry entry of a study parameter name, or a StudyError listing the known ones.
const ParameterSpec& study_parameter(const std::string& name) {
  const ParameterSpec* spec = find_parameter(name);
  if (spec == nullptr || !spec->study) {
    throw StudyError("unknown parameter \"" + name + "\" (known: " + join(parameter_names()) + ")");
  }
  return *spec;
}
}  // namespace

void apply_parameter(Config* c, const std::string& name, double value) {
  const ParameterSpec& spec = study_parameter(name);
  try {
    spec.set(c, value);
  } catch (const ConfigError& e) {
    throw StudyError(e.what());
  }
}

double get_parameter(const Config& config, const std::string& name) {
  const ParameterSpec& spec = study_parameter(name);
  try {
    return spec.get(config);
  } catch (const ConfigError& e) {
    throw StudyError(e.what());
  }
}

std::string parameter_unit(const std::string& name) {
  const ParameterSpec* spec = find_parameter(name);
  return spec == nullptr ? "SI" : spec->unit;
}

std::string check_parameter_value(const std::string& name, double value,
                                  std::vector<std::string>* warnings) {
  const ParameterSpec& spec = study_parameter(name);
  if (std::string rule = physical_rule(spec, value); !rule.empty()) return rule;
  if (warnings != nullptr) {
    if (std::string why = plausibility_warning(spec, value); !why.empty()) {
      warnings->push_back(fmt::format("{} = {}: {}", name, format_number(value), why));
    }
  }
  return "";
}

std::string check_config(const Config& c) {
  const PhysicsCheck check = check_physics(c);
  if (!check.errors.empty()) return check.errors.front().text();
  if (std::string broken = validate(c.device); !broken.empty()) return broken;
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
