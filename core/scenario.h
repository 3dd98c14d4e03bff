// scenario.h: what simulate() runs (core/simulate.h): the device, the effects that are on,
// the modelling choices, the controller, the initial state, the drive and an optional replayed
// valve command; and the Scenario of a Config (what a user wrote), with the MODEL.md
// regularisations (ModelOptions' defaults) and the config's effects.
#pragma once

#include <optional>
#include <string_view>

#include "core/config.h"
#include "core/device.h"
#include "core/drives.h"
#include "core/effects.h"
#include "core/relay_controller.h"

namespace paa {

struct Scenario {
  Device device;
  EffectValues effects;  // all 0: the MODEL.md baseline
  ModelOptions options;
  Controller controller;
  InitialState initial;
  DriveSpec drive;
  std::optional<ValveSchedule> valve_replay;  // replaces the relay when present
};

inline Scenario make_scenario(const Config& config) {
  Scenario s;
  s.device = config.device;
  s.effects = config.effects;
  s.controller = config.controller;
  s.initial = config.initial;
  s.drive = config.drive;
  return s;
}

// A registry key's value on a scenario, and the scenario with it set (core/parameters.h: the
// same accessor as on a Config; InputError for a key the registry lacks or the drive does
// not have).
double parameter_value(const Scenario& scenario, std::string_view key);
Scenario with_parameter(const Scenario& scenario, std::string_view key, double value);

}  // namespace paa
