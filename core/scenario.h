// scenario.h: a Config (what a user wrote) as a Scenario (what simulate() runs), with the
// baseline model (no effects, energy model, the MODEL.md regularisations).
#pragma once

#include "core/config.h"
#include "core/simulate.h"

namespace paa {

inline Scenario make_scenario(const Config& config) {
  Scenario s;
  s.device = config.device;
  s.controller = config.controller;
  s.initial = config.initial;
  s.drive = config.drive;
  return s;
}

}  // namespace paa
