// problem_fuzz.cpp: libFuzzer target for the design problem reader (optim/design_problem.h
// parse_design_problem). Any input must either be read or throw InputError; a problem that was read
// must survive design_problem_toml -> parse_design_problem with the same text.
#include <cstddef>
#include <cstdint>
#include <string>

#include "core/config.h"
#include "core/recording.h"
#include "optim/design_problem.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  paa::DesignProblem problem;
  try {
    problem = paa::parse_design_problem(text, "fuzz.toml", ".");
  } catch (const paa::InputError&) {
    return 0;
  }
  const std::string written = paa::design_problem_toml(problem);
  const paa::DesignProblem back = paa::parse_design_problem(written, "fuzz-roundtrip.toml", ".");
  if (paa::design_problem_toml(back) != written) __builtin_trap();
  return 0;
}
