// sensitivity_report.h: what is written of a sensitivity study's result (studies/sensitivity.h).
// Nothing here computes a figure: every number comes from the SensitivityResult.
//
// Files of write_sensitivity in DIR (an existing folder): local.csv (every local entry: test,
// figure, parameter, value with its SI unit in a column of its own, d ln y / d ln p, method,
// smooth, one-sided differences, note), local.md (the local tables), tornado_local_<figure>.png
// (the local entries of an impact figure as horizontal bars sorted by magnitude), and with a
// global study global_morris.csv (mu, mu*, mu*'s bootstrap interval, sigma, in the figure's SI
// unit), global_sobol.csv, global.md, morris_<figure>.png (mu* sorted, horizontal, with its
// interval), morris_mu_sigma_<figure>.png (one labelled point per parameter), sobol_<figure>.png
// (ST and S1 sorted by ST, horizontal, with their intervals), each with its .dat and .gp;
// sensitivity.md (everything in one page). Axes and tables in display units
// (studies/display_units.h: mm, g, kPa), tables with 4 significant figures, CSV in SI with the
// unit in the column name. Output errors throw std::runtime_error naming the file.
#pragma once

#include <string>

#include "studies/sensitivity.h"

namespace paa {

void write_sensitivity(const SensitivityResult& result, const std::string& dir);

}  // namespace paa
