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

#include "core/config.h"
#include "core/parameters.h"
#include "core/recording.h"
#include "core/text.h"
#include "core/timer.h"
#include "core/version.h"
#include "tests/diagnosis_test_sets.h"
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

// estimate_noise on AR(1) noise (issue 11, the 50 Hz no-effect sets' chi^2/N of 2-4): the
// 5-point local quadratic's residual r = (3, -12, 18, -12, 3) / 35 is a high-pass filter, so on
// noise of lag-1 coefficient rho it reads sigma sqrt(g(rho)), g = r' R(rho) r / (1 - h) =
// 1 - 1.6 rho + 0.8 rho^2 - (8/35) rho^3 + (1/35) rho^4 (h = 17/35): the fast part of the noise,
// not its marginal sigma. A model at the noise level then has chi^2/N = 1 / g(rho) instead of 1
// (1.7 at rho 0.3, 6.4 at 0.76, the range of results/diagnosis/fdr.md), whatever the row rate.
// Measured on the false-discovery sets with the truth device replayed (scratch, issue 11 C):
// AR(1) off, the sets' final chi^2/N fell from 0.9-2.8 to 0.6-0.9; the marginal sigma could
// not be told from ~52 rows a channel at 50 Hz (a lag-difference estimate scatters by 30-60 %
// there). 3 % on 20000 samples: the MAD's sampling error is about 1 %.
TEST(EstimateNoise, ReadsTheFastPartOfColouredNoise) {
  std::mt19937_64 rng(29);
  for (double rho : {0.0, 0.3, 0.76}) {
    std::vector<double> t(20000);
    for (size_t i = 0; i < t.size(); ++i) t[i] = 20e-3 * static_cast<double>(i);
    const std::vector<double> e = ar1_noise(rng, 20000, rho, 2.0);
    const double g = 1.0 - 1.6 * rho + 0.8 * rho * rho - 8.0 / 35.0 * rho * rho * rho +
                     1.0 / 35.0 * rho * rho * rho * rho;
    EXPECT_NEAR(estimate_noise(t, e) / (2.0 * std::sqrt(g)), 1.0, 0.03) << "rho " << rho;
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

TEST(ChiSquared, TailAndQuantileMatchTabulatedValues) {
  // Tables (e.g. Abramowitz and Stegun 26.4): the 95 % points of 1 and 10 degrees, the 99.9 %
  // point of 20; two degrees are exponential, Q = exp(-x / 2).
  EXPECT_NEAR(chi_squared_tail(1.0, 3.841459), 0.05, 1e-6);
  EXPECT_NEAR(chi_squared_tail(10.0, 18.307038), 0.05, 1e-6);
  EXPECT_NEAR(chi_squared_tail(20.0, 45.314747), 0.001, 1e-8);
  for (double x : {0.1, 2.0, 30.0})
    EXPECT_NEAR(chi_squared_tail(2.0, x), std::exp(-0.5 * x), 1e-12);
  for (double dof : {1.0, 7.0, 60.0})
    for (double p : {0.3, 1e-3, 1e-7})
      EXPECT_NEAR(chi_squared_tail(dof, chi_squared_quantile(dof, p)) / p, 1.0, 1e-6)
          << dof << " " << p;
}

// Short events (issue 11 item 2): three channels of 600 samples of white noise (the residual
// in its sigma), events every 40 samples on one of them. The level is the diagnosis's at the
// default significance with 10 candidates in 3 stages, the margin its smallest decisive window.
constexpr double kShortAlpha = 6.7e-3 / 30.0;
constexpr double kShortMargin = 2.0 * 2.0 * 15.0;

std::vector<ShortEventSeries> noise_series(std::mt19937_64& rng) {
  std::normal_distribution<double> g(0.0, 1.0);
  std::vector<ShortEventSeries> out;
  for (const char* name : {"F", "p_C", "p_D"}) {
    ShortEventSeries s;
    s.group = name;
    for (int i = 0; i < 600; ++i) s.before.push_back(g(rng));
    s.after = s.before;
    out.push_back(s);
  }
  return out;
}

TEST(ShortEvents, ASpikeTrainAtKnownEventsIsLocatedAndNoiseIsNot) {
  std::mt19937_64 rng(17);
  for (int trial = 0; trial < 20; ++trial) {
    std::vector<ShortEventSeries> s = noise_series(rng);
    const ShortEvents nothing = short_events(s, 15, kShortAlpha);
    EXPECT_EQ(nothing.samples, 0);
    EXPECT_FALSE(nothing.located(kShortMargin));
    EXPECT_EQ(short_mismatch_samples(s, 6.7e-3), 0) << "trial " << trial;
    // Two samples of 5 sigma at each of 15 events, which the candidate's model predicts (its
    // residual is the noise alone): 750 chi^2 units in 30 samples.
    for (int e = 0; e < 15; ++e)
      for (int i : {40 * e + 20, 40 * e + 21}) s[0].before[static_cast<size_t>(i)] += 5.0;
    EXPECT_GT(short_mismatch_samples(s, 6.7e-3), 0) << "trial " << trial;
    const ShortEvents train = short_events(s, 15, kShortAlpha);
    EXPECT_TRUE(train.located(kShortMargin)) << "trial " << trial;
    EXPECT_EQ(train.samples, 30);
    EXPECT_EQ(train.runs, 15);
    // A candidate that removes a fifth of each spike leaves it far beyond the noise: it does not
    // explain them.
    for (int e = 0; e < 15; ++e)
      for (int i : {40 * e + 20, 40 * e + 21})
        s[0].after[static_cast<size_t>(i)] = s[0].before[static_cast<size_t>(i)] - 1.5;
    EXPECT_FALSE(short_events(s, 15, kShortAlpha).located(kShortMargin)) << "trial " << trial;
  }
}

TEST(ShortEvents, JitterSpikesAreNotLocatedByACandidateThatCannotFollowTheirSigns) {
  // Sample-time jitter at a fast change (a relay stand's valve transient): a sample of slope y'
  // carries sigma_t y' more, of random sign; here 8 noise sigmas at 15 fast samples a channel,
  // counted in the sensor's noise alone (the worst case: the timing noise not estimated,
  // Problem::refine_timing). A candidate acts at those samples with one fitted size (a valve or
  // channel delay shifts every transient the same way): least squares on the residual, c = its
  // mean there. It removes next to nothing of spikes of random sign, and what they leave stays
  // far beyond the noise; the same candidate on spikes of one sign (an effect it models)
  // locates them.
  std::mt19937_64 rng(23);
  std::normal_distribution<double> g(0.0, 1.0);
  const auto fitted = [](std::vector<ShortEventSeries> s, const std::vector<size_t>& at) {
    double sum = 0.0;
    for (const ShortEventSeries& c : s)
      for (size_t i : at) sum += c.before[i];
    const double c = sum / static_cast<double>(s.size() * at.size());
    for (ShortEventSeries& ch : s)
      for (size_t i : at) ch.after[i] = ch.before[i] - c;
    return short_events(s, 15, kShortAlpha);
  };
  std::vector<size_t> fast;
  for (int e = 0; e < 15; ++e) fast.push_back(static_cast<size_t>(40 * e + 7));
  int jitter_located = 0, train_located = 0;
  for (int trial = 0; trial < 20; ++trial) {
    std::vector<ShortEventSeries> jitter = noise_series(rng), train = jitter;
    for (size_t c = 0; c < jitter.size(); ++c) {
      for (size_t i : fast) {
        jitter[c].before[i] += 8.0 * g(rng);
        train[c].before[i] += 8.0;
      }
    }
    const ShortEvents j = fitted(jitter, fast);
    if (j.samples > 0) {
      EXPECT_GT(j.after, j.level) << "trial " << trial;
    }
    jitter_located += j.located(kShortMargin);
    train_located += fitted(train, fast).located(kShortMargin);
  }
  EXPECT_EQ(jitter_located, 0);
  EXPECT_EQ(train_located, 20);
}

TEST(ShortEvents, ColouredNoiseCountsInItsMarginalSigmaAndLongRunsAreTheWindows) {
  // AR(1) noise at rho 0.76 in the diagnosis's sigma, the fast part (estimate_noise reads 0.39
  // of the marginal sigma): a candidate that fitted 20 isolated samples away (each farther than
  // that sigma) would remove 6.6 chi^2 units a sample counted in it, 130 in all, a located
  // short mismatch; in the marginal noise it is noise.
  std::mt19937_64 rng(31);
  int located = 0;
  for (int trial = 0; trial < 20; ++trial) {
    ShortEventSeries s;
    s.group = "p_C";
    for (double e : ar1_noise(rng, 1000, 0.76, 1.0 / 0.39)) s.before.push_back(e);
    s.after = s.before;
    int moved = 0;
    for (int e = 0; e < 20; ++e) {
      const size_t i = static_cast<size_t>(50 * e + 25);
      if (std::abs(s.before[i]) > 1.0) ++moved;
      s.after[i] = 0.0;
    }
    const ShortEvents se = short_events({s}, 15, kShortAlpha);
    EXPECT_EQ(se.samples, moved);
    located += se.located(kShortMargin);
  }
  EXPECT_EQ(located, 0);
  // A change over 15 samples or more is not a short event, whatever its size.
  ShortEventSeries s;
  s.group = "F";
  s.before.assign(100, 0.0);
  s.after.assign(100, 0.0);
  for (int i = 30; i < 45; ++i) s.before[static_cast<size_t>(i)] = 10.0;
  EXPECT_EQ(short_events({s}, 15, kShortAlpha).samples, 0);
  for (int i = 44; i < 45; ++i) s.before[static_cast<size_t>(i)] = 0.0;
  EXPECT_EQ(short_events({s}, 15, kShortAlpha).samples, 14);
}

using testing::one_recording;
using testing::short_set;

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
  // At the noise level: chi^2/N about 1 (the noise is estimated on the model's residual; on the
  // raw channels it ran 8-14x high at 50 Hz, so chi^2/N far below).
  EXPECT_LT(r.final_chi2 / static_cast<double>(r.samples), 1.5);
}

// The noise of a 50 Hz relay stand (issue 11): a valve transient there spans a few rows, which
// a 5-row local quadratic of the raw channel reads as noise (p_C 8-14x its sigma in fdr.md's
// 50 Hz sets). The diagnosis estimates the noise on the residual of the baseline, which replays
// the recorded valve command, so the relay structure is not noise: every channel within 30 % of
// its white noise's sigma (SyntheticNoise: F 3 N, p 2 kPa, T 0.3 K). The recorded z is exact
// here: its noise (20 um, raw at 50 Hz) drives the model and is noise of the residual as well
// (p_D moves by kappa p (A - A_r) / V_D, some 1 kPa per 20 um), which the fit sees but the
// sensor's sigma does not count.
TEST(Diagnose, TheNoiseOfAFiftyHertzRelayStandIsNotItsSwitching) {
  const Device nominal = default_config().device;
  Device truth = nominal;
  truth.heat_transfer_coefficient = 25.0;  // mis-set: a smooth mismatch of the baseline
  SyntheticNoise noise;
  noise.row_period = 20e-3;
  noise.temperature_every = 1;
  noise.z = 0.0;
  std::mt19937_64 rng(21);
  const std::string dir = testing::fresh_dir("fifty_hz_noise").string();
  for (SyntheticTest st : three_test_program()) {
    // Ten cycles, some 500 rows a channel: the MAD of 50 rows alone scatters by about 20 %.
    st.cycles = 10;
    write_recording(synthesize_recording(st, nominal, truth, EffectValues{},
                                         testing::truth_options(), noise, rng),
                    dir);
  }
  const std::vector<Recording> set = load_recording_set(dir);
  DiagnosisOptions opt;  // the noise is estimated before any fit: one cheap candidate, no loop
  opt.candidates = {"seal_leakage"};
  opt.validate = false;
  opt.max_iterations = 2;
  opt.max_effects = 0;
  const DiagnosisReport r = diagnose(set, opt);
  const std::map<std::string, double> sigma = {
      {"F", noise.F}, {"p_C", noise.p}, {"p_D", noise.p}, {"T_C", noise.T}, {"T_D", noise.T}};
  double raw_worst = 0.0;
  for (const Recording& rec : set) {
    for (const auto& [ch, sd] : sigma) {
      const double est = r.noise.at(rec.name + ".csv").at(ch);
      EXPECT_NEAR(est / sd, 1.0, 0.30) << rec.name << " " << ch;
      const Channel& c = rec.channels.at(ch);
      raw_worst = std::max(raw_worst, estimate_noise(c.t, c.value) / sd);
    }
  }
  // The raw channels' estimate is what the diagnosis used to take: far off on this set.
  std::printf("50 Hz relay stand: raw-channel noise estimate up to %.1f x sigma\n", raw_worst);
  EXPECT_GT(raw_worst, 1.3);
}

// Issue 11, errors in the time variable: the same 50 Hz relay stand (truth with alpha mis-set,
// no effect) sampled at times jittered by 2 % of a row (SyntheticNoise::jitter) and by none.
// The diagnosis reads each recording's timing noise sigma_t off the recalibrated model's
// residual: within a factor 2 of the truth with jitter (its slope proxy, the larger one-sided
// difference, is what sigma_t is fitted against, so the figure is not exactly the clock's), and
// a small fraction of it without; and with it the calibrated model's chi^2 per sample is that
// of the noise (a model right up to noise leaves chi^2/N about 1, the jitter unweighted leaves
// more), the sign that the weights account for the error.
TEST(Diagnose, ReadsTheSampleTimeJitterOfAFiftyHertzStand) {
  const Device nominal = default_config().device;
  Device truth = nominal;
  truth.heat_transfer_coefficient = 25.0;
  DiagnosisOptions opt;  // the noise and timing before any effect: one cheap candidate, no loop
  opt.candidates = {"seal_leakage"};
  opt.validate = false;
  opt.max_iterations = 4;
  opt.max_effects = 0;
  for (const double jitter : {0.02, 0.0}) {
    SyntheticNoise noise;
    noise.row_period = 20e-3;
    noise.temperature_every = 1;
    noise.z = 0.0;
    noise.jitter = jitter * noise.row_period;
    std::mt19937_64 rng(23);
    const std::string dir = testing::fresh_dir(fmt::format("jitter_{}", jitter)).string();
    for (SyntheticTest st : three_test_program()) {
      st.cycles = 10;
      write_recording(synthesize_recording(st, nominal, truth, EffectValues{},
                                           testing::truth_options(), noise, rng),
                      dir);
    }
    const std::vector<Recording> set = load_recording_set(dir);
    const DiagnosisReport r = diagnose(set, opt);
    const double chi2_per_sample = r.calibrated_chi2 / static_cast<double>(r.samples);
    for (const Recording& rec : set) {
      const double est = r.timing_noise.at(rec.name + ".csv");
      std::printf("jitter %.3g s: %s sigma_t %.3g s, calibrated chi2/N %.3f\n", noise.jitter,
                  rec.name.c_str(), est, chi2_per_sample);
      if (jitter > 0.0) {
        EXPECT_GT(est, 0.5 * noise.jitter) << rec.name;
        EXPECT_LT(est, 2.0 * noise.jitter) << rec.name;
      } else {
        EXPECT_LT(est, 0.2 * 0.02 * noise.row_period) << rec.name;
      }
    }
    EXPECT_LT(chi2_per_sample, 1.3) << "jitter " << jitter;
  }
}

// Issue 11: at 50 Hz the model is not what keeps the no-effect sets above chi^2/N 1. The truth
// device (alpha and friction mis-set against the toml, Coulomb smoothed at 40 mm/s, the truth
// by CVODE at 1e-12) replayed with the diagnosis's model and measurement chain (fast path at
// 1e-9, the recorded z through its natural spline, the recorded valve command) on noiseless
// 50 Hz recordings of the three tests reproduces every channel within a hundredth of the
// false-discovery study's sigmas (F 3 N, p 2 kPa, T 0.3 K); measured 2.4e-5 N, 0.026 Pa,
// 5e-6 K at most. The 11-row drive smoothing the diagnosis had at 50 Hz (0.2 s, rounding the
// reversals by 2 mm) leaves 36-44 N and 15-47 kPa on the triangles: the test tells a drive
// reconstruction that rounds the motion.
TEST(Replay, TheTruthReplayedOnAFiftyHertzDriveIsTheTruth) {
  const Device nominal = default_config().device;
  Device truth = nominal;
  truth.heat_transfer_coefficient = 24.0;
  truth.friction = 1.3 * nominal.friction;
  ModelOptions truth_options;
  truth_options.friction_smoothing_speed = 0.04;
  SyntheticNoise noise;
  noise.row_period = 20e-3;
  noise.temperature_every = 1;
  noise.z = noise.F = noise.p = noise.T = 0.0;
  noise.truth_on_cvode = true;
  std::mt19937_64 rng(3);
  DiagnosisOptions opt;
  opt.friction_smoothing_speed = truth_options.friction_smoothing_speed;
  DiagnosisOptions rounded = opt;
  rounded.drive_smoothing_span = 0.2;
  const std::map<std::string, double> sigma = {
      {"F", 3.0}, {"p_C", 2e3}, {"p_D", 2e3}, {"T_C", 0.3}, {"T_D", 0.3}};
  double worst_rounded = 0.0;
  for (const SyntheticTest& st : three_test_program()) {
    const Recording rec =
        synthesize_recording(st, nominal, truth, EffectValues{}, truth_options, noise, rng);
    Config model = rec.config;
    model.device = truth;
    const ReplayResult r = replay_recording(model, rec, opt);
    ASSERT_TRUE(r.ok) << r.failure;
    const ReplayResult rr = replay_recording(model, rec, rounded);
    ASSERT_TRUE(rr.ok) << rr.failure;
    for (const auto& [ch, sd] : sigma) {
      std::printf("50 Hz truth replayed, %s %s: RMSE %.3g (drive smoothed over 0.2 s: %.3g)\n",
                  st.name.c_str(), ch.c_str(), r.rmse.at(ch), rr.rmse.at(ch));
      EXPECT_LT(r.rmse.at(ch), 0.01 * sd) << st.name << " " << ch;
      worst_rounded = std::max(worst_rounded, rr.rmse.at(ch) / sd);
    }
  }
  EXPECT_GT(worst_rounded, 0.5);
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

TEST(Diagnose, NamesTheLeakValidatesItAndRanksTheMismatchWindows) {
  EffectValues e;
  e.set(effect_parameter("seal_leakage.leak_area"), 8e-8);
  DiagnosisOptions opt;
  opt.candidates = {"seal_leakage", "rod_leakage"};
  const DiagnosisReport r =
      diagnose(short_set(e, 25.0, 9, testing::fresh_dir("format").string()), opt);
  EXPECT_EQ(r.recordings.size(), 3u);
  ASSERT_EQ(r.effects.size(), 1u) << r.verdict;
  EXPECT_EQ(r.effects[0].id, "seal_leakage");
  // Three recordings: the effect was checked on each one held out, and says so.
  ASSERT_TRUE(r.effects[0].validated.has_value());
  EXPECT_TRUE(*r.effects[0].validated);
  EXPECT_NE(r.verdict.find("predicts held-out recordings better"), std::string::npos) << r.verdict;
  EXPECT_EQ(r.verdict.find("nothing was validated"), std::string::npos) << r.verdict;
  EXPECT_EQ(r.verdict.rfind("Missing from the model: seal_leakage", 0), 0u) << r.verdict;
  EXPECT_EQ(r.baseline_rmse.count("p_C"), 1u);
  EXPECT_EQ(r.calibrated_parameters.count("heat_transfer_coefficient"), 1u);
  // Mismatch windows of the baseline are labelled and ranked by size.
  ASSERT_FALSE(r.mismatch.empty());
  for (size_t i = 1; i < r.mismatch.size(); ++i)
    EXPECT_GE(r.mismatch[i - 1].size_in_noise, r.mismatch[i].size_in_noise);
  EXPECT_FALSE(r.mismatch[0].phase.empty());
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
  // Every name it reports (the per-recording temperatures among them) has the unit of the
  // registry key it set.
  for (const auto& entry : r.calibrated_parameters) {
    const std::string& name = entry.first;
    const std::string key = name.rfind("temperature_C0:", 0) == 0   ? "initial.temperature_C"
                            : name.rfind("temperature_D0:", 0) == 0 ? "initial.temperature_D"
                                                                    : "device." + name;
    ASSERT_NE(find_parameter(key), nullptr) << name;
    EXPECT_EQ(unit_of("", name), find_parameter(key)->unit) << name;
  }
  for (const FittedEffect& f : r.effects) {
    for (const auto& entry : f.parameters) {
      EXPECT_EQ(unit_of(f.id, entry.first),
                find_parameter("effects." + f.id + "." + entry.first)->unit)
          << entry.first;
    }
  }
}

TEST(DiagnosisUnits, EveryNameTheDiagnosisReportsHasItsRegistryUnit) {
  // Effect parameters, also as "<name>:<acquisition>" (an acquisition effect fitted per
  // acquisition): the unit of kEffectParameters, never "-" (none of them is a pure number).
  for (const EffectParameterSpec& ps : kEffectParameters) {
    const std::string key = fmt::format("effects.{}.{}", ps.effect, ps.name);
    EXPECT_EQ(unit_of(ps.effect, ps.name), ps.unit) << key;
    EXPECT_EQ(unit_of(ps.effect, std::string(ps.name) + ":acq_2"), ps.unit) << key;
    EXPECT_EQ(&diagnosis_parameter(ps.effect, ps.name), find_parameter(key)) << key;
    EXPECT_NE(std::string(ps.unit), "-") << key;
  }
  // wall_heating's parameters had "-" from the former hand-written list.
  EXPECT_EQ(unit_of("wall_heating", "heat_capacity"), "J/K");
  EXPECT_EQ(unit_of("wall_heating", "conductance"), "W/K");
  // The nominal parameters: the unit of the registry key each sets; "-" only for a key whose
  // registry unit is "-" (a pure number: the discharge coefficient).
  for (const NominalParameterName& n : kDiagnosisNominals) {
    const ParameterSpec* spec = find_parameter(n.key);
    ASSERT_NE(spec, nullptr) << n.key;
    EXPECT_EQ(&diagnosis_parameter("", n.name), spec) << n.name;
    EXPECT_EQ(unit_of("", std::string(n.name) + ":tri_300N.csv"), spec->unit) << n.name;
  }
  EXPECT_EQ(unit_of("", "heat_transfer_coefficient"), "W/(m^2 K)");
  EXPECT_EQ(unit_of("", "friction"), "N");
  EXPECT_EQ(unit_of("", "temperature_D0:x.csv"), "K");
  EXPECT_EQ(unit_of("", "discharge_coefficient"), "-");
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
  for (const CandidateScore& c : r.candidates) EXPECT_FALSE(c.validated.has_value()) << c.id;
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
}

TEST(EffectRegistry, RivalsAreEffectsOrParameterKeysAndEveryEffectHasASeparatingTest) {
  for (const EffectSpec& e : kEffects) {
    EXPECT_GT(std::string(e.separating_test).size(), 10u) << e.id;
    std::string w;
    for (const char* c = e.rivals;; ++c) {
      if (*c == ' ' || *c == 0) {
        if (!w.empty()) {
          EXPECT_TRUE(find_effect(w) >= 0 || find_parameter(w) != nullptr) << e.id << ": " << w;
        }
        w.clear();
        if (*c == 0) break;
      } else {
        w += *c;
      }
    }
  }
}

// stribeck_friction is breakaway friction above the Coulomb level (RECORDINGS.md): the fit is of
// the excess F_s - f_f >= 0 over the jointly fitted friction (EffectParameterSpec::fitted_over),
// so that a truth whose friction dips below f_f at low speed (F_s = 1 N against f_f = 15 N over
// 0.1 m/s, which the recalibrated Coulomb model leaves as windows at every reversal) cannot be
// fitted by it with F_s < f_f, and the report, like the calibrated model, carries F_s itself.
TEST(Diagnose, TheStribeckFitStaysAtOrAboveTheCoulombLevel) {
  EffectValues dip;
  dip.set(effect_parameter("stribeck_friction.breakaway_force"), 1.0);
  dip.set(effect_parameter("stribeck_friction.stribeck_speed"), 0.1);
  DiagnosisOptions opt;
  opt.candidates = {"stribeck_friction"};
  const DiagnosisReport r =
      diagnose(short_set(dip, 25.0, 31, testing::fresh_dir("stribeck_dip").string()), opt);
  std::printf("dip: %s\n", r.verdict.c_str());
  ASSERT_FALSE(r.stopped_at_noise_level) << "the dip left no window: the test shows nothing";
  ASSERT_FALSE(r.candidates.empty());
  for (const CandidateScore& c : r.candidates) {
    if (c.status == "failed") continue;
    const double F_s = c.parameters.at("breakaway_force"), f_f = c.parameters.at("friction");
    std::printf("candidate %s: F_s = %.4g N, f_f = %.4g N, v_st = %.4g m/s\n", c.id.c_str(), F_s,
                f_f, c.parameters.at("stribeck_speed"));
    EXPECT_GE(F_s, f_f * (1.0 - 1e-12)) << c.id;
  }
  constexpr int kBreakaway = effect_parameter("stribeck_friction.breakaway_force");
  for (const FittedEffect& e : r.effects) {
    if (e.id != "stribeck_friction") continue;
    EXPECT_GE(e.parameters.at("breakaway_force"), r.final_parameters.at("friction") * (1 - 1e-12));
    EXPECT_DOUBLE_EQ(r.calibrated_model.effects[kBreakaway], e.parameters.at("breakaway_force"));
    EXPECT_DOUBLE_EQ(r.calibrated_model.device.friction, r.final_parameters.at("friction"));
  }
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
