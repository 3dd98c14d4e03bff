// The proof of `paa diagnose` on concealed effects (studies/diagnosis_proof.h), and the
// report writer the diagnose command shares.
#include "studies/diagnosis_proof.h"

#include <fmt/format.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <map>
#include <memory>
#include <set>
#include <sstream>

#include "core/config.h"
#include "core/effects.h"
#include "core/recording.h"
#include "core/text.h"
#include "studies/cli_checks.h"
#include "studies/commands.h"
#include "studies/diagnosis_plots.h"
#include "studies/io.h"
#include "studies/output_folder.h"
#include "studies/plots.h"
#include "studies/summary.h"

namespace paa {

namespace {

std::string stem_of(const std::string& file) {
  const size_t dot = file.rfind('.');
  return dot == std::string::npos ? file : file.substr(0, dot);
}

}  // namespace

std::string write_diagnosis(const DiagnosisReport& rep, const std::string& dir, int max_plots) {
  make_directories(dir);
  write_file_atomic(dir + "/report.json", report_json(rep));
  write_file_atomic(dir + "/report.md", report_markdown(rep));
  write_file_atomic(dir + "/calibrated.toml", calibrated_toml(rep));
  make_directories(dir + "/traces");
  std::string errors;
  int plotted = 0;
  std::set<std::string> stems;  // output names in use (two recordings never share one)
  for (const std::string& rec : rep.recordings) {
    if (max_plots >= 0 && plotted >= max_plots) break;
    ++plotted;
    std::vector<const ChannelTrace*> traces;
    for (const ChannelTrace& tr : rep.traces)
      if (tr.recording == rec) traces.push_back(&tr);
    if (traces.empty()) continue;
    // Output names come from the recording's name, which came from someone's stand: made plain
    // (io.h safe_file_stem) so that no name reaches gnuplot or the file system as anything else.
    std::string stem = safe_file_stem(stem_of(rec));
    for (int k = 2; !stems.insert(stem).second; ++k)
      stem = safe_file_stem(stem_of(rec)) + "_" + std::to_string(k);
    for (const ChannelTrace* tr : traces) {
      const char* u = channel_si_unit(tr->channel);
      CsvTable csv({"t [s]", fmt::format("measured [{}]", u), fmt::format("baseline [{}]", u),
                    fmt::format("calibrated [{}]", u), fmt::format("final [{}]", u),
                    fmt::format("residual_baseline [{}]", u),
                    fmt::format("residual_final [{}]", u)});
      for (size_t i = 0; i < tr->t.size(); ++i) {
        const double b = tr->baseline.empty() ? 0.0 : tr->baseline[i];
        const double c = tr->calibrated.empty() ? 0.0 : tr->calibrated[i];
        const double f = tr->final_model.empty() ? 0.0 : tr->final_model[i];
        // 7 significant digits: far below the noise of every channel, a third of the size.
        auto g = [](double v) { return fmt::format("{:.7g}", v); };
        csv.add_row({format_number(tr->t[i]), g(tr->measured[i]), g(b), g(c), g(f),
                     g(b - tr->measured[i]), g(f - tr->measured[i])});
      }
      write_file_atomic(dir + "/traces/" + stem + "_" + tr->channel + ".csv", csv.str());
    }
    const DriveTrace* drive = nullptr;
    for (const DriveTrace& d : rep.drives)
      if (d.recording == rec) drive = &d;
    // One image per recording: a row per channel, signals left, residuals right; a last row
    // with the displacement (left) and the valve (right); one time axis.
    const int rows = static_cast<int>(traces.size()) + (drive ? 1 : 0);
    std::string s = gnuplot_png_terminal(1400, 260 * rows + 60);
    const double t0 = drive && !drive->t.empty() ? drive->t.front() : traces.front()->t.front();
    const double t1 = drive && !drive->t.empty() ? drive->t.back() : traces.front()->t.back();
    s += panel_settings(t0, t1);
    s += fmt::format("set multiplot layout {},2 title {}\n", rows,
                     gnuplot_quote(rec + ": model lines under the measured points (left), "
                                         "residuals model - measured with mismatch windows "
                                         "shaded (right)"));
    for (const ChannelTrace* tr : traces) {
      const std::string file = gnuplot_file("traces/" + stem + "_" + tr->channel + ".csv");
      const double k = channel_display_scale(tr->channel);
      const std::string label = tr->channel + " [" + channel_display_unit(tr->channel) + "]";
      s += "unset object\n";
      s += "set ylabel " + gnuplot_quote(label) + "\n";
      // The model lines first, the measured samples last (small points above the lines).
      s += fmt::format(
          "plot {0} using 1:($3*{1}) with lines lw 1.5 lc rgb '#d62728' title 'baseline "
          "(nominal)', {0} using 1:($5*{1}) with lines lw 1.5 lc rgb '#1f77b4' title 'final "
          "model', {0} using 1:($2*{1}){2} with points pt 7 ps 0.2 lc rgb '#000000' title "
          "'measured'\n",
          file, format_number(k), plot_every(tr->t.size()));
      int obj = 1;
      for (const MismatchWindow& w : rep.mismatch) {
        if (w.recording != rec || w.channel != tr->channel) continue;
        s += fmt::format(
            "set object {} rect from {}, graph 0 to {}, graph 1 fc rgb '#ffd0d0' fs solid 0.5 "
            "noborder behind\n",
            obj++, format_number(w.t_start), format_number(w.t_end));
      }
      for (const MismatchWindow& w : rep.remaining) {
        if (w.recording != rec || w.channel != tr->channel) continue;
        s += fmt::format(
            "set object {} rect from {}, graph 0 to {}, graph 1 fc rgb '#c0d0ff' fs solid 0.6 "
            "noborder behind\n",
            obj++, format_number(w.t_start), format_number(w.t_end));
      }
      s += "set ylabel " + gnuplot_quote("residual " + label) + "\n";
      s += fmt::format(
          "plot {0} using 1:($6*{1}) with lines lw 1 lc rgb '#d62728' title 'baseline "
          "(windows: red)', {0} using 1:($7*{1}) with lines lw 1 lc rgb '#1f77b4' title "
          "'final (windows left: blue)'\n",
          file, format_number(k));
    }
    if (drive) {
      s += "unset object\n";
      const DrivePanels panels = drive_panels(*drive, dir, stem, true);
      s += panels.displacement + panels.valve;
    }
    s += "unset multiplot\n";
    std::string err;
    if (!run_gnuplot(dir, stem, s, &err)) errors += err + "\n";
  }
  return errors;
}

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

struct ProofArgs {
  std::string out = "out/diagnosis-proof";
  unsigned long seed = 1;
  std::string effects;  // comma-separated set names (default: all)
  int threads = 2;
};

void run_proof(const ProofArgs& a) {
  std::set<std::string> wanted;
  std::stringstream ss(a.effects);
  for (std::string id; std::getline(ss, id, ',');)
    if (!id.empty()) wanted.insert(id);
  std::vector<ProofSet> sets = proof_sets();
  for (const std::string& w : wanted) {
    bool found = false;
    for (const ProofSet& s : sets) found = found || s.name == w;
    if (!found) {
      std::string names;
      for (const ProofSet& s : sets) names += (names.empty() ? "" : ", ") + s.name;
      throw std::invalid_argument("--effects: unknown set '" + w + "' (one of: " + names + ")");
    }
  }
  // Locked before any work; the sets are staged and moved in together at the end
  // (studies/output_folder.h): a proof that fails half-way leaves the old one whole.
  OutputFolder folder(a.out, "diagnosis-proof");
  const std::string out_dir = folder.staging();
  long n_sets = 0;
  for (const ProofSet& s : sets) n_sets += wanted.empty() || wanted.count(s.name) ? 1 : 0;
  Progress progress("paa diagnosis-proof", n_sets);
  const Device nominal = default_config().device;
  const SyntheticNoise noise;
  ModelOptions truth_options;
  // Assumed: the truth uses the same smoothed Coulomb law as the diagnosis (DiagnosisOptions).
  truth_options.friction_smoothing_speed = DiagnosisOptions().friction_smoothing_speed;

  // Units in the headers (issue 13 section 3): SI; [-] a ratio (1 = 100 %).
  CsvTable csv({"set", "seed", "true_effects", "named_effects", "correct", "parameters",
                "max_parameter_error [-]", "improvement_F [-]", "improvement_p_C [-]",
                "improvement_p_D [-]", "improvement_T_C [-]", "improvement_T_D [-]",
                "calibrated_alpha [W/(m^2 K)]", "calibrated_friction [N]", "unexplained",
                "seconds [s]", "simulations [-]"});
  MarkdownTable md({"set", "true effect", "named effect", "correct", "fitted vs true",
                    "improvement F / p_C / p_D / T_C / T_D", "time [s]", "seed"});
  int correct_count = 0, total = 0;
  double worst_time = 0.0;
  std::vector<std::string> set_names;
  for (size_t k = 0; k < sets.size(); ++k) {
    const ProofSet& ps = sets[k];
    if (!wanted.empty() && !wanted.count(ps.name)) continue;
    const unsigned long seed = a.seed + k;
    std::fprintf(stderr, "== set %s (seed %lu)\n", ps.name.c_str(), seed);
    std::mt19937_64 rng(seed);
    Device truth = nominal;
    truth.heat_transfer_coefficient = ps.alpha;
    truth.friction = ps.friction;
    const std::string set_dir = out_dir + "/sets/" + ps.name;
    const std::string rec_dir = set_dir + "/recordings";
    for (const SyntheticTest& t : proof_tests())
      write_recording(
          synthesize_recording(t, nominal, truth, ps.effects, truth_options, noise, rng), rec_dir);
    // The diagnosis sees only what a stand would hand over: the folder.
    const std::vector<Recording> recs = load_recording_set(rec_dir);
    DiagnosisOptions opt;
    opt.threads = a.threads;
    // A withheld effect (EffectSpec::withheld) is not in the default vocabulary: its own set is
    // diagnosed with it among the candidates, to show where it stands.
    for (const std::string& id : ps.truth) {
      if (!kEffects[find_effect(id)].withheld) continue;
      if (opt.candidates.empty()) opt.candidates = effect_ids();
      opt.candidates.push_back(id);
    }
    DiagnosisReport rep = diagnose(
        recs, opt, [](const std::string& s) { std::fprintf(stderr, "  %s\n", s.c_str()); });
    // Provenance names the recordings as they lie beside the report (recordings/NAME.csv), not
    // in the staging folder the proof is written to before it is committed.
    auto beside_report = [&](const std::string& path) {
      return path.rfind(set_dir + "/", 0) == 0 ? path.substr(set_dir.size() + 1) : path;
    };
    rep.input = beside_report(rep.input);
    for (RecordingFiles& f : rep.inputs) {
      f.csv = beside_report(f.csv);
      f.toml = beside_report(f.toml);
    }
    // Plots of the first recording of each set (all of them: paa diagnose on the folder).
    const std::string plot_err = write_diagnosis(rep, set_dir, 1);
    if (!plot_err.empty()) std::fprintf(stderr, "plots: %s\n", plot_err.c_str());

    std::set<std::string> named;
    for (const FittedEffect& e : rep.effects) named.insert(e.id);
    const std::set<std::string> truth_ids(ps.truth.begin(), ps.truth.end());
    double max_err = 0.0;
    std::string params;
    for (const auto& [key, tv] : truth_parameters(ps)) {
      double fitted = NAN, sigma = 0.0;
      for (const FittedEffect& e : rep.effects) {
        if (e.id != key.first) continue;
        fitted = e.parameters.at(key.second);
        sigma = e.uncertainty.at(key.second);
      }
      const double err = std::isfinite(fitted) ? std::abs(fitted / tv - 1.0) : 1.0;
      max_err = std::max(max_err, err);
      params += fmt::format(
          "{}{}.{} = {} (true {}, {:+.1f} %{})", params.empty() ? "" : "; ", key.first, key.second,
          std::isfinite(fitted) ? table_number(fitted) + " +- " + table_number(sigma, 2)
                                : std::string("not named"),
          table_number(tv), std::isfinite(fitted) ? 100.0 * (fitted / tv - 1.0) : -100.0, "");
    }
    // Other fitted parameters of the named effects (true value 0: e.g. delay_F of channel_delay).
    for (const FittedEffect& e : rep.effects)
      for (const auto& [name, v] : e.parameters)
        if (!truth_parameters(ps).count({e.id, name}))
          params += fmt::format("{}{}.{} = {} (true 0)", params.empty() ? "" : "; ", e.id, name,
                                table_number(v));
    const double alpha = rep.final_parameters.count("heat_transfer_coefficient")
                             ? rep.final_parameters.at("heat_transfer_coefficient")
                             : NAN;
    const double fric =
        rep.final_parameters.count("friction") ? rep.final_parameters.at("friction") : NAN;
    auto cell = [](double v) { return std::isfinite(v) ? table_number(v) : std::string("-"); };
    params +=
        fmt::format("{}alpha = {} (true {}); friction = {} (true {})", params.empty() ? "" : "; ",
                    cell(alpha), table_number(ps.alpha), cell(fric), table_number(ps.friction));
    const bool correct = named == truth_ids && max_err <= 0.25 && !rep.unexplained;
    correct_count += correct ? 1 : 0;
    ++total;
    worst_time = std::max(worst_time, rep.seconds);
    auto imp = [&](const char* ch) {
      return rep.improvement.count(ch) ? rep.improvement.at(ch) : 0.0;
    };
    auto join = [](const std::set<std::string>& s) {
      std::string o;
      for (const std::string& x : s) o += (o.empty() ? "" : "+") + x;
      return o.empty() ? std::string("none") : o;
    };
    csv.add_row({ps.name, std::to_string(seed), join(truth_ids), join(named),
                 correct ? "yes" : "no", params, format_number(max_err), format_number(imp("F")),
                 format_number(imp("p_C")), format_number(imp("p_D")), format_number(imp("T_C")),
                 format_number(imp("T_D")), std::isfinite(alpha) ? format_number(alpha) : "",
                 std::isfinite(fric) ? format_number(fric) : "", rep.unexplained ? "yes" : "no",
                 format_number(rep.seconds), std::to_string(rep.simulations)});
    md.add_row({"[" + ps.name + "](sets/" + ps.name + "/report.md)", join(truth_ids),
                join(named) + (rep.unexplained ? " (unexplained left)" : ""),
                correct ? "**yes**" : "NO", params,
                fmt::format("{:.2f} / {:.2f} / {:.2f} / {:.2f} / {:.2f}", imp("F"), imp("p_C"),
                            imp("p_D"), imp("T_C"), imp("T_D")),
                fmt::format("{:.1f}", rep.seconds), std::to_string(seed)});
    set_names.push_back(ps.name);
    progress.advance();
  }
  progress.finish();
  write_file_atomic(out_dir + "/proof.csv", csv.str());
  std::string text = fmt::format(
      "# Diagnosis proof on concealed effects\n\n{}\n\n"
      "Regenerate: `paa diagnosis-proof --out {} --seed {}{}` (seed of set k = seed + k).\n\n"
      "**{} of {} sets diagnosed correctly** (correct = the named effects are exactly the true "
      "ones, every true parameter within 25 %, and no unexplained mismatch left). Slowest "
      "diagnosis of a four-recording set: {:.1f} s on this machine ({} threads).\n\n",
      // The input: the built-in default device (MODEL.md 1) the recordings are made from.
      provenance_text(provenance_json(default_config(), a.seed)), a.out, a.seed,
      a.effects.empty() ? "" : " --effects " + a.effects, correct_count, total, worst_time,
      a.threads);
  text += md.str();
  text +=
      "\n## How the recordings were made\n\n"
      "- The project's own simulator (fast path, rtol 1e-10) with the effect switched on in the "
      "truth (the effect registry, core/effects.h; acquisition effects by core/measurement.h); the "
      "toml of "
      "every recording keeps the nominal device (MODEL.md table).\n"
      "- Mis-set nominal parameter: the true heat transfer coefficient is 25 W/(m^2 K) against "
      "the nominal 20 in every set except `none_friction`, where alpha is right and the true "
      "friction is 18 N against the nominal 15 N.\n"
      "- Four tests per set, 1 kHz rows: triangles 0 -> 80 mm -> 0 at 0.25 m/s with 0.15 s "
      "dwells at the top and bottom and 20 m/s^2 blends at every change of speed, at CTRL "
      "300 N / 0.5 MPa, 500 N / 0.5 MPa and 300 N / 0.3 MPa; a sine z = 40 mm (1 - cos 2 pi t) "
      "for one cycle at CTRL 300 N / 0.5 MPa, then a 0.15 s dwell.\n"
      "- The relay (hysteresis 10 N) is sampled every 1 ms, as a stand's microcontroller runs it; "
      "its command is recorded in the `valve` column and replayed by the diagnosis.\n"
      "- White Gaussian noise: z 20 um, F 3 N, p 2 kPa, T 0.3 K; T_C and T_D every 10th row "
      "(empty cells between). Written by core/recording.h write_recording and read back by "
      "load_recording_set.\n"
      "- Assumed in both truth and diagnosis: Coulomb friction smoothed as f tanh(zdot / 0.02 "
      "m/s) (the sign of a noisy recorded speed at standstill is meaningless); the diagnosis "
      "smooths the recorded z by an 11-sample local quadratic before it drives the model.\n\n"
      "Effect sizes (chosen physically plausible and clearly above the noise):\n\n"
      "| effect | truth |\n|---|---|\n";
  // The concealed sizes: the registry's proof notes, in the order of the sets.
  for (const std::string& id : all_effect_ids())
    text += fmt::format("| {} | {} |\n", id, kEffects[find_effect(id)].proof_note);
  text +=
      "| seal_leakage+valve_delay | 8e-8 m^2 and 3 ms together |\n\n"
      "## What this does not prove (honest limits)\n\n";
  // The withheld effects: in the registry (physics, config, tests) but not tried by default.
  for (const EffectSpec& e : kEffects)
    if (e.withheld)
      text += fmt::format(
          "- {} is withheld from the default vocabulary (`paa diagnose` tries it only when "
          "`--candidates` names it; its set above does): {}.\n",
          e.id, e.withheld);
  text +=
      "- piston_inertia is fitted with m times the acceleration of a local quadratic through "
      "the 11 recorded z rows around each force sample (the drive's spline follows the z noise: "
      "its z'' is as noisy as the signal), which smooths the 20 m/s^2 blends: the mass comes "
      "out about 9 % low. Its leave-one-out check accepts a held-out test that gets at most "
      "5 % (or the significance) worse, as the sine test does there.\n"
      "- The uncertainties are formal (Gauss-Newton, noise only). Model-form bias is larger: "
      "viscous_friction comes out about 7 % high (and the Coulomb friction low), because "
      "the smoothed Coulomb law and the viscous term share the low-speed force.\n"
      "- Noise is estimated from the data alone; the 100 Hz temperatures come out 10-70 % "
      "above the true 0.3 K and F, p up to 25 % above (their real fast content: relay "
      "switching), which makes the test of significance conservative.\n"
      "- Truth and diagnosis share the kernel, so the only model-form differences here are the "
      "noise, the smoothing of z and the 1 ms sampling; real stand data will carry more, and "
      "`paa diagnose --significance` may then need to be raised.\n\n"
      "Columns of proof.csv: set, seed, true and named effects, correct, the fitted parameters "
      "against the truth, the largest relative parameter error, the RMSE improvement per "
      "channel (1 - final / nominal baseline), the recalibrated alpha and friction, whether "
      "structured mismatch was left unexplained, the wall time and the number of simulations.\n";
  write_file_atomic(out_dir + "/proof.md", text);
  folder.commit();
  std::printf("%d of %d sets correct; slowest %.1f s; %s/proof.md\n", correct_count, total,
              worst_time, a.out.c_str());
}

}  // namespace

void register_diagnosis_proof(CLI::App& app) {
  auto args = std::make_shared<ProofArgs>();
  CLI::App* cmd = app.add_subcommand(
      "diagnosis-proof", "Prove `paa diagnose` on recording sets with concealed effects");
  cmd->add_option("--out", args->out, "output folder")->capture_default_str();
  cmd->add_option("--seed", args->seed, "seed of the first set (set k uses seed + k)")
      ->check(seed_check())
      ->capture_default_str();
  cmd->add_option("--effects", args->effects,
                  "comma-separated set names (effect ids, none, none_friction, "
                  "seal_leakage+valve_delay); default all");
  cmd->add_option("--threads", args->threads, "parallel simulations")
      ->check(threads_check())
      ->capture_default_str();
  cmd->callback([args]() { run_proof(*args); });
}

}  // namespace paa
