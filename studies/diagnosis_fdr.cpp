// The false-discovery study of `paa diagnose` (studies/diagnosis_fdr.h).
#include "studies/diagnosis_fdr.h"

#include <fmt/format.h>

#include <random>

#include "core/check.h"
#include "core/config.h"
#include "core/effects.h"
#include "core/text.h"

namespace paa {

namespace {

// One set: its truth and nuisances drawn from `rng`, made, and diagnosed blind.
FdrSetResult run_set(const std::string& name, int effect, bool fast_stand, unsigned long seed,
                     int threads) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  FdrSetResult out;
  out.name = name;
  out.seed = seed;
  const Device nominal = default_config().device;
  // Two nominal parameters mis-set at once (assumed ranges: alpha -25..+35 %, friction
  // -30..+40 % of nominal, what a handbook value and a seal catalogue leave open).
  Device truth = nominal;
  truth.heat_transfer_coefficient = nominal.heat_transfer_coefficient * (0.75 + 0.6 * u(rng));
  truth.friction = nominal.friction * (0.7 + 0.7 * u(rng));
  EffectValues effects;
  if (effect >= 0) {
    out.true_effect = kEffects[effect].id;
    const ParameterSpan span = effect_parameters(effect);
    for (int i = span.first; i < span.first + span.count; ++i)
      effects.set(i, kEffectParameters[i].proof);
  }
  // Coulomb friction of the truth smoothed at 5..50 mm/s (the diagnosis assumes 20 mm/s).
  ModelOptions truth_options;
  truth_options.friction_smoothing_speed = 0.005 + 0.045 * u(rng);
  SyntheticNoise noise;
  noise.row_period = fast_stand ? 1e-3 : 20e-3;
  noise.temperature_every = fast_stand ? 10 : 1;  // assumed: a 50 Hz logger logs T every row
  noise.colour = 0.3 + 0.5 * u(rng);
  // Resolution of a 12-bit converter over 0..2 MPa, 0..2 kN and 250..420 K (assumed ranges).
  noise.quantum_p = 2e6 / 4096.0;
  noise.quantum_F = 2e3 / 4096.0;
  noise.quantum_T = 170.0 / 4096.0;
  noise.jitter = 0.02 * noise.row_period;
  noise.truth_on_cvode = true;
  out.row_rate = 1.0 / noise.row_period;
  out.nuisances =
      fmt::format("alpha {} W/(m^2 K), friction {} N, v_s {} m/s, AR(1) {:.2f}",
                  table_number(truth.heat_transfer_coefficient), table_number(truth.friction),
                  table_number(truth_options.friction_smoothing_speed), noise.colour);
  // Three tests per set (two triangles at one speed and a sine, as the identification tests).
  std::vector<Recording> recs;
  for (const SyntheticTest& t : three_test_program())
    recs.push_back(synthesize_recording(t, nominal, truth, effects, truth_options, noise, rng));
  DiagnosisOptions opt;
  opt.threads = threads;
  const DiagnosisReport rep = diagnose(recs, opt);
  for (const FittedEffect& e : rep.effects) {
    out.named.push_back(e.id);
    if (e.id == out.true_effect)
      out.right_found = true;
    else
      ++out.false_names;
  }
  out.unexplained = rep.unexplained;
  out.seconds = rep.seconds;
  return out;
}

}  // namespace

FdrSetResult run_fdr_set(const FdrSpec& spec, int k) {
  PAA_CHECK(k >= 0 && k < 2 * spec.sets, "a set of the study");
  const std::vector<std::string>& ids = effect_ids();
  const bool single = k >= spec.sets;
  const int j = single ? k - spec.sets : k;
  const int effect = single ? find_effect(ids[static_cast<size_t>(j) % ids.size()]) : -1;
  const std::string name = fmt::format("{}_{:02d}", single ? kEffects[effect].id : "none", j + 1);
  return run_set(name, effect, j % 2 == 0, spec.seed + static_cast<unsigned long>(k), spec.threads);
}

FdrResult run_diagnosis_fdr(const FdrSpec& spec, const JobContext& context) {
  FdrResult r;
  r.spec = spec;
  const int total = 2 * spec.sets;
  double elapsed = 0.0;
  for (int k = 0; k < total; ++k) {
    r.sets.push_back(run_fdr_set(spec, k));
    const FdrSetResult& s = r.sets.back();
    // Progress (issue 8): the time left assumes the remaining sets cost what the done ones did
    // on average.
    elapsed += s.seconds;
    const double left = elapsed / (k + 1) * (total - k - 1);
    context.say(fmt::format("[{}/{}] {}: named [{}], {} false, {:.1f} s; about {:.0f} s left",
                            k + 1, total, s.name, fmt::join(s.named, ","), s.false_names, s.seconds,
                            left));
  }
  return r;
}

}  // namespace paa
