// Tests of studies/diagnosis.h issue 11 item 1: the measurement chain belongs to a recording's
// acquisition. A set cut from the real MBARI bench recording (../shared/data/mbari, skipped when
// absent) whose segments are given different pressure-channel delays by whole-row shifts.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

#include "core/recording.h"
#include "studies/diagnosis.h"
#include "tests/test_support.h"

namespace paa {
namespace {

namespace fs = std::filesystem;

fs::path mbari_dir() { return testing::source_path("../shared/data/mbari"); }

// Rows [first, first + rows) of the recording with its pressure channels read `extra_rows` rows
// later than recorded (p'_i = p_{i - extra_rows}): their delay against z grows by
// extra_rows * 20 ms (negative: shrinks). Exact, no interpolation: the 50 Hz rows are kept.
Recording segment(const Recording& full, const std::string& name, size_t first, size_t rows,
                  int extra_rows, const std::string& acquisition) {
  Recording r;
  r.name = name;
  r.config = full.config;
  r.config.acquisition = acquisition;
  for (size_t i = first; i < first + rows; ++i) {
    r.t.push_back(full.t[i]);
    r.z.push_back(full.z[i]);
    for (const char* ch : {"p_C", "p_D"}) {
      const Channel& c = full.channels.at(ch);
      r.channels[ch].t.push_back(full.t[i]);
      r.channels[ch].value.push_back(
          c.value[static_cast<size_t>(static_cast<long>(i) - extra_rows)]);
    }
  }
  r.config.initial.pressure_C = r.channels.at("p_C").value.front();
  r.config.initial.pressure_D = r.channels.at("p_D").value.front();
  r.config.drive.table.t = r.t;
  r.config.drive.table.z = r.z;
  return r;
}

// Three 30 s segments of the fast cycles (170-260 s): as recorded (the stand's own delay d0),
// 3 rows (60 ms) later, and 12 rows (240 ms) earlier, i.e. at about d0 + 0.06 s and d0 - 0.24 s
// (about 0, RECORDINGS.md: "0.23 s and 0.30 s in two of three files, and not at all in the
// third"). Written and read back, so the toml key [test] acquisition goes through the reader.
std::vector<Recording> delay_set(const std::string& acquisition, const std::string& dir) {
  const std::vector<Recording> full_set = load_recording_set(mbari_dir().string());
  EXPECT_EQ(full_set.size(), 1u);
  const Recording& full = full_set.front();
  EXPECT_EQ(full.channels.at("p_C").value.size(), full.t.size());
  const size_t rows = 1500, start = 8500;  // t = 170 s at 50 Hz
  write_recording(segment(full, "a_as_recorded", start, rows, 0, acquisition), dir);
  write_recording(segment(full, "b_later", start + rows, rows, 3, acquisition), dir);
  write_recording(segment(full, "c_earlier", start + 2 * rows, rows, -12, acquisition), dir);
  return load_recording_set(dir);
}

// The timing and the gas effect the whole recording's diagnosis names first (dead_volume): without
// it the delays absorb more of the model's error (candidates limited to keep the test short).
DiagnosisOptions delay_options() {
  DiagnosisOptions opt;
  opt.candidates = {"channel_delay", "dead_volume"};
  return opt;
}

TEST(AcquisitionPerRecording, PerRecordingDelaysAreFoundAndValidatedWhereASharedOneFails) {
  if (!fs::exists(mbari_dir() / "FrictionIDMovesWithBiasCurr.csv"))
    GTEST_SKIP() << "no MBARI recording at " << mbari_dir();
  // Each segment its own acquisition (no [test] acquisition key): one delay per recording.
  const DiagnosisReport own =
      diagnose(delay_set("", testing::fresh_dir("own").string()), delay_options());
  ASSERT_FALSE(own.effects.empty()) << own.verdict;
  const FittedEffect& e = own.effects[0];
  ASSERT_EQ(e.id, "channel_delay") << own.verdict;
  ASSERT_TRUE(e.validated.has_value());
  EXPECT_TRUE(*e.validated) << own.verdict;
  ASSERT_EQ(e.per_recording.size(), 3u);
  const double a = e.per_recording.at("a_as_recorded.csv").at("delay_p");
  const double b = e.per_recording.at("b_later.csv").at("delay_p");
  const double c = e.per_recording.at("c_earlier.csv").at("delay_p");
  // The stand's own delay d0 (0.237 s by the diagnosis of the whole recording); the shifts are
  // known exactly: b - a = 60 ms, c = d0 - 240 ms (about 0; a few ms below zero, where the fit's
  // lower bound 0 holds it). Tolerances in rows of the 50 Hz logger: a delay on a 30 s piece of a
  // model that is not exact trades against the thermal lag the model misses, by up to about a
  // row (measured: 0.217 / 0.276 / 0 s on these 30 s segments, 0.212 / 0.288 / 0 s on 40 s
  // ones): one row (20 ms) on the known difference, two on an absolute value.
  std::printf("per-recording delays: a %.4f s, b %.4f s, c %.4f s\n", a, b, c);
  EXPECT_NEAR(a, 0.237, 0.04);
  EXPECT_NEAR(b - a, 0.06, 0.02);
  EXPECT_LT(c, 0.04);
  EXPECT_GT(a, c + 0.1);
  // Each recording its own acquisition (what report.json and report.md name:
  // tests/app/diagnosis_report_test.cpp).
  EXPECT_EQ(own.acquisition.at("b_later.csv"), "b_later.csv");

  // The same segments declared as made together: one shared delay, which the recording whose
  // delay differs refuses on the held-out check.
  const DiagnosisReport shared =
      diagnose(delay_set("one logger", testing::fresh_dir("shared").string()), delay_options());
  EXPECT_TRUE(shared.effects.empty()) << shared.verdict;
  ASSERT_FALSE(shared.candidates.empty());
  EXPECT_EQ(shared.candidates[0].id, "channel_delay");
  ASSERT_TRUE(shared.candidates[0].validated.has_value()) << shared.verdict;
  EXPECT_FALSE(*shared.candidates[0].validated);
  EXPECT_EQ(shared.acquisition.at("c_earlier.csv"), "one logger");
  EXPECT_LT(own.final_rmse.at("p_C"), shared.final_rmse.at("p_C"));
}

}  // namespace
}  // namespace paa
