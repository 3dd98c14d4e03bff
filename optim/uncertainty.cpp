// uncertainty.cpp: a case of the uncertain parameters applied to a config (uncertainty.h).
#include "optim/uncertainty.h"

#include <fmt/format.h>

#include "core/check.h"
#include "core/parameters.h"

namespace paa {
namespace {

// "problem.mass" is the impact drive's mass, the registry's test.mass.
const ParameterSpec& spec_of(const UncertainParameter& p) {
  const ParameterSpec* spec = find_parameter(p.key == "problem.mass" ? "test.mass" : p.key);
  PAA_CHECK(spec != nullptr, "uncertain parameter without a registry key: " + p.key);
  return *spec;
}

}  // namespace

double uncertain_nominal(const UncertainParameter& p, const Config& config) {
  return spec_of(p).get(config);
}

void apply_case(const std::vector<UncertainParameter>& parameters, const UncertainCase& c,
                Config* config) {
  if (c.values.empty()) return;
  PAA_CHECK(c.values.size() == parameters.size(), "case of the wrong size");
  for (size_t i = 0; i < parameters.size(); ++i) {
    const ParameterSpec& spec = spec_of(parameters[i]);
    const double v = parameters[i].relative ? spec.get(*config) * (1.0 + c.values[i]) : c.values[i];
    spec.set(config, v);
  }
}

std::string case_label(const std::vector<UncertainParameter>& parameters, const UncertainCase& c) {
  if (c.values.empty()) return "nominal";
  std::string s;
  for (size_t i = 0; i < parameters.size(); ++i) {
    const UncertainParameter& p = parameters[i];
    s += i ? ", " : "";
    if (p.relative) {
      s += fmt::format("{} {:+.3g} %", p.key, 100.0 * c.values[i]);
    } else {
      s += fmt::format("{} = {:.4g} {}", p.key, c.values[i], spec_of(p).unit);
    }
  }
  return s;
}

}  // namespace paa
