// The false-discovery study of `paa diagnose` (studies/diagnosis_fdr.h).
#include "studies/diagnosis_fdr.h"

#include <fmt/format.h>

#include <cstdio>
#include <memory>
#include <random>

#include "core/config.h"
#include "core/effects.h"
#include "core/recording.h"
#include "core/text.h"
#include "studies/cli_checks.h"
#include "studies/io.h"
#include "studies/output_folder.h"
#include "studies/summary.h"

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

FdrResult run_diagnosis_fdr(const FdrSpec& spec,
                            const std::function<void(const std::string&)>& progress) {
  FdrResult r;
  r.spec = spec;
  const std::vector<std::string>& ids = effect_ids();
  for (int k = 0; k < 2 * spec.sets; ++k) {
    const bool single = k >= spec.sets;
    const int j = single ? k - spec.sets : k;
    const int effect = single ? find_effect(ids[static_cast<size_t>(j) % ids.size()]) : -1;
    const std::string name = fmt::format("{}_{:02d}", single ? kEffects[effect].id : "none", j + 1);
    r.sets.push_back(
        run_set(name, effect, j % 2 == 0, spec.seed + static_cast<unsigned long>(k), spec.threads));
    const FdrSetResult& s = r.sets.back();
    if (progress)
      progress(fmt::format("{}: named [{}], {} false, {:.1f} s", s.name, fmt::join(s.named, ","),
                           s.false_names, s.seconds));
  }
  return r;
}

std::string fdr_csv(const FdrResult& r) {
  CsvTable csv({"set", "seed", "stand [Hz]", "true_effect", "named_effects", "false_names [-]",
                "right_found [-]", "unexplained [-]", "nuisances", "seconds [s]"});
  for (const FdrSetResult& s : r.sets)
    csv.add_row({s.name, std::to_string(s.seed), fmt::format("{:.0f}", s.row_rate),
                 s.true_effect.empty() ? "none" : s.true_effect,
                 s.named.empty() ? "none" : fmt::format("{}", fmt::join(s.named, "+")),
                 std::to_string(s.false_names),
                 s.true_effect.empty() ? "" : (s.right_found ? "1" : "0"),
                 s.unexplained ? "1" : "0", s.nuisances, fmt::format("{:.1f}", s.seconds)});
  return csv.str();
}

std::string fdr_markdown(const FdrResult& r) {
  int none_sets = 0, none_false = 0, none_with_false = 0, single_sets = 0, single_false = 0,
      single_with_false = 0, found = 0;
  MarkdownTable md({"set", "stand", "true effect", "named", "false names", "right name found",
                    "nuisances", "seed"});
  for (const FdrSetResult& s : r.sets) {
    const bool none = s.true_effect.empty();
    (none ? none_sets : single_sets) += 1;
    (none ? none_false : single_false) += s.false_names;
    (none ? none_with_false : single_with_false) += s.false_names > 0 ? 1 : 0;
    found += s.right_found ? 1 : 0;
    md.add_row({s.name, fmt::format("{:.0f} Hz", s.row_rate), none ? "none" : s.true_effect,
                s.named.empty() ? "none" : fmt::format("{}", fmt::join(s.named, " + ")),
                std::to_string(s.false_names), none ? "-" : (s.right_found ? "yes" : "**no**"),
                s.nuisances, std::to_string(s.seed)});
  }
  std::string t = "# False discoveries of the diagnosis (issue 11 item 2)\n\n";
  // The input: the built-in default device (MODEL.md 1) the recordings are made from.
  t += provenance_text(provenance_json(default_config(), r.spec.seed)) + "\n\n";
  t += fmt::format(
      "Regenerate: `paa diagnosis-fdr --out results/diagnosis --sets {} --seed {}` (set k "
      "uses seed + k).\n\n",
      r.spec.sets, r.spec.seed);
  t += fmt::format(
      "- No-effect sets: **{} false names in {} sets** ({} sets with at least one).\n"
      "- Single-effect sets: **{} false names in {} sets** ({} sets with at least one); the "
      "right effect named in **{} of {}**.\n\n",
      none_false, none_sets, none_with_false, single_false, single_sets, single_with_false, found,
      single_sets);
  t += "Every set: three recordings (triangles at 0.25 m/s, CTRL 300 N / 0.5 MPa and 500 N / "
       "0.3 MPa, and a 1 Hz sine), with the nuisances a real stand has and the diagnosis's model "
       "does not: the truth integrated by CVODE at rtol 1e-12 (the diagnosis uses the fast path "
       "at 1e-9); Coulomb friction smoothed at a drawn speed v_s (the diagnosis assumes 0.02 "
       "m/s); alpha and the friction mis-set at once (drawn); AR(1)-coloured noise of the same "
       "sigma (z 20 um, F 3 N, p 2 kPa, T 0.3 K; coefficient drawn); 12-bit quantisation (p "
       "488 Pa, F 0.49 N, T 0.042 K); sample-time jitter of 2 % of the row period on F, p, T; "
       "and a 1 kHz or a 50 Hz stand (alternating). A single-effect set conceals one effect of "
       "the registry at the proof's size, in registry order. A false name is a named effect "
       "other than the true one.\n\n";
  t += md.str();
  return t;
}

namespace {
void run_command(const FdrSpec& spec, const std::string& out) {
  OutputFolder folder(out, "diagnosis-fdr");
  std::fprintf(stderr, "paa diagnosis-fdr: seed %lu, %d + %d sets\n", spec.seed, spec.sets,
               spec.sets);
  const FdrResult r = run_diagnosis_fdr(
      spec, [](const std::string& s) { std::fprintf(stderr, "%s\n", s.c_str()); });
  folder.write("fdr.csv", fdr_csv(r));
  folder.write("fdr.md", fdr_markdown(r));
  folder.commit();
  std::printf("%s/fdr.md\n", out.c_str());
}
}  // namespace

void register_diagnosis_fdr(CLI::App& app) {
  auto spec = std::make_shared<FdrSpec>();
  auto out = std::make_shared<std::string>("out/diagnosis-fdr");
  CLI::App* cmd = app.add_subcommand(
      "diagnosis-fdr", "False-discovery rate of `paa diagnose` on sets with stand nuisances");
  cmd->add_option("--out", *out, "output folder")->capture_default_str();
  cmd->add_option("--sets", spec->sets, "sets of each kind (no-effect, single-effect)")
      ->check(CLI::Range(1, 1000))
      ->capture_default_str();
  cmd->add_option("--seed", spec->seed, "seed of the first set (set k uses seed + k)")
      ->check(seed_check())
      ->capture_default_str();
  cmd->add_option("--threads", spec->threads, "parallel simulations")
      ->check(threads_check())
      ->capture_default_str();
  cmd->callback([spec, out]() { run_command(*spec, *out); });
}

}  // namespace paa
