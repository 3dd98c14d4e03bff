// quantity.h: the measured quantities of a recording (RECORDINGS.md columns F, p_C, p_D, T_C,
// T_D) and the groups of channels an acquisition effect acts on.
#pragma once

#include "core/names.h"

namespace paa {

enum class Quantity { kForce, kPressureC, kPressureD, kTemperatureC, kTemperatureD };

// The RECORDINGS.md column names.
constexpr NameTable<Quantity, 5> kQuantityNames{{{
    {Quantity::kForce, "F"},
    {Quantity::kPressureC, "p_C"},
    {Quantity::kPressureD, "p_D"},
    {Quantity::kTemperatureC, "T_C"},
    {Quantity::kTemperatureD, "T_D"},
}}};
inline const char* quantity_name(Quantity q) { return kQuantityNames.name(q); }

// The channels a parameter applies to: every one (kAll), or one group of sensors.
enum class ChannelGroup { kAll, kPressure, kForce, kTemperature };

constexpr bool in_group(ChannelGroup group, Quantity q) {
  switch (group) {
    case ChannelGroup::kAll:
      return true;
    case ChannelGroup::kPressure:
      return q == Quantity::kPressureC || q == Quantity::kPressureD;
    case ChannelGroup::kForce:
      return q == Quantity::kForce;
    case ChannelGroup::kTemperature:
      return q == Quantity::kTemperatureC || q == Quantity::kTemperatureD;
  }
  return false;
}

}  // namespace paa
