// study_fuzz.cpp: libFuzzer target for the study readers (studies/study_file.h parse_study, then
// studies/sweep.h read_sweep_study, studies/thresholds.h read_thresholds_study and
// studies/sensitivity.h read_sensitivity_study: each input is tried as each of the three
// studies). Any input must either be read or throw InputError naming the file; anything else (a
// crash, another exception, a sanitizer report) is a bug.
#include <cstddef>
#include <cstdint>
#include <string>

#include "core/config.h"
#include "core/recording.h"
#include "studies/sensitivity.h"
#include "studies/study_file.h"
#include "studies/sweep.h"
#include "studies/thresholds.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    const paa::StudyFile file = paa::parse_study(text, "fuzz.toml", {"sweep"});
    const paa::SweepStudy study = paa::read_sweep_study(file);
    if (!(paa::sweep_point_count(study) >= 1)) __builtin_trap();  // a design has a point
  } catch (const paa::InputError&) {
  }
  try {
    const paa::ThresholdsSpec spec =
        paa::read_thresholds_study(paa::parse_study(text, "fuzz.toml", {"thresholds"}));
    if (spec.masses.empty() || spec.speeds.empty()) __builtin_trap();  // a grid has a cell
  } catch (const paa::InputError&) {
  }
  try {
    paa::read_sensitivity_study(paa::parse_study(text, "fuzz.toml", {"sensitivity"}));
  } catch (const paa::InputError&) {
  }
  return 0;
}
