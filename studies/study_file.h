// study_file.h: a study TOML file = the device tables of a config (core/config.h: [device],
// [gas], [ambient], [initial], [controller], [test]) plus the study's own tables ([sweep],
// [thresholds], [sensitivity] and their sub-tables), and the parameter names every study uses.
//
// Contract: read_study() splits the file. The config tables are handed, unchanged, to
// parse_config (so every rule of config.h applies with its messages); the study tables are
// returned as a toml::table for the study to read with StudyTable, which checks every key
// strictly: an unknown key, a wrong type or a value out of range throws StudyError naming
// "<file>: [table] key" and the rule. A study table other than the ones a command accepts is
// an error of that command.
//
// Parameter names are config keys "<table>.<key>" (apply_parameter lists them): a study sets
// them on a Config before make_scenario().
#pragma once

#include <toml++/toml.h>

#include <cstdint>
#include <functional>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "core/config.h"

namespace paa {

class StudyError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct StudyFile {
  std::string path;   // as given
  std::string text;   // the whole file (its hash keys the sweep's resume)
  Config config;      // the device tables, through parse_config
  toml::table study;  // the study's own tables
};

// Study files larger than this are refused before they are read.
constexpr std::uintmax_t kMaxStudyFileBytes = 16u << 20;

// Reads PATH; `study_tables` are the top-level tables the command accepts besides the config
// tables. Throws StudyError (or ConfigError from parse_config).
StudyFile read_study(const std::string& path, const std::vector<std::string>& study_tables);

// As read_study on text (tests); `source` names it in messages.
StudyFile parse_study(const std::string& text, const std::string& source,
                      const std::vector<std::string>& study_tables);

// Typed strict access to one study table; `name` is its dotted path for messages.
class StudyTable {
 public:
  StudyTable(std::string source, std::string name, const toml::table* table);
  bool present() const { return table_ != nullptr; }
  std::string where(const std::string& key) const;
  void allow(const std::vector<std::string>& keys) const;  // throws on any other key
  bool has(const std::string& key) const;
  double number(const std::string& key) const;  // required
  double number_or(const std::string& key, double fallback) const;
  int64_t integer_or(const std::string& key, int64_t fallback, int64_t min, int64_t max) const;
  std::string string_or(const std::string& key, const std::string& fallback) const;
  std::vector<double> numbers(const std::string& key) const;         // required non-empty array
  const toml::table* subtable(const std::string& key) const;         // null when absent
  const toml::array* array_of_tables(const std::string& key) const;  // null when absent
  [[noreturn]] void fail(const std::string& key, const std::string& rule) const;
  const std::string& source() const { return source_; }

 private:
  std::string source_, name_;
  const toml::table* table_;
};

// Names that apply_parameter understands: the study keys of the parameter registry
// (core/parameters.h), "<table>.<key>" as in a config file.
const std::vector<std::string>& parameter_names();

// Sets parameter `name` (e.g. "device.valve_area", "initial.pressure" = both chambers,
// "controller.force_ref", "test.speed", "test.mass"; "device.bore" also sets the piston area to
// pi D^2 / 4) to `value` [SI], through the registry's accessor. Throws StudyError for an unknown
// name or a name that does not fit the config's drive. No range check here: see
// check_parameter_value and check_config.
void apply_parameter(Config* config, const std::string& name, double value);
double get_parameter(const Config& config, const std::string& name);
// The SI unit of a parameter for labels ("Pa", "m^2", ...), from the registry.
std::string parameter_unit(const std::string& name);

// The registry's physical rule for one value of a study parameter: "" when it passes, else the
// rule with the probable unit ("must be >= 1000 Pa (...); was it given in bar (...)?").
// A plausibility warning ("name = value: ...") is appended to `warnings` when given.
std::string check_parameter_value(const std::string& name, double value,
                                  std::vector<std::string>* warnings = nullptr);

// Empty when the config can be simulated, otherwise the first rule broken: every key's physical
// range and the cross-key rules of the registry (core/parameters.h check_physics), then the
// device rules of validate().
std::string check_config(const Config& config);

// Runs body(i) for i in [0, n) on `threads` std::threads (0 = all cores), each index once;
// the first exception thrown by a body is rethrown after all threads joined.
void parallel_for(long n, int threads, const std::function<void(long)>& body);
int default_threads();  // std::thread::hardware_concurrency(), at least 1

// FNV-1a 64-bit hash of a text as 16 hex digits (keys a sweep's resume to its study file).
std::string text_hash(const std::string& text);

}  // namespace paa
