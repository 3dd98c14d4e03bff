// The files of the proof study (app/diagnosis_proof_report.h).
#include "app/diagnosis_proof_report.h"

#include <fmt/format.h>

#include <cmath>

#include "app/diagnosis_report.h"
#include "app/io.h"
#include "app/report_json.h"
#include "core/config.h"
#include "core/effects.h"
#include "core/tables.h"
#include "core/text.h"

namespace paa {

namespace {

std::string join(const std::set<std::string>& s) {
  std::string o;
  for (const std::string& x : s) o += (o.empty() ? "" : "+") + x;
  return o.empty() ? std::string("none") : o;
}

double improvement(const ProofSetResult& s, const char* ch) {
  return s.report.improvement.count(ch) ? s.report.improvement.at(ch) : 0.0;
}

// The recalibrated nominal parameter (NaN when the diagnosis did not fit it).
double final_parameter(const ProofSetResult& s, const char* key) {
  return s.report.final_parameters.count(key) ? s.report.final_parameters.at(key) : NAN;
}

// "fitted vs true": every true parameter, the other fitted ones, alpha and the friction.
std::string parameters_text(const ProofSetResult& s) {
  std::string params;
  for (const ProofParameter& p : s.parameters)
    params += fmt::format(
        "{}{}.{} = {} (true {}, {:+.1f} %{})", params.empty() ? "" : "; ", p.effect, p.name,
        p.named ? table_number(p.fitted) + " +- " + table_number(p.sigma, 2)
                : std::string("not named"),
        table_number(p.truth), p.named ? 100.0 * (p.fitted / p.truth - 1.0) : -100.0, "");
  for (const auto& [name, v] : s.others)
    params += fmt::format("{}{} = {} (true 0)", params.empty() ? "" : "; ", name, table_number(v));
  auto cell = [](double v) { return std::isfinite(v) ? table_number(v) : std::string("-"); };
  params +=
      fmt::format("{}alpha = {} (true {}); friction = {} (true {})", params.empty() ? "" : "; ",
                  cell(final_parameter(s, "heat_transfer_coefficient")), table_number(s.true_alpha),
                  cell(final_parameter(s, "friction")), table_number(s.true_friction));
  return params;
}

// "<effect>.<name> comes out N % low in this run, ... (and the Coulomb friction M % low)" for
// every parameter of `e` fitted on the run's set of that effect (a proof set is named by its
// effect id); the Coulomb friction's too when the registry says the two share a force.
std::string parameter_bias(const ProofResult& r, const EffectSpec& e) {
  for (const ProofSetResult& s : r.sets) {
    if (s.name != e.id) continue;
    std::string text;
    for (const ProofParameter& p : s.parameters) {
      if (p.effect != e.id) continue;
      if (!text.empty()) text += ", ";
      if (!p.named) {
        text += fmt::format("{}.{} is not named in this run", e.id, p.name);
        continue;
      }
      const double err = 100.0 * (p.fitted / p.truth - 1.0);
      text += fmt::format("{}.{} comes out {} % {} in this run", e.id, p.name,
                          table_number(std::abs(err), 2), err < 0.0 ? "low" : "high");
    }
    const double f = final_parameter(s, "friction");
    if (e.proof_limit_friction && std::isfinite(f)) {
      const double ef = 100.0 * (f / s.true_friction - 1.0);
      text += fmt::format(" (and the Coulomb friction {} % {})", table_number(std::abs(ef), 2),
                          ef < 0.0 ? "low" : "high");
    }
    return text;
  }
  return fmt::format("({} was not among this run's sets)", e.id);
}

// The range of estimated / true noise sigma over the sets' recordings, for F and p together
// and for T: "F, p 0.93 to 1.2 times, T 1.1 to 1.7 times".
std::string noise_ratios(const ProofResult& r, const SyntheticNoise& noise) {
  double lo_fp = INFINITY, hi_fp = -INFINITY, lo_t = INFINITY, hi_t = -INFINITY;
  for (const ProofSetResult& s : r.sets) {
    for (const auto& [recording, channels] : s.report.noise) {
      for (const auto& [channel, sigma] : channels) {
        const bool T = channel.rfind("T_", 0) == 0, p = channel.rfind("p_", 0) == 0;
        const double truth = T ? noise.T : p ? noise.p : channel == "F" ? noise.F : 0.0;
        if (!(truth > 0.0)) continue;
        double& lo = T ? lo_t : lo_fp;
        double& hi = T ? hi_t : hi_fp;
        lo = std::min(lo, sigma / truth);
        hi = std::max(hi, sigma / truth);
      }
    }
  }
  auto range = [](double lo, double hi) {
    return std::isfinite(lo)
               ? fmt::format("{} to {} times", table_number(lo, 2), table_number(hi, 2))
               : std::string("not estimated");
  };
  return fmt::format("F, p {}, T {}", range(lo_fp, hi_fp), range(lo_t, hi_t));
}

// How the recordings were made, the effect sizes and what the proof does not show (the
// figures of this run's sets where it names one).
std::string proof_notes(const ProofResult& r) {
  const SyntheticNoise noise;  // the proof's recordings' noise (run_proof)
  std::string text =
      std::string("\n## How the recordings were made\n\n") +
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
      "its command is recorded in the `valve` column and replayed by the diagnosis.\n" +
      fmt::format(
          "- White Gaussian noise: z {} um, F {} N, p {} kPa, T {} K; T_C and T_D "
          "every {}th row (empty cells between). Written by core/recording.h "
          "write_recording and read back by load_recording_set.\n",
          table_number(noise.z * 1e6), table_number(noise.F), table_number(noise.p / 1e3),
          table_number(noise.T), noise.temperature_every) +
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
  // The effects' known identification limits, each with this run's figure (the registry).
  for (const EffectSpec& e : kEffects)
    if (e.proof_limit)
      text += std::string("- ") + e.id + ": " +
              fmt::format(fmt::runtime(e.proof_limit), parameter_bias(r, e)) + ".\n";
  text += fmt::format(
      "- The uncertainties are formal (Gauss-Newton, noise only).\n"
      "- Noise is estimated from the data alone; against the true sigmas of the recordings "
      "(F {} N, p {} kPa, T {} K) the estimates of this run are {} (their real fast content: "
      "relay switching, and the 100 Hz temperatures), which makes the test of significance "
      "conservative.\n",
      table_number(noise.F), table_number(noise.p / 1e3), table_number(noise.T),
      noise_ratios(r, noise));
  text +=
      "- Truth and diagnosis share the kernel, so the only model-form differences here are the "
      "noise, the smoothing of z and the 1 ms sampling; real stand data will carry more, and "
      "`paa diagnose --significance` may then need to be raised.\n\n"
      "Columns of proof.csv: set, seed, true and named effects, correct, the fitted parameters "
      "against the truth, the largest relative parameter error, the RMSE improvement per "
      "channel (1 - final / nominal baseline), the recalibrated alpha and friction, whether "
      "structured mismatch was left unexplained, the wall time and the number of simulations.\n";
  return text;
}

}  // namespace

std::string proof_csv(const ProofResult& r) {
  // Units in the headers (issue 13 section 3): SI; [-] a ratio (1 = 100 %).
  CsvTable csv({"set", "seed", "true_effects", "named_effects", "correct", "parameters",
                "max_parameter_error [-]", "improvement_F [-]", "improvement_p_C [-]",
                "improvement_p_D [-]", "improvement_T_C [-]", "improvement_T_D [-]",
                "calibrated_alpha [W/(m^2 K)]", "calibrated_friction [N]", "unexplained",
                "seconds [s]", "simulations [-]"});
  for (const ProofSetResult& s : r.sets) {
    const DiagnosisReport& rep = s.report;
    const double alpha = final_parameter(s, "heat_transfer_coefficient");
    const double fric = final_parameter(s, "friction");
    auto imp = [&s](const char* ch) { return format_number(improvement(s, ch)); };
    csv.add_row({s.name, std::to_string(s.seed), join(s.truth), join(s.named),
                 s.correct ? "yes" : "no", parameters_text(s), format_number(s.max_error), imp("F"),
                 imp("p_C"), imp("p_D"), imp("T_C"), imp("T_D"),
                 std::isfinite(alpha) ? format_number(alpha) : "",
                 std::isfinite(fric) ? format_number(fric) : "", rep.unexplained ? "yes" : "no",
                 format_number(rep.seconds), std::to_string(rep.simulations)});
  }
  return csv.str();
}

std::string proof_markdown(const ProofResult& r, const std::string& out) {
  MarkdownTable md({"set", "true effect", "named effect", "correct", "fitted vs true",
                    "improvement F / p_C / p_D / T_C / T_D", "time [s]", "seed"});
  for (const ProofSetResult& s : r.sets) {
    auto imp = [&s](const char* ch) { return improvement(s, ch); };
    md.add_row({"[" + s.name + "](sets/" + s.name + "/report.md)", join(s.truth),
                join(s.named) + (s.report.unexplained ? " (unexplained left)" : ""),
                s.correct ? "**yes**" : "NO", parameters_text(s),
                fmt::format("{:.2f} / {:.2f} / {:.2f} / {:.2f} / {:.2f}", imp("F"), imp("p_C"),
                            imp("p_D"), imp("T_C"), imp("T_D")),
                fmt::format("{:.1f}", s.report.seconds), std::to_string(s.seed)});
  }
  std::string text = fmt::format(
      "# Diagnosis proof on concealed effects\n\n{}\n\n"
      "Regenerate: `paa diagnosis-proof --out {} --seed {}{}` (seed of set k = seed + k).\n\n"
      "**{} of {} sets diagnosed correctly** (correct = the named effects are exactly the true "
      "ones, every true parameter within 25 %, and no unexplained mismatch left). Slowest "
      "diagnosis of a four-recording set: {:.1f} s on this machine ({} threads).\n\n",
      // The input: the built-in default device (MODEL.md 1) the recordings are made from.
      provenance_text(provenance_json(default_config(), r.spec.seed)), out, r.spec.seed,
      r.spec.effects.empty() ? "" : " --effects " + r.spec.effects, r.correct, r.sets.size(),
      r.worst_seconds, r.threads);
  text += md.str();
  return text + proof_notes(r);
}

std::string write_proof(const ProofResult& r, const std::string& dir, const std::string& out) {
  std::string errors;
  for (const ProofSetResult& s : r.sets) {
    // Plots of the first recording of each set (all of them: paa diagnose on the folder).
    const std::string plot_err = write_diagnosis(s.report, dir + "/sets/" + s.name, 1);
    if (!plot_err.empty()) errors += plot_err;
  }
  write_file_atomic(dir + "/proof.csv", proof_csv(r));
  write_file_atomic(dir + "/proof.md", proof_markdown(r, out));
  return errors;
}

}  // namespace paa
