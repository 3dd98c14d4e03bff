// sensitivity_report.h: what is written of a sensitivity study's result (studies/sensitivity.h).
// Nothing here computes a figure: every number comes from the SensitivityResult.
//
// Files of write_sensitivity in DIR (an existing folder): local.csv (every local entry: test,
// figure, parameter, value, d ln y / d ln p, method, smooth, one-sided differences, note),
// local.md (the local tables), and with a global study global_morris.csv, global_sobol.csv,
// global.md, morris_<figure>.png, sobol_<figure>.png (with their .dat and .gp); sensitivity.md
// (everything in one page). Output errors throw std::runtime_error naming the file.
#pragma once

#include <string>

#include "studies/sensitivity.h"

namespace paa {

void write_sensitivity(const SensitivityResult& result, const std::string& dir);

}  // namespace paa
