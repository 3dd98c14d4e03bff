// parameters.h: the registry of the physical parameters: every key of the config tables
// ([device], [gas], [ambient], [initial], [controller], [test]) and every effect parameter
// ([effects.<id>] of core/effects.h) once, with its SI unit, its accessor on Config, the range
// outside which no absorber works (an error), the range outside which a value is possible but
// probably a mistake (a warning), and the units the value was probably given in when it is
// outside (bar for a pressure, degrees Celsius for a temperature, mm for a length, ...).
// Everything that names a physical parameter names it by its key here: the config reader
// (config.h), the study parameters (sweep, sensitivity), the design variables and the
// sensitivities (studies/design_problem.h, optim/forward_sensitivity.h), the model's own
// parameters (core/model.h), the diagnosis's fitted parameters and the proof, so a value gets
// the same rule and message wherever it is written.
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
#include "core/value_range.h"

namespace paa {

// A unit the value was probably given in: SI value = factor * value + offset.
struct UnitMistake {
  const char* unit;  // e.g. "bar", "degrees Celsius", "mm"
  double factor;
  double offset = 0.0;
};

struct ParameterSpec {
  std::string key;                    // "device.bore": table "device", key "bore";
                                      // "effects.seal_leakage.leak_area" for an effect's
  std::string unit;                   // SI unit ("-" for a pure number)
  std::string meaning;                // what it is, for listings
  ValueRange physical;                // outside: an error, no absorber has it
  std::string physical_reason;        // why, appended to the rule, e.g. "an absolute pressure"
  ValueRange plausible;               // outside (but physical): a warning
  std::vector<UnitMistake> mistakes;  // units it was probably given in, in order
  bool study = true;                  // a study or problem may set it (set_parameter)
  bool alias = false;  // sets several fields (initial.pressure = both chambers): not re-checked
  bool zero_plausible = false;  // 0 is plausible even below plausible.min (valve_area: sealed)
  bool valve_only = false;      // a controller key: no plausibility warning without a valve
  // The [test] drives that have it (empty: every config). get() of a key the config's drive
  // lacks throws InputError.
  std::vector<DriveKind> drives;
  // Where the value lives in a Config: a field (ref), custom accessors (getter, setter), or
  // the effect parameter of that index (Config::effects, core/effects.h).
  double& (*ref)(Config&) = nullptr;
  double (*getter)(const Config&) = nullptr;
  void (*setter)(Config*, double) = nullptr;
  int effect_parameter = -1;

  double get(const Config& config) const;
  void set(Config* config, double value) const;  // InputError for a key without a setter
  bool settable() const { return effect_parameter >= 0 || setter != nullptr || ref != nullptr; }
  std::string table() const;  // "device", "effects.seal_leakage"
  std::string name() const;   // "bore", "leak_area"
  std::string where() const;  // "[device] bore"
  bool applies_to(const Config& config) const;
};

// Every parameter, in the order of the config tables, then the effect parameters.
const std::vector<ParameterSpec>& parameter_registry();

// The spec of "table.key", or null.
const ParameterSpec* find_parameter(std::string_view key);

// "" when `value` is inside spec.physical, else the rule with the probable unit.
std::string physical_rule(const ParameterSpec& spec, double value);
// "" when `value` is plausible, else why not, with the probable unit. Given the device, also ""
// for a controller key (valve_only) when the device has no valve (valve_area = 0).
std::string plausibility_warning(const ParameterSpec& spec, double value,
                                 const Device* device = nullptr);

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
