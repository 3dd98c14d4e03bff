// Tests of studies/diagnosis.h: the noise estimate, the window finder, and the identification
// of concealed effects on short synthetic recording sets written and read back through
// core/recording.h.
#include "studies/diagnosis.h"

#include <fmt/format.h>
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <filesystem>
#include <map>
#include <nlohmann/json.hpp>
#include <random>

#include "app/diagnosis_report.h"
#include "core/config.h"
#include "core/parameters.h"
#include "core/recording.h"
#include "core/text.h"
#include "core/timer.h"
#include "core/version.h"
#include "tests/test_support.h"

namespace paa {
namespace {

TEST(EstimateNoise, RecoversSigmaOfWhiteNoiseOnASmoothSignal) {
  std::mt19937_64 rng(7);
  std::normal_distribution<double> g(0.0, 1.0);
  std::uniform_real_distribution<double> jitter(0.5, 1.5);
  for (double sigma : {0.3, 2e3}) {
    std::vector<double> t, x;
    double tt = 0.0;
    for (int i = 0; i < 4000; ++i) {
      tt += 1e-3 * jitter(rng);  // uneven sampling
      t.push_back(tt);
      x.push_back(5e5 * std::sin(2.0 * M_PI * 1.0 * tt) * sigma / 2e3 + sigma * g(rng));
    }
    const double est = estimate_noise(t, x);
    EXPECT_NEAR(est / sigma, 1.0, 0.10) << "sigma " << sigma;
  }
}

// AR(1) noise e_i = rho e_i-1 + u_i of marginal sigma: the w-sample mean's spread is
// sigma sqrt(F_w / w), F_w = (1+rho)/(1-rho) - 2 rho (1 - rho^w) / (w (1-rho)^2).
std::vector<double> ar1_noise(std::mt19937_64& rng, int n, double rho, double sigma) {
  std::normal_distribution<double> g(0.0, 1.0);
  std::vector<double> e(n);
  double x = sigma * g(rng);
  for (int i = 0; i < n; ++i) {
    e[i] = x;
    x = rho * x + sigma * std::sqrt(1.0 - rho * rho) * g(rng);
  }
  return e;
}

double ar1_mean_sd(double rho, double sigma, int w) {
  const double f = (1.0 + rho) / (1.0 - rho) -
                   2.0 * rho * (1.0 - std::pow(rho, w)) / (w * (1.0 - rho) * (1.0 - rho));
  return sigma * std::sqrt(f / w);
}

TEST(SmoothedNoiseSd, RecoversTheSpreadOfTheMeanOfColouredNoiseBesideASlowMismatch) {
  std::mt19937_64 rng(5);
  constexpr int kW = 15;
  // 10 % on 20000 samples: the MAD-based variances' sampling error is about 1-2 %, the rest is
  // room for the mismatch's own differences.
  constexpr double kTolerance = 0.10;
  for (double rho : {0.0, 0.3, 0.7}) {
    std::vector<double> e = ar1_noise(rng, 20000, rho, 2.0);
    const double exact = ar1_mean_sd(rho, 2.0, kW);
    EXPECT_NEAR(smoothed_noise_sd(e, kW) / exact, 1.0, kTolerance) << "rho " << rho;
    // A slow mismatch of 3 sigma (period 400 samples) hardly enters the differences.
    for (size_t i = 0; i < e.size(); ++i) e[i] += 6.0 * std::sin(2.0 * M_PI * i / 400.0);
    EXPECT_NEAR(smoothed_noise_sd(e, kW) / exact, 1.0, kTolerance) << "rho " << rho << " + slow";
  }
}

TEST(FindWindows, ColouredNoiseAloneIsNotDecisiveOnceItsColourIsCountedAndABiasStillIs) {
  std::mt19937_64 rng(13);
  const double sigma = 2.0;
  for (double rho : {0.5, 0.75}) {
    std::vector<double> t(20000), e = ar1_noise(rng, 20000, rho, sigma);
    for (size_t i = 0; i < t.size(); ++i) t[i] = i * 1e-3;
    // `noise` as the 5-point estimator gives it on such noise (it sees the fast part only).
    const double noise = estimate_noise(t, e);
    const WindowOptions wo;
    int white_decisive = 0;
    for (const MismatchWindow& w : find_windows(t, e, noise, wo)) {
      EXPECT_LT(w.size_in_smoothed_noise, wo.unexplained_size)
          << "rho " << rho << " at " << w.t_start;
      EXPECT_LE(w.size_in_smoothed_noise, w.size_in_noise);
      white_decisive += w.size_in_noise >= wo.unexplained_size;
    }
    // Counted as white noise, the same noise gives decisive windows: the colour matters.
    EXPECT_GT(white_decisive, 0) << "rho " << rho;
    // A bias of 4 smoothed-noise spreads over 0.3 s is a window.
    const double bias = 4.0 * ar1_mean_sd(rho, sigma, wo.smoothing_points) *
                        std::sqrt(static_cast<double>(wo.smoothing_points));
    for (size_t i = 0; i < t.size(); ++i)
      if (t[i] > 10.0 && t[i] < 10.3) e[i] += bias;
    bool found = false;
    for (const MismatchWindow& w : find_windows(t, e, noise, wo))
      found =
          found || (w.t_start < 10.1 && w.t_end > 10.2 && w.size_in_noise >= wo.unexplained_size);
    EXPECT_TRUE(found) << "rho " << rho;
  }
}

TEST(FindWindows, FindsAPlantedBumpAndNothingInPureNoise) {
  std::mt19937_64 rng(11);
  std::normal_distribution<double> g(0.0, 1.0);
  const double sigma = 2.0;
  std::vector<double> t, noise_only, bumped;
  for (int i = 0; i < 3000; ++i) {
    const double ti = i * 1e-3;
    t.push_back(ti);
    const double n = sigma * g(rng);
    noise_only.push_back(n);
    // A bump of 1.5 sigma height between 1.2 s and 1.4 s.
    const double bump =
        (ti > 1.2 && ti < 1.4) ? 1.5 * sigma * std::sin(M_PI * (ti - 1.2) / 0.2) : 0;
    bumped.push_back(n + bump);
  }
  EXPECT_TRUE(find_windows(t, noise_only, sigma).empty());
  const std::vector<MismatchWindow> w = find_windows(t, bumped, sigma);
  ASSERT_EQ(w.size(), 1u);
  EXPECT_GT(w[0].t_start, 1.19);
  EXPECT_LT(w[0].t_start, 1.27);
  EXPECT_GT(w[0].t_end, 1.33);
  EXPECT_LT(w[0].t_end, 1.41);
  EXPECT_NEAR(w[0].size, 1.5 * sigma, 0.5 * sigma);
}

ModelOptions truth_options() {
  ModelOptions o;
  o.friction_smoothing_speed = DiagnosisOptions().friction_smoothing_speed;
  return o;
}

// A short set: two triangles and a sine, written and read back through the real reader; a
// 1 kHz stand (temperatures every 10th row), or a slower one logging every channel every row.
std::vector<Recording> short_set(const EffectValues& truth_effects, double truth_alpha,
                                 unsigned seed, const std::string& dir, double row_period = 1e-3) {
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

struct IdentificationCase {
  std::string id;  // effect id, "none" for no effect
  EffectValues truth;
  std::string parameter;  // the parameter checked within 25 %
  double value;
};

std::vector<IdentificationCase> cases() {
  std::vector<IdentificationCase> v;
  auto add = [&](std::string id, std::string param, double value, auto set) {
    IdentificationCase c{std::move(id), EffectValues{}, std::move(param), value};
    set(c.truth);
    v.push_back(c);
  };
  // The effect sizes of the proof study (results/diagnosis/proof.md).
  add("none", "", 0.0, [](EffectValues&) {});
  add("channel_delay", "delay_p", 0.01,
      [](EffectValues& e) { e.set(effect_parameter("channel_delay.delay_p"), 0.01); });
  add("seal_leakage", "leak_area", 8e-8,
      [](EffectValues& e) { e.set(effect_parameter("seal_leakage.leak_area"), 8e-8); });
  add("rod_leakage", "leak_area", 5e-9,
      [](EffectValues& e) { e.set(effect_parameter("rod_leakage.leak_area"), 5e-9); });
  add("valve_delay", "delay", 3e-3,
      [](EffectValues& e) { e.set(effect_parameter("valve_delay.delay"), 3e-3); });
  add("viscous_friction", "damping", 200.0,
      [](EffectValues& e) { e.set(effect_parameter("viscous_friction.damping"), 200.0); });
  add("dead_volume", "volume_C", 1e-5, [](EffectValues& e) {
    e.set(effect_parameter("dead_volume.volume_C"), 1e-5);
    e.set(effect_parameter("dead_volume.volume_D"), 3e-6);
  });
  add("temperature_sensor_lag", "time_constant", 0.05, [](EffectValues& e) {
    e.set(effect_parameter("temperature_sensor_lag.time_constant"), 0.05);
  });
  add("convective_heat_transfer", "speed_coefficient", 100.0, [](EffectValues& e) {
    e.set(effect_parameter("convective_heat_transfer.speed_coefficient"), 100.0);
  });
  add("piston_inertia", "mass", 1.5,
      [](EffectValues& e) { e.set(effect_parameter("piston_inertia.mass"), 1.5); });
  return v;
}

class Identification : public ::testing::TestWithParam<IdentificationCase> {};

TEST_P(Identification, NamesTheConcealedEffectAndNothingElse) {
  const IdentificationCase& c = GetParam();
  const Stopwatch clock;
  const auto set = short_set(c.truth, 25.0, 100 + static_cast<unsigned>(c.id.size()),
                             testing::fresh_dir(c.id).string());
  const DiagnosisReport r = diagnose(set);
  const double seconds = clock.seconds();
  std::printf("%s: %s (%.1f s)\n", c.id.c_str(), r.verdict.c_str(), seconds);
  // The heat transfer coefficient was mis-set (25 true, 20 nominal): recalibrated.
  EXPECT_NEAR(r.final_parameters.at("heat_transfer_coefficient"), 25.0, 2.5);
  if (c.id == "none") {
    EXPECT_TRUE(r.effects.empty());
    EXPECT_FALSE(r.unexplained);
    // At the noise level after recalibration: no candidate is even tried (issue 11 item 2).
    EXPECT_TRUE(r.stopped_at_noise_level);
    EXPECT_TRUE(r.candidates.empty());
    return;
  }
  ASSERT_EQ(r.effects.size(), 1u) << r.verdict;
  EXPECT_EQ(r.effects[0].id, c.id);
  EXPECT_NEAR(r.effects[0].parameters.at(c.parameter) / c.value, 1.0, 0.25);
  EXPECT_GT(r.effects[0].uncertainty.at(c.parameter), 0.0);
  // Three recordings: every named effect was checked held out.
  EXPECT_EQ(r.effects[0].validated, std::optional<bool>(true));
  EXPECT_FALSE(r.unexplained);
  for (const auto& [ch, imp] : r.improvement) EXPECT_GT(imp, -0.05) << ch;
}

INSTANTIATE_TEST_SUITE_P(EveryEffect, Identification, ::testing::ValuesIn(cases()),
                         [](const auto& info) { return info.param.id; });

// A 50 Hz stand (issue 11, fdr.md's 50 Hz sets): the drive's smoothing of the recorded z spans a
// time, not a row count. Eleven rows are 10 ms at 1 kHz but 200 ms at 50 Hz, where they moved z
// at the triangles' reversals by 2 mm, and the diagnosis named channel_delay and seal_leakage
// beside the dead volume to absorb the pressures that followed.
TEST(Diagnose, AFiftyHertzStandGetsTheConcealedEffectAndNothingElse) {
  EffectValues e;
  e.set(effect_parameter("dead_volume.volume_C"), 1e-5);
  e.set(effect_parameter("dead_volume.volume_D"), 3e-6);
  const DiagnosisReport r =
      diagnose(short_set(e, 25.0, 7, testing::fresh_dir("fifty_hz").string(), 20e-3));
  std::printf("50 Hz: %s\n", r.verdict.c_str());
  ASSERT_EQ(r.effects.size(), 1u) << r.verdict;
  EXPECT_EQ(r.effects[0].id, "dead_volume");
  EXPECT_NEAR(r.effects[0].parameters.at("volume_C") / 1e-5, 1.0, 0.25);
  EXPECT_FALSE(r.unexplained);
  // At the noise level: chi^2/N about 1 or below (the noise estimate of 5-row fits at 50 Hz
  // runs high, so below).
  EXPECT_LT(r.final_chi2 / static_cast<double>(r.samples), 1.5);
}

TEST(Diagnose, FindsTwoEffectsAtOnce) {
  EffectValues e;
  e.set(effect_parameter("seal_leakage.leak_area"), 8e-8);
  e.set(effect_parameter("valve_delay.delay"), 3e-3);
  // The candidates most easily confused with the pair (the full list runs in the proof).
  DiagnosisOptions opt;
  opt.candidates = {"channel_delay", "seal_leakage", "rod_leakage", "valve_delay", "dead_volume"};
  const DiagnosisReport r =
      diagnose(short_set(e, 25.0, 5, testing::fresh_dir("two").string()), opt);
  ASSERT_EQ(r.effects.size(), 2u) << r.verdict;
  std::map<std::string, FittedEffect> by_id;
  for (const FittedEffect& f : r.effects) by_id[f.id] = f;
  ASSERT_TRUE(by_id.count("seal_leakage") && by_id.count("valve_delay")) << r.verdict;
  EXPECT_NEAR(by_id["seal_leakage"].parameters.at("leak_area") / 8e-8, 1.0, 0.25);
  EXPECT_NEAR(by_id["valve_delay"].parameters.at("delay") / 3e-3, 1.0, 0.25);
}

TEST(Diagnose, ReportFollowsTheRecordingsFormat) {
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

TEST(Diagnose, HandlesRecordingsWithoutTemperaturesOrValveCommand) {
  // No T_C, T_D (the initial chamber temperatures become unknowns of the fit) and no
  // valve column (the relay runs in closed loop from the toml's controller).
  EffectValues e;
  e.set(effect_parameter("seal_leakage.leak_area"), 8e-8);
  std::vector<Recording> set =
      short_set(e, 25.0, 21, testing::fresh_dir("no_temperature").string());
  for (Recording& r : set) {
    r.channels.erase("T_C");
    r.channels.erase("T_D");
    r.channels.erase("valve");
  }
  DiagnosisOptions opt;
  opt.candidates = {"seal_leakage", "valve_delay"};
  const DiagnosisReport r = diagnose(set, opt);
  EXPECT_EQ(r.calibrated_parameters.count("temperature_C0:tri_300N.csv"), 1u);
  EXPECT_NEAR(r.calibrated_parameters.at("temperature_C0:tri_300N.csv"), 292.0, 5.0);
  EXPECT_EQ(r.baseline_rmse.count("T_C"), 0u);
  ASSERT_FALSE(r.effects.empty()) << r.verdict;
  EXPECT_EQ(r.effects[0].id, "seal_leakage");
  EXPECT_NEAR(r.effects[0].parameters.at("leak_area") / 8e-8, 1.0, 0.25);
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

// One recording of the short set (the 300 N triangle at one speed), as a user with one test would
// have.
std::vector<Recording> one_recording(const EffectValues& truth, unsigned seed,
                                     const std::string& name) {
  for (Recording& r : short_set(truth, 25.0, seed, testing::fresh_dir(name).string()))
    if (r.name == "tri_300N") return {r};
  ADD_FAILURE() << "no tri_300N in the short set";
  return {};
}

TEST(Diagnose, OneRecordingValidatesNothingAndSaysSo) {
  EffectValues e;
  e.set(effect_parameter("seal_leakage.leak_area"), 8e-8);
  DiagnosisOptions opt;
  opt.candidates = {"seal_leakage", "rod_leakage"};
  const DiagnosisReport r = diagnose(one_recording(e, 9, "one"), opt);
  ASSERT_EQ(r.effects.size(), 1u) << r.verdict;
  EXPECT_EQ(r.effects[0].id, "seal_leakage");
  EXPECT_FALSE(r.effects[0].validated.has_value());
  EXPECT_NE(r.verdict.find("nothing was validated on held-out data (one recording"),
            std::string::npos)
      << r.verdict;
  EXPECT_EQ(r.verdict.find("held-out recordings better"), std::string::npos) << r.verdict;
  const nlohmann::json j = nlohmann::json::parse(report_json(r));
  EXPECT_TRUE(j["effects"][0]["validated"].is_null());
  EXPECT_TRUE(j["effects"][0]["heldout_gain"].is_null());
  EXPECT_EQ(j["validation"]["held_out"], false);
  for (const auto& c : j["candidates"]) EXPECT_TRUE(c["validated"].is_null()) << c.dump();
}

TEST(Diagnose, ConfoundedFrictionPairAtOneSpeedIsReportedWithTheSeparatingTest) {
  // One constant-speed triangle with viscous friction in the truth: at one speed c zdot is a
  // constant force in each stroke, the same as a larger Coulomb friction except in the short
  // blends, so the report must say the pair is confounded and that a second speed separates it.
  EffectValues e;
  e.set(effect_parameter("viscous_friction.damping"), 200.0);
  DiagnosisOptions opt;
  opt.candidates = {"viscous_friction", "seal_leakage"};
  const DiagnosisReport r = diagnose(one_recording(e, 31, "friction_pair"), opt);
  ASSERT_EQ(r.effects.size(), 1u) << r.verdict;
  ASSERT_EQ(r.effects[0].id, "viscous_friction");
  ASSERT_EQ(r.effects[0].confounded.size(), 1u) << r.verdict;
  EXPECT_EQ(r.effects[0].confounded[0].rival, "device.friction");
  EXPECT_NE(r.effects[0].confounded[0].test.find("a second speed"), std::string::npos);
  EXPECT_NE(r.verdict.find("cannot tell viscous_friction from device.friction"), std::string::npos)
      << r.verdict;
  EXPECT_NE(report_markdown(r).find("## What the data cannot tell apart"), std::string::npos);
  const nlohmann::json j = nlohmann::json::parse(report_json(r));
  EXPECT_EQ(j["effects"][0]["confounded"][0]["rival"], "device.friction");
}

TEST(EffectRegistry, RivalsAreEffectsOrParameterKeysAndEveryEffectHasASeparatingTest) {
  for (const EffectSpec& e : kEffects) {
    EXPECT_GT(std::string(e.separating_test).size(), 10u) << e.id;
    std::string w;
    for (const char* c = e.rivals;; ++c) {
      if (*c == ' ' || *c == 0) {
        if (!w.empty())
          EXPECT_TRUE(find_effect(w) >= 0 || find_parameter(w) != nullptr) << e.id << ": " << w;
        w.clear();
        if (*c == 0) break;
      } else {
        w += *c;
      }
    }
  }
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

// A withheld effect (EffectSpec::withheld) is in the registry but not in the default
// vocabulary; a caller may still name it as a candidate, and an unknown id is refused.
TEST(EffectVocabulary, AWithheldEffectIsTriedOnlyWhenNamed) {
  int withheld = 0;
  for (const EffectSpec& e : kEffects) {
    const bool in_default =
        std::find(effect_ids().begin(), effect_ids().end(), e.id) != effect_ids().end();
    const bool in_all =
        std::find(all_effect_ids().begin(), all_effect_ids().end(), e.id) != all_effect_ids().end();
    EXPECT_TRUE(in_all) << e.id;
    EXPECT_EQ(in_default, e.withheld == nullptr) << e.id;
    withheld += e.withheld ? 1 : 0;
  }
  EXPECT_EQ(all_effect_ids().size(), std::size(kEffects));
  EXPECT_EQ(effect_ids().size() + static_cast<size_t>(withheld), all_effect_ids().size());
  DiagnosisOptions opt;
  opt.candidates = {"no_such_effect"};
  EXPECT_THROW(diagnose({Recording{}}, opt), std::invalid_argument);
}

}  // namespace
}  // namespace paa
