// Tests of app/diagnosis_report.h: what is written of a diagnosis (report.json, report.md, the
// traces and plots, calibrated.toml and its round trip through the config reader and a replay),
// on the short synthetic sets of tests/diagnosis_test_sets.h. The diagnosis's values:
// tests/studies/diagnosis_test.cpp.
#include "app/diagnosis_report.h"

#include <fmt/format.h>
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <map>
#include <nlohmann/json.hpp>
#include <string>

#include "app/report_json.h"
#include "core/config.h"
#include "core/parameters.h"
#include "core/recording.h"
#include "core/text.h"
#include "core/version.h"
#include "studies/diagnosis.h"
#include "tests/diagnosis_test_sets.h"
#include "tests/test_support.h"

namespace paa {
namespace {

using testing::one_recording;
using testing::short_set;

TEST(DiagnosisReport, FollowsTheRecordingsFormat) {
  EffectValues e;
  e.set(effect_parameter("seal_leakage.leak_area"), 8e-8);
  DiagnosisOptions opt;
  opt.candidates = {"seal_leakage", "rod_leakage"};
  const std::string set_dir = testing::fresh_dir("format").string();
  const DiagnosisReport r = diagnose(short_set(e, 25.0, 9, set_dir), opt);
  const nlohmann::json j = nlohmann::json::parse(report_json(r));
  EXPECT_EQ(j["format"], "paa-diagnosis/1");
  // Provenance (issue 13 section 3): the program, and the set's files with their own hashes.
  const nlohmann::json& prov = j["provenance"];
  // The block simulate and optimize carry (provenance_json), the recordings beside it.
  const nlohmann::json block = provenance_json(Config{});
  for (const auto& item : block.items()) EXPECT_TRUE(prov.contains(item.key())) << item.key();
  EXPECT_EQ(prov["version"], version_number());
  EXPECT_EQ(prov["commit"], build_commit());
  EXPECT_EQ(prov["input"], set_dir);
  ASSERT_EQ(prov["recordings"].size(), 3u);  // the csv and toml of each recording
  for (const nlohmann::json& f : prov["recordings"]) {
    const std::string csv = f["file"], toml = f["toml"];
    EXPECT_EQ(f["hash"], text_hash(testing::read_text(csv))) << csv;
    EXPECT_EQ(f["toml_hash"], text_hash(testing::read_text(toml))) << toml;
  }
  EXPECT_TRUE(prov["input_hash"].is_string());
  EXPECT_TRUE(prov["seed"].is_null());
  // The Markdown report: 4 significant figures, no float artefact nor 17-digit number.
  const std::string md = report_markdown(r);
  // At most 6: the sample count N (about 2e4 here) is the longest number an honest table of
  // this set holds; an artefact has 16 or 17.
  EXPECT_LE(testing::max_significant_digits(md), 6) << md;
  EXPECT_EQ(testing::max_significant_digits("8.846200000000001e-05 and 259800"), 16);
  EXPECT_NE(md.find("| p_C [kPa] |"), std::string::npos);
  // The files and plots (app/diagnosis_report.h write_diagnosis; one recording plotted).
  const std::filesystem::path out = testing::fresh_dir("format_out");
  write_diagnosis(r, out.string(), 1);
  const std::string stem = r.recordings.front().substr(0, r.recordings.front().rfind('.'));
  EXPECT_EQ(
      testing::read_text(out / "traces" / (stem + "_p_C.csv")).rfind("t [s],measured [Pa],", 0),
      0u);
  EXPECT_EQ(testing::read_text(out / "traces" / (stem + "_drive.csv"))
                .rfind("t [s],z [m],valve_model [-]\n", 0),
            0u);
  const std::string gp = testing::read_text(out / (stem + ".gp"));
  // Every channel's plot draws the model lines first and the measured points last.
  size_t channel_plots = 0;
  for (const std::string& line : text_lines(gp)) {
    if (line.rfind("plot ", 0) != 0 || line.find("'measured'") == std::string::npos) continue;
    ++channel_plots;
    EXPECT_LT(line.find("'final model'"), line.find("'measured'")) << line;
    EXPECT_LT(line.find("'baseline (nominal)'"), line.find("'measured'")) << line;
  }
  EXPECT_EQ(channel_plots, r.baseline_rmse.size());
  // The displacement and valve panels, the key outside the data, units on the axes.
  EXPECT_NE(gp.find("set ylabel 'z [mm]'"), std::string::npos);
  EXPECT_NE(gp.find("set ylabel 'valve [-]'"), std::string::npos);
  EXPECT_NE(gp.find("'recorded valve command'"), std::string::npos);
  EXPECT_NE(gp.find("'model valve state'"), std::string::npos);
  EXPECT_NE(gp.find("set key outside"), std::string::npos);
  EXPECT_NE(gp.find("set ylabel 'p_C [kPa]'"), std::string::npos);
  EXPECT_EQ(j["recordings"].size(), 3u);
  for (const char* key :
       {"baseline", "calibrated", "mismatch", "effects", "final", "candidates", "unexplained"})
    EXPECT_TRUE(j.contains(key)) << key;
  EXPECT_TRUE(j["baseline"]["rmse"].contains("p_C"));
  EXPECT_TRUE(j["calibrated"]["parameters"].contains("heat_transfer_coefficient"));
  ASSERT_EQ(j["effects"].size(), 1u);
  EXPECT_EQ(j["effects"][0]["id"], "seal_leakage");
  // Three recordings: the effect was checked on each one held out, and says so.
  EXPECT_EQ(j["effects"][0]["validated"], true);
  EXPECT_GT(j["effects"][0]["heldout_gain"].get<double>(), opt.significance);
  EXPECT_EQ(j["validation"]["held_out"], true);
  EXPECT_NE(r.verdict.find("predicts held-out recordings better"), std::string::npos) << r.verdict;
  EXPECT_EQ(r.verdict.find("nothing was validated"), std::string::npos) << r.verdict;
  EXPECT_TRUE(j["effects"][0]["uncertainty"].contains("leak_area"));
  // improvement = 1 - final / baseline per channel.
  const double imp = j["final"]["improvement"]["p_C"];
  EXPECT_NEAR(imp, 1.0 - r.final_rmse.at("p_C") / r.baseline_rmse.at("p_C"), 1e-12);
  // Mismatch windows of the baseline are labelled and ranked by size.
  ASSERT_FALSE(r.mismatch.empty());
  for (size_t i = 1; i < r.mismatch.size(); ++i)
    EXPECT_GE(r.mismatch[i - 1].size_in_noise, r.mismatch[i].size_in_noise);
  EXPECT_FALSE(r.mismatch[0].phase.empty());
  EXPECT_EQ(report_markdown(r).rfind("# Diagnosis\n\n**Verdict.** Missing from the model: "
                                     "seal_leakage",
                                     0),
            0u);
  EXPECT_THROW(diagnose({}, opt), std::invalid_argument);
  opt.candidates = {"warp_drive"};
  EXPECT_THROW(diagnose(short_set(e, 25.0, 9, testing::fresh_dir("format").string()), opt),
               std::invalid_argument);
}

// What report.json and report.md say of a diagnosis of one recording (nothing validated) and of
// a confounded pair (the values: tests/studies/diagnosis_test.cpp).
TEST(DiagnosisReport, SaysWhatWasNotValidatedAndWhatIsConfounded) {
  EffectValues leak;
  leak.set(effect_parameter("seal_leakage.leak_area"), 8e-8);
  DiagnosisOptions opt;
  opt.candidates = {"seal_leakage", "rod_leakage"};
  const DiagnosisReport one = diagnose(one_recording(leak, 9, "one"), opt);
  ASSERT_EQ(one.effects.size(), 1u) << one.verdict;
  const nlohmann::json j = nlohmann::json::parse(report_json(one));
  EXPECT_TRUE(j["effects"][0]["validated"].is_null());
  EXPECT_TRUE(j["effects"][0]["heldout_gain"].is_null());
  EXPECT_EQ(j["validation"]["held_out"], false);
  for (const auto& c : j["candidates"]) EXPECT_TRUE(c["validated"].is_null()) << c.dump();

  EffectValues viscous;
  viscous.set(effect_parameter("viscous_friction.damping"), 200.0);
  opt.candidates = {"viscous_friction", "seal_leakage"};
  const DiagnosisReport pair = diagnose(one_recording(viscous, 31, "friction_pair"), opt);
  ASSERT_EQ(pair.effects.size(), 1u) << pair.verdict;
  ASSERT_EQ(pair.effects[0].confounded.size(), 1u) << pair.verdict;
  EXPECT_NE(report_markdown(pair).find("## What the data cannot tell apart"), std::string::npos);
  const nlohmann::json k = nlohmann::json::parse(report_json(pair));
  EXPECT_EQ(k["effects"][0]["confounded"][0]["rival"], "device.friction");
}

// The set's RMSE per channel from the replays of its recordings (sqrt of the sample-weighted
// mean square).
std::map<std::string, double> replayed_rmse(const Config& model, const std::vector<Recording>& set,
                                            bool fit_acquisition = false) {
  std::map<std::string, double> sum;
  std::map<std::string, long> count;
  for (const Recording& r : set) {
    const ReplayResult rr = replay_recording(model, r, DiagnosisOptions{}, fit_acquisition);
    EXPECT_TRUE(rr.ok) << rr.failure;
    for (const auto& [ch, v] : rr.rmse) {
      sum[ch] += v * v * static_cast<double>(rr.samples.at(ch));
      count[ch] += rr.samples.at(ch);
    }
  }
  std::map<std::string, double> out;
  for (const auto& [ch, s] : sum) out[ch] = std::sqrt(s / static_cast<double>(count.at(ch)));
  return out;
}

TEST(CalibratedModel, RoundTripsThroughItsFileAndReplaysToTheFinalResidual) {
  // A device effect and an acquisition effect of one acquisition (the synthetic stand): both in
  // the file's tables; the nominal values as fitted.
  EffectValues e;
  e.set(effect_parameter("seal_leakage.leak_area"), 8e-8);
  e.set(effect_parameter("channel_delay.delay_p"), 0.01);
  const std::string dir = testing::fresh_dir("set").string();
  const std::vector<Recording> set = short_set(e, 25.0, 9, dir);
  DiagnosisOptions opt;
  opt.candidates = {"channel_delay", "seal_leakage"};
  const DiagnosisReport r = diagnose(set, opt);
  ASSERT_EQ(r.effects.size(), 2u) << r.verdict;
  const std::string text = calibrated_toml(r);
  EXPECT_NE(text.find("is the acquisition of"), std::string::npos) << text;
  const Config back = parse_config(text, "calibrated.toml");
  EXPECT_EQ(back.effects, r.calibrated_model.effects);
  EXPECT_EQ(back.device.heat_transfer_coefficient,
            r.final_parameters.at("heat_transfer_coefficient"));
  EXPECT_EQ(back.device.friction, r.final_parameters.at("friction"));
  EXPECT_EQ(back.effects[effect_parameter("seal_leakage.leak_area")],
            r.effects[1].parameters.at("leak_area"));
  EXPECT_TRUE(back.warnings.empty());
  // The same model, options and measurement chain: the replay is the diagnosis's final model
  // simulated again, so the RMSE agrees to rounding (1e-9 relative: the shortest round-trip
  // floats of the file are exact, the sums run in another order).
  const std::map<std::string, double> replayed = replayed_rmse(back, set);
  ASSERT_EQ(replayed.size(), r.final_rmse.size());
  for (const auto& [ch, v] : r.final_rmse) EXPECT_NEAR(replayed.at(ch) / v, 1.0, 1e-9) << ch;
}

TEST(CalibratedModel, SeveralAcquisitionsAreLeftOutOfTheTablesAndFittedOnReplay) {
  // The same set with each recording its own acquisition: the delays are per recording, so the
  // file lists them in comments only, and a replay fits the recording's own.
  EffectValues e;
  e.set(effect_parameter("channel_delay.delay_p"), 0.01);
  std::vector<Recording> set = short_set(e, 25.0, 13, testing::fresh_dir("set").string());
  for (Recording& rec : set) rec.config.acquisition.clear();
  DiagnosisOptions opt;
  opt.candidates = {"channel_delay"};
  const DiagnosisReport r = diagnose(set, opt);
  ASSERT_EQ(r.effects.size(), 1u) << r.verdict;
  EXPECT_EQ(r.effects[0].per_recording.size(), set.size());
  // report.json and report.md name each recording's own acquisition and delay (what the MBARI
  // set of tests/studies/diagnosis_acquisition_test.cpp has as values).
  const nlohmann::json j = nlohmann::json::parse(report_json(r));
  EXPECT_NEAR(j["effects"][0]["per_recording"]["tri_300N.csv"]["delay_p"].get<double>(),
              r.effects[0].per_recording.at("tri_300N.csv").at("delay_p"), 1e-12);
  EXPECT_EQ(j["acquisition"]["tri_300N.csv"], "tri_300N.csv");
  EXPECT_NE(report_markdown(r).find("| tri_300N.csv | tri_300N.csv |"), std::string::npos);
  const Config back = parse_config(calibrated_toml(r), "calibrated.toml");
  EXPECT_FALSE(back.effects.any());
  EXPECT_NE(
      calibrated_toml(r).find(fmt::format(
          " delay_p = {:.6g}\n", r.effects[0].per_recording.at("tri_300N.csv").at("delay_p"))),
      std::string::npos);
  // Fitted on each recording alone with the device held, its delay and the residual are the
  // diagnosis's (LM from the file's 0 to the same optimum: 1e-4 relative, far below the 5 %
  // a wrong delay of a tenth of a millisecond would cost here).
  const std::map<std::string, double> replayed = replayed_rmse(back, set, true);
  for (const auto& [ch, v] : r.final_rmse) EXPECT_NEAR(replayed.at(ch) / v, 1.0, 1e-4) << ch;
  const std::map<std::string, double> unfitted = replayed_rmse(back, set, false);
  EXPECT_GT(unfitted.at("p_C"), 2.0 * r.final_rmse.at("p_C"));
}

// paa diagnose --set: the overrides the recordings' tomls were read with are in the report's
// provenance (report.json's block and, through provenance_text, report.md's paragraph).
TEST(DiagnosisReportProvenance, NamesTheOverrides) {
  DiagnosisReport rep;
  rep.input = "bench";
  rep.overrides = {"device.friction=18"};
  const nlohmann::json p = diagnosis_provenance(rep);
  EXPECT_EQ(p["overrides"], nlohmann::json::array({"device.friction=18"}));
  EXPECT_EQ(p["input"], "bench");
  EXPECT_NE(provenance_text(p).find("with --set device.friction=18"), std::string::npos);
}

}  // namespace
}  // namespace paa
