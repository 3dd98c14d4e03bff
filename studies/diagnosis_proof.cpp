// The proof of `paa diagnose` on concealed effects as a job (studies/diagnosis_proof.h).
#include "studies/diagnosis_proof.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <random>
#include <sstream>
#include <stdexcept>

#include "core/config.h"
#include "core/effects.h"

namespace paa {

namespace {

// One proof set: which effects are on in the truth, and the mis-set nominal parameter.
struct ProofSet {
  std::string name;
  std::vector<std::string> truth;  // effect ids
  EffectValues effects;            // the truth's effect values (core/effects.h)
  double alpha = 25.0;             // [W/(m^2 K)] true heat transfer coefficient (nominal 20)
  double friction = 15.0;          // [N] true friction (nominal 15)
};

// The true parameter values of the effects of a set, by (effect id, parameter name): the
// parameters the proof conceals (a registry proof value other than 0; the others of a named
// effect, e.g. delay_F of channel_delay, are true at 0).
std::map<std::pair<std::string, std::string>, double> truth_parameters(const ProofSet& s) {
  std::map<std::pair<std::string, std::string>, double> t;
  for (const std::string& id : s.truth) {
    const ParameterSpan span = effect_parameters(find_effect(id));
    for (int i = span.first; i < span.first + span.count; ++i)
      if (kEffectParameters[i].proof != 0.0) t[{id, kEffectParameters[i].name}] = s.effects[i];
  }
  return t;
}

// The sets of the proof: none (twice: alpha or the friction mis-set), each effect alone at the
// registry's proof sizes (physically plausible, clearly above the noise; see proof.md) in the
// diagnosis's order (all_effect_ids(): a withheld effect's set too, diagnosed with it among the
// candidates), and one pair. The order fixes each set's seed.
std::vector<ProofSet> proof_sets() {
  std::vector<ProofSet> v;
  auto add = [&](const std::string& name, std::vector<std::string> ids) {
    ProofSet s;
    s.name = name;
    for (const std::string& id : ids) {
      const ParameterSpan span = effect_parameters(find_effect(id));
      for (int i = span.first; i < span.first + span.count; ++i)
        s.effects.set(i, kEffectParameters[i].proof);
    }
    s.truth = std::move(ids);
    v.push_back(s);
    return &v.back();
  };
  add("none", {});
  ProofSet* friction = add("none_friction", {});
  friction->alpha = 20.0;
  friction->friction = 18.0;
  for (const std::string& id : all_effect_ids()) add(id, {id});
  add("seal_leakage+valve_delay", {"seal_leakage", "valve_delay"});
  return v;
}

// The four tests of every set.
std::vector<SyntheticTest> proof_tests() {
  std::vector<SyntheticTest> t(4);
  t[0].name = "tri_300N_p5";
  t[1].name = "tri_500N_p5";
  t[1].force_ref = 500.0;
  t[2].name = "tri_300N_p3";
  t[2].pressure = 0.3e6;
  t[3].name = "sine_300N_p5";
  t[3].sine = true;
  return t;
}

std::set<std::string> wanted_sets(const ProofSpec& spec) {
  std::set<std::string> wanted;
  std::stringstream ss(spec.effects);
  for (std::string id; std::getline(ss, id, ',');)
    if (!id.empty()) wanted.insert(id);
  return wanted;
}

// The set's figures against its truth, from its diagnosis.
void compare_with_truth(const ProofSet& ps, ProofSetResult* out) {
  const DiagnosisReport& rep = out->report;
  for (const FittedEffect& e : rep.effects) out->named.insert(e.id);
  out->truth = std::set<std::string>(ps.truth.begin(), ps.truth.end());
  const auto truth = truth_parameters(ps);
  for (const auto& [key, tv] : truth) {
    double fitted = NAN, sigma = 0.0;
    for (const FittedEffect& e : rep.effects) {
      if (e.id != key.first) continue;
      fitted = e.parameters.at(key.second);
      sigma = e.uncertainty.at(key.second);
    }
    ProofParameter p;
    p.effect = key.first;
    p.name = key.second;
    p.truth = tv;
    p.named = std::isfinite(fitted);
    p.fitted = fitted;
    p.sigma = sigma;
    out->parameters.push_back(p);
    const double err = p.named ? std::abs(fitted / tv - 1.0) : 1.0;
    out->max_error = std::max(out->max_error, err);
  }
  for (const FittedEffect& e : rep.effects)
    for (const auto& [name, v] : e.parameters)
      if (!truth.count({e.id, name})) out->others.emplace_back(e.id + "." + name, v);
  out->true_alpha = ps.alpha;
  out->true_friction = ps.friction;
  out->correct = out->named == out->truth && out->max_error <= 0.25 && !rep.unexplained;
}

}  // namespace

std::vector<std::string> proof_set_names() {
  std::vector<std::string> names;
  for (const ProofSet& s : proof_sets()) names.push_back(s.name);
  return names;
}

void check_proof_spec(const ProofSpec& spec) {
  const std::vector<std::string> names = proof_set_names();
  for (const std::string& w : wanted_sets(spec)) {
    if (std::find(names.begin(), names.end(), w) != names.end()) continue;
    std::string known;
    for (const std::string& n : names) known += (known.empty() ? "" : ", ") + n;
    throw std::invalid_argument("--effects: unknown set '" + w + "' (one of: " + known + ")");
  }
}

ProofResult run_proof(const ProofSpec& spec, ProofRecordingStore& store, const JobContext& ctx) {
  check_proof_spec(spec);
  const std::set<std::string> wanted = wanted_sets(spec);
  const std::vector<ProofSet> sets = proof_sets();
  ProofResult result;
  result.spec = spec;
  result.threads = ctx.resolved_threads();
  long n_sets = 0;
  for (const ProofSet& s : sets) n_sets += wanted.empty() || wanted.count(s.name) ? 1 : 0;
  const char* stage = "paa diagnosis-proof";
  ctx.report(stage, 0, n_sets);
  const Device nominal = default_config().device;
  const SyntheticNoise noise;
  ModelOptions truth_options;
  // Assumed: the truth uses the same smoothed Coulomb law as the diagnosis (DiagnosisOptions).
  truth_options.friction_smoothing_speed = DiagnosisOptions().friction_smoothing_speed;
  for (size_t k = 0; k < sets.size(); ++k) {
    const ProofSet& ps = sets[k];
    if (!wanted.empty() && !wanted.count(ps.name)) continue;
    if (ctx.cancelled()) {
      result.cancelled = true;
      break;
    }
    ProofSetResult out;
    out.name = ps.name;
    out.seed = spec.seed + k;
    ctx.say("== set " + ps.name + " (seed " + std::to_string(out.seed) + ")");
    std::mt19937_64 rng(out.seed);
    Device truth = nominal;
    truth.heat_transfer_coefficient = ps.alpha;
    truth.friction = ps.friction;
    std::vector<Recording> made;
    for (const SyntheticTest& t : proof_tests())
      made.push_back(
          synthesize_recording(t, nominal, truth, ps.effects, truth_options, noise, rng));
    const std::vector<Recording> recs = store.hand_over(ps.name, made);
    DiagnosisOptions opt;
    opt.threads = static_cast<int>(result.threads);
    // A withheld effect (EffectSpec::withheld) is not in the default vocabulary: its own set is
    // diagnosed with it among the candidates, to show where it stands.
    for (const std::string& id : ps.truth) {
      if (!kEffects[find_effect(id)].withheld) continue;
      if (opt.candidates.empty()) opt.candidates = effect_ids();
      opt.candidates.push_back(id);
    }
    out.report = diagnose(recs, opt, [&ctx](const std::string& s) { ctx.say("  " + s); });
    // Provenance names the recordings as the store says the report is to name them.
    DiagnosisReport& rep = out.report;
    rep.input = store.report_path(ps.name, rep.input);
    for (RecordingFiles& f : rep.inputs) {
      f.csv = store.report_path(ps.name, f.csv);
      f.toml = store.report_path(ps.name, f.toml);
    }
    compare_with_truth(ps, &out);
    result.correct += out.correct ? 1 : 0;
    result.worst_seconds = std::max(result.worst_seconds, rep.seconds);
    result.sets.push_back(std::move(out));
    ctx.report(stage, static_cast<long>(result.sets.size()), n_sets);
  }
  return result;
}

}  // namespace paa
