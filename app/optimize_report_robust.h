// optimize_report_robust.h: the sections of `paa optimize`'s report on robust design and on
// the controller as built (issue 12), from computed results (optim/robust_design.h): Markdown
// text and JSON, nothing computed here.
#pragma once

#include <nlohmann/json.hpp>
#include <string>

#include "optim/robust_design.h"

namespace paa {

// "## Robust design": the uncertain parameters, how the worst case was found and checked,
// the worst-case objective and its mean, per design the worst case of every limit at every
// speed (fast path and CVODE), the probability of breaking each limit from the samples with
// its Clopper-Pearson bound, and the nominal optimum's fate over the same uncertainty.
std::string robust_report_md(const DesignProblem& problem, const RobustOptimization& robust,
                             const DesignCheck& fixed_check, const DesignCheck& adaptive_check);
nlohmann::json robust_report_json(const DesignProblem& problem, const RobustOptimization& robust,
                                  const DesignCheck& fixed_check,
                                  const DesignCheck& adaptive_check);

// The uncertain parameters of `problem` as JSON ([{"key", "relative", "distribution", "min",
// "max", "mean", "sigma", "truncation"}]), and one case as {key: value} in their order (values
// absolute or relative offsets as each parameter says).
nlohmann::json uncertainty_json(const DesignProblem& problem);
// The impacts, limits and tolerances of `problem`: {"mass", "speeds", "stroke_limit",
// "deceleration_limit", "pressure_limit", "objective", "max_valve_switches", "rtol",
// "safety_margin"} (SI; optimize's report.json "problem" adds its source, bounds and effects,
// tradeoffs.json's "working_set" its controller, uncertainty and cases).
nlohmann::json problem_limits_json(const DesignProblem& problem);
nlohmann::json case_json(const DesignProblem& problem, const UncertainCase& c);

// The free design variables within 0.1 % of the range from a bound in either design, flagged
// with a sentence (COBYLA gives no multiplier: what widening buys is to be measured by a
// re-run with the bound widened); "" when none is.
std::string active_bounds_md(const DesignProblem& problem, const OptimizationResult& fixed,
                             const OptimizationResult& adaptive);

// A design variable as people read it in the reports' tables: volumes in cm^3, the valve area
// in mm^2, the initial pressure in MPa (absolute), forces in N; `scale` converts the SI value
// (displayed = scale * SI). Files for machines (CSV, JSON, TOML) keep SI.
struct DisplayUnit {
  const char* unit;
  double scale;
};
DisplayUnit design_variable_display(int index);

// "## The ideal relay against the controller as built".
std::string ideal_report_md(const DesignProblem& problem, const OptimizationResult& fixed,
                            const OptimizationResult& adaptive, const IdealComparison& ideal);
nlohmann::json ideal_report_json(const IdealComparison& ideal);

}  // namespace paa
