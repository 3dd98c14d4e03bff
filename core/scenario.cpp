#include "core/scenario.h"

#include "core/parameters.h"

namespace paa {

namespace {

// The scenario's values as the Config the registry's accessors act on.
Config config_of(const Scenario& s) {
  Config c;
  c.device = s.device;
  c.effects = s.effects;
  c.initial = s.initial;
  c.controller = s.controller;
  c.drive = s.drive;
  return c;
}

const ParameterSpec& spec_of(std::string_view key) {
  const ParameterSpec* spec = find_parameter(key);
  if (spec == nullptr) throw InputError("unknown parameter \"" + std::string(key) + "\"");
  return *spec;
}

}  // namespace

double parameter_value(const Scenario& scenario, std::string_view key) {
  return spec_of(key).get(config_of(scenario));
}

Scenario with_parameter(const Scenario& scenario, std::string_view key, double value) {
  Config c = config_of(scenario);
  spec_of(key).set(&c, value);
  Scenario r = scenario;
  r.device = c.device;
  r.effects = c.effects;
  r.initial = c.initial;
  r.controller = c.controller;
  r.drive = c.drive;
  return r;
}

}  // namespace paa
