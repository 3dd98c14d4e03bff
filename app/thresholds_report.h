// thresholds_report.h: what is written of a thresholds study's result (studies/thresholds.h).
// Nothing here computes a figure of the search: every number comes from the ThresholdsResult.
//
// Files of write_thresholds in DIR (an existing folder, the command's staging copy):
// thresholds.csv (one row per cell, SI units, the unit in the column name), thresholds.md (4
// significant figures, the deceleration in g), ideal_force.csv and
// force_ref_vs_energy.png (force_ref against the impact energy 1/2 M v0^2, with the ideal
// constant force M v0^2 / (2 stroke_limit) that stops the body exactly at the limit). Output
// errors throw std::runtime_error naming the file.
#pragma once

#include <string>

#include "studies/thresholds.h"

namespace paa {

std::string thresholds_csv(const ThresholdsResult& result);
void write_thresholds(const ThresholdsResult& result, const std::string& dir);

}  // namespace paa
