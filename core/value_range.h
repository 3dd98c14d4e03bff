// value_range.h: a closed, open or half-open interval of a parameter's values in its SI unit
// (the registry's physical and plausible ranges, core/parameters.h and core/effects.h).
#pragma once

namespace paa {

struct ValueRange {
  double min = 0.0, max = 0.0;    // in the parameter's SI unit
  bool min_open = false;          // min itself is outside
  bool max_open = false;          // max itself is outside
  bool contains(double v) const;  // false for NaN and infinities
};

}  // namespace paa
