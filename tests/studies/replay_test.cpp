// Tests of studies/replay.h: what `paa replay` writes for a recording replayed on its own truth.
#include "studies/replay.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <nlohmann/json.hpp>
#include <random>

#include "core/config.h"
#include "tests/test_support.h"

namespace paa {
namespace {

TEST(Replay, WritesTheSummaryMarkdownAndTracesOfTheReplay) {
  // A synthetic recording of the default device (no effect) replayed on that device: the
  // residual is the recording's noise, and the files carry the replay's numbers.
  const Config model = default_config();
  std::mt19937_64 rng(5);
  SyntheticTest test = three_test_program().front();
  ModelOptions truth;
  truth.friction_smoothing_speed = DiagnosisOptions().friction_smoothing_speed;
  const Recording rec = synthesize_recording(test, model.device, model.device, EffectValues{},
                                             truth, SyntheticNoise{}, rng);
  const ReplayResult r = replay_recording(model, rec, DiagnosisOptions{});
  ASSERT_TRUE(r.ok) << r.failure;
  // The noise of SyntheticNoise (p 2 kPa): the RMSE of an exact model is that noise, within
  // 10 % (a few thousand samples; the truth integrated at another tolerance).
  EXPECT_NEAR(r.rmse.at("p_C") / SyntheticNoise{}.p, 1.0, 0.1);
  const std::filesystem::path dir = testing::fresh_dir();
  write_replay(r, "model.toml", dir.string());
  const nlohmann::json j = nlohmann::json::parse(testing::read_text(dir / "summary.json"));
  EXPECT_EQ(j["format"], "paa-replay/1");
  EXPECT_EQ(j["recording"], r.recording);
  EXPECT_DOUBLE_EQ(j["rmse"]["p_C"].get<double>(), r.rmse.at("p_C"));
  EXPECT_NE(testing::read_text(dir / "replay.md").find("| p_C |"), std::string::npos);
  EXPECT_TRUE(std::filesystem::exists(dir / "traces" / "p_C.csv"));
}

}  // namespace
}  // namespace paa
