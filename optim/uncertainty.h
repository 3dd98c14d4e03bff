// uncertainty.h: the uncertain parameters of a robust design problem (issue 12 item 2) as
// plain data, and how one realisation of them (a case) is applied to a design's config.
//
// Contract:
// - An UncertainParameter names a key of the parameter registry (core/parameters.h:
//   "device.friction", "initial.pressure", ...) or "problem.mass" (the body mass of the
//   impacts). Its value is absolute, or relative to the nominal (the design's value: a design
//   variable such as initial.pressure can only be uncertain relatively, as a tolerance of the
//   design's value). Its distribution is uniform on [min, max], or normal (mean, sigma)
//   truncated at +- truncation sigma; either way [min, max] is the box the worst case is
//   searched in (absolute values, or relative offsets: -0.05 = 5 % below the nominal).
// - An UncertainCase holds one value per parameter, in the box (absolute or offset as the
//   parameter says). apply_case() sets them on a design's config; the empty case is nominal.
#pragma once

#include <string>
#include <vector>

#include "core/config.h"

namespace paa {

enum class Distribution { kUniform, kNormal };

struct UncertainParameter {
  std::string key;        // registry key or "problem.mass"
  bool relative = false;  // values are offsets of the nominal: value = nominal (1 + offset)
  Distribution distribution = Distribution::kUniform;
  double min = 0.0, max = 0.0;  // the box (absolute, or relative offsets)
  double mean = 0.0;            // normal: centre (absolute, or 0 when relative)
  double sigma = 0.0;           // normal: standard deviation (absolute, or relative)
  double truncation = 0.0;      // normal: the box is mean +- truncation sigma
  double centre() const { return distribution == Distribution::kNormal ? mean : 0.5 * (min + max); }
};

struct UncertainCase {
  std::vector<double> values;  // one per parameter, in the parameters' order
};

// The value the parameter has in `config` ("problem.mass": the impact drive's mass).
double uncertain_nominal(const UncertainParameter& parameter, const Config& config);
// Sets every parameter of `c` to its value in the case (relative: the config's value times
// 1 + offset). An empty case.values leaves the config as it is (nominal).
void apply_case(const std::vector<UncertainParameter>& parameters, const UncertainCase& c,
                Config* config);
// "problem.mass = 4 kg, device.friction = +30 %" for a report.
std::string case_label(const std::vector<UncertainParameter>& parameters, const UncertainCase& c);

}  // namespace paa
