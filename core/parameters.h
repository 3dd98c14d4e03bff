// parameters.h: the registry of the physical parameters of a configuration: every key of the
// config tables ([device], [gas], [ambient], [initial], [controller], [test]) once, with its
// SI unit, its accessor on Config, the range outside which no absorber works (an error), the
// range outside which a value is possible but probably a mistake (a warning), and the units
// the value was probably given in when it is outside (bar for a pressure, degrees Celsius for
// a temperature, mm for a length, ...). The config reader (config.h), the study files'
// parameters (studies/study_file.h) and the design problem's bounds (optim/design_problem.h)
// all check values here, so a value gets the same rule and message wherever it is written.
// (Issue 10 extends this registry to the effects, design variables and sensitivities.)
//
// Contract: physical_rule() and plausibility_warning() return "" for a value that passes, else
// the text after "<file>: [table] key = <value>: ", e.g.
//   "must be >= 1000 Pa (an absolute pressure: below 1 kPa is near vacuum); was it given in
//    bar (5 bar = 500000 Pa)?"
// check_physics() applies every key and the cross-key rules (rod area below the piston area, a
// stroke that keeps chamber C, ...) to a whole Config and returns the errors and warnings as
// "[table] key = value: rule" lines.
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "core/config.h"
#include "core/toml_reader.h"

namespace paa {

struct ValueRange {
  double min = 0.0, max = 0.0;  // in the parameter's SI unit
  bool min_open = false;        // min itself is outside
  bool max_open = false;        // max itself is outside
  bool contains(double v) const;
};

// A unit the value was probably given in: SI value = factor * value + offset.
struct UnitMistake {
  const char* unit;  // e.g. "bar", "degrees Celsius", "mm"
  double factor;
  double offset = 0.0;
};

struct ParameterSpec {
  const char* key;                    // "device.bore": TOML table "device", key "bore"
  const char* unit;                   // SI unit ("-" for a pure number)
  const char* meaning;                // what it is, for listings
  ValueRange physical;                // outside: an error, no absorber has it
  const char* physical_reason;        // why, appended to the rule, e.g. "an absolute pressure"
  ValueRange plausible;               // outside (but physical): a warning
  std::vector<UnitMistake> mistakes;  // units it was probably given in, in order
  bool study = true;                  // a study or problem may set it (set_parameter)
  bool alias = false;  // sets several fields (initial.pressure = both chambers): not re-checked
  bool zero_plausible = false;  // 0 is plausible even below plausible.min (valve_area: sealed)
  // Where the value lives in a Config; `drives` lists the [test] drives that have it (empty:
  // every config). get() of a key the config's drive lacks throws InputError.
  std::vector<DriveKind> drives;
  double (*get)(const Config&);
  void (*set)(Config*, double);

  std::string table() const;  // "device"
  std::string name() const;   // "bore"
  std::string where() const;  // "[device] bore"
  bool applies_to(const Config& config) const;
};

// Every parameter, in the order of the config tables.
const std::vector<ParameterSpec>& parameter_registry();

// The spec of "table.key", or null.
const ParameterSpec* find_parameter(std::string_view key);

// "" when `value` is inside spec.physical, else the rule with the probable unit.
std::string physical_rule(const ParameterSpec& spec, double value);
// "" when `value` is plausible, else why not, with the probable unit.
std::string plausibility_warning(const ParameterSpec& spec, double value);

// The probable units: "; was it given in bar (5 bar = 500000 Pa)?" or "" (every mistake whose
// converted value is plausible is named).
std::string probable_unit(const ParameterSpec& spec, double value);

// One broken rule (an error) or implausible value (a warning) of a key.
struct PhysicsIssue {
  std::string key;  // "device.rod_area"
  double value = 0.0;
  std::string rule;          // "must be < piston_area = 0.0008042"
  std::string text() const;  // "[device] rod_area = 0.001: must be < piston_area = 0.0008042"
};

struct PhysicsCheck {
  std::vector<PhysicsIssue> errors;
  std::vector<PhysicsIssue> warnings;
  bool ok() const { return errors.empty(); }
};

// Every registry key of `config` (the drive's own keys only) and the cross-key rules.
PhysicsCheck check_physics(const Config& config);

// The cross-key rules alone (check_physics calls it; the config reader after every table).
void check_cross_rules(const Config& config, PhysicsCheck* out);

// Empty when the config can be simulated, otherwise the first rule broken: every key's physical
// range and the cross-key rules (check_physics), then the device rules of validate().
std::string check_config(const Config& config);

// ---- The keys a study, a sweep or a sensitivity may set (ParameterSpec::study).

// Every study key, in registry order.
const std::vector<std::string>& study_parameter_keys();

// The spec of a study key; InputError 'unknown parameter "x" (known: ...)' otherwise.
const ParameterSpec& study_parameter(std::string_view key);

// Sets (gets) a study key on a Config through the registry's accessor ("device.bore" also sets
// the piston area to pi D^2 / 4; "initial.pressure" both chambers). InputError for an unknown
// key or a key the config's drive lacks. No range check here: check_parameter_value and
// check_config.
void set_parameter(Config* config, std::string_view key, double value);
double get_parameter(const Config& config, std::string_view key);

// The SI unit of a key for labels ("Pa", "m^2", ...; "SI" for an unknown key).
std::string parameter_unit(std::string_view key);

// The physical rule for one value of a study key: "" when it passes, else the rule with the
// probable unit. A plausibility warning ("key = value: ...") is appended to `warnings` when given.
std::string check_parameter_value(std::string_view key, double value,
                                  std::vector<std::string>* warnings = nullptr);

}  // namespace paa
