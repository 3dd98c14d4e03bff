// diagnosis_test_sets.h: the short synthetic recording sets of the diagnosis's tests
// (tests/studies/diagnosis_test.cpp, the job; tests/app/diagnosis_report_test.cpp, what is
// written of it): written and read back through core/recording.h.
#pragma once

#include <gtest/gtest.h>

#include <filesystem>
#include <random>
#include <string>
#include <vector>

#include "core/config.h"
#include "core/recording.h"
#include "studies/diagnosis.h"
#include "tests/test_support.h"

namespace paa::testing {

inline ModelOptions truth_options() {
  ModelOptions o;
  o.friction_smoothing_speed = DiagnosisOptions().friction_smoothing_speed;
  return o;
}

// A short set: two triangles and a sine, written and read back through the real reader; a
// 1 kHz stand (temperatures every 10th row), or a slower one logging every channel every row.
inline std::vector<Recording> short_set(const EffectValues& truth_effects, double truth_alpha,
                                        unsigned seed, const std::string& dir,
                                        double row_period = 1e-3) {
  const Device nominal = default_config().device;
  Device truth = nominal;
  truth.heat_transfer_coefficient = truth_alpha;
  std::mt19937_64 rng(seed);
  SyntheticNoise noise;
  noise.row_period = row_period;
  if (row_period != 1e-3) noise.temperature_every = 1;
  std::filesystem::remove_all(dir);
  for (const SyntheticTest& st : three_test_program())
    write_recording(
        synthesize_recording(st, nominal, truth, truth_effects, truth_options(), noise, rng), dir);
  return load_recording_set(dir);
}

// One recording of the short set (the 300 N triangle at one speed), as a user with one test would
// have.
inline std::vector<Recording> one_recording(const EffectValues& truth, unsigned seed,
                                            const std::string& name) {
  for (Recording& r : short_set(truth, 25.0, seed, fresh_dir(name).string()))
    if (r.name == "tri_300N") return {r};
  ADD_FAILURE() << "no tri_300N in the short set";
  return {};
}

}  // namespace paa::testing
