// Tests of app/replay_report.h: what `paa replay` writes for a recording replayed on its own truth.
#include "app/replay_report.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <nlohmann/json.hpp>
#include <random>

#include "app/report_json.h"
#include "core/config.h"
#include "core/recording.h"
#include "core/text.h"
#include "core/version.h"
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
  EXPECT_EQ(
      testing::read_text(dir / "traces" / "p_C.csv").rfind("t [s],measured [Pa],model [Pa],", 0),
      0u);
  EXPECT_EQ(testing::csv_columns_without_unit(dir), std::vector<std::string>{});  // issue 13
}

TEST(Replay, SummaryCarriesProvenanceWithTheFilesHashesAndThePlotHasDriveAndValvePanels) {
  // The recording and the model read from files: their hashes are those of the files' text.
  const std::filesystem::path dir = testing::fresh_dir();
  Config model = default_config();
  std::mt19937_64 rng(7);
  ModelOptions truth;
  truth.friction_smoothing_speed = DiagnosisOptions().friction_smoothing_speed;
  write_recording(synthesize_recording(three_test_program().front(), model.device, model.device,
                                       EffectValues{}, truth, SyntheticNoise{}, rng),
                  (dir / "rec").string());
  const std::string stem = three_test_program().front().name;
  const std::filesystem::path model_file = dir / "model.toml";
  testing::write_file(model_file, to_toml(model));
  // paa replay --set: the override is applied to the model and recorded beside its file.
  model = load_config(model_file.string(), parse_overrides({"device.friction=16"}));
  EXPECT_EQ(model.device.friction, 16.0);
  const Recording rec = load_recording((dir / "rec" / (stem + ".csv")).string());
  const ReplayResult r = replay_recording(model, rec, DiagnosisOptions{});
  ASSERT_TRUE(r.ok) << r.failure;
  const std::filesystem::path out = dir / "out";
  const std::string plot_error = write_replay(r, model_file.string(), out.string());
  const nlohmann::json j = nlohmann::json::parse(testing::read_text(out / "summary.json"));
  EXPECT_EQ(j["format"], "paa-replay/1");
  const nlohmann::json& prov = j["provenance"];
  // The block simulate and optimize carry (provenance_json), the recording beside it.
  const nlohmann::json block = provenance_json(Config{});
  for (const auto& item : block.items()) EXPECT_TRUE(prov.contains(item.key())) << item.key();
  EXPECT_EQ(prov["commit"], build_commit());
  EXPECT_EQ(prov["input"], model_file.string());
  EXPECT_EQ(prov["version"], version_number());
  // The model is the input, with its file's hash; the recording beside it with its own.
  EXPECT_EQ(prov["input_hash"], text_hash(testing::read_text(model_file)));
  EXPECT_EQ(prov["overrides"], nlohmann::json::array({"device.friction=16"}));
  EXPECT_NE(testing::read_text(out / "replay.md").find("with --set device.friction=16"),
            std::string::npos);
  ASSERT_EQ(prov["recordings"].size(), 1u);
  const nlohmann::json& f = prov["recordings"][0];
  EXPECT_EQ(f["file"], rec.csv_path);
  EXPECT_EQ(f["hash"], text_hash(testing::read_text(rec.csv_path)));
  EXPECT_EQ(f["toml_hash"], text_hash(testing::read_text(rec.toml_path)));
  // The replay's Markdown: 4 significant figures (the sample count is its longest number).
  EXPECT_LE(testing::max_significant_digits(testing::read_text(out / "replay.md")), 5);
  // replay.png's script: the model line before the measured points, then z and the valve.
  const std::string gp = testing::read_text(out / "replay.gp");
  ASSERT_FALSE(gp.empty()) << plot_error;
  for (const std::string& line : text_lines(gp))
    if (line.rfind("plot ", 0) == 0 && line.find("'measured'") != std::string::npos)
      EXPECT_LT(line.find("'model (RMSE"), line.find("'measured'")) << line;
  EXPECT_NE(gp.find("set ylabel 'z [mm]'"), std::string::npos);
  EXPECT_NE(gp.find("'recorded valve command'"), std::string::npos);
  EXPECT_NE(gp.find("'model valve state'"), std::string::npos);
  EXPECT_EQ(testing::read_text(out / "traces" / "replay_drive.csv").rfind("t [s],z [m],", 0), 0u);
}

}  // namespace
}  // namespace paa
