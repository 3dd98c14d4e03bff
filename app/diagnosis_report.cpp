// The files of a diagnosis (app/diagnosis_report.h).
#include "app/diagnosis_report.h"

#include <fmt/format.h>

#include <algorithm>
#include <nlohmann/json.hpp>
#include <set>
#include <vector>

#include "app/diagnosis_plots.h"
#include "app/io.h"
#include "app/plots.h"
#include "app/report_json.h"
#include "core/effects.h"
#include "core/tables.h"
#include "core/text.h"

namespace paa {

nlohmann::json diagnosis_provenance(const DiagnosisReport& r) {
  nlohmann::json p = provenance_json(r.input, r.inputs);
  p["overrides"] = r.overrides;
  return p;
}

namespace {

nlohmann::json windows_json(const std::vector<MismatchWindow>& ws) {
  nlohmann::json a = nlohmann::json::array();
  for (const MismatchWindow& w : ws) {
    a.push_back({{"recording", w.recording},
                 {"channel", w.channel},
                 {"t_start", w.t_start},
                 {"t_end", w.t_end},
                 {"phase", w.phase},
                 {"size", w.size},
                 {"size_in_noise", w.size_in_noise},
                 {"size_in_smoothed_noise", w.size_in_smoothed_noise}});
  }
  return a;
}
// true / false, or null when no check ran.
nlohmann::json optional_json(const std::optional<bool>& v) {
  return v ? nlohmann::json(*v) : nlohmann::json(nullptr);
}
nlohmann::json confounds_json(const std::vector<Confound>& cs) {
  nlohmann::json a = nlohmann::json::array();
  for (const Confound& c : cs)
    a.push_back(
        {{"rival", c.rival}, {"evidence", c.evidence}, {"test", c.test}, {"settled", c.settled}});
  return a;
}
}  // namespace

std::string report_json(const DiagnosisReport& r) {
  nlohmann::json j;
  j["format"] = "paa-diagnosis/1";
  j["provenance"] = diagnosis_provenance(r);
  j["recordings"] = r.recordings;
  j["baseline"] = {{"rmse", r.baseline_rmse}};
  j["calibrated"] = {{"parameters", r.calibrated_parameters},
                     {"uncertainty", r.calibrated_uncertainty},
                     {"rmse", r.calibrated_rmse}};
  j["mismatch"] = windows_json(r.mismatch);
  j["acquisition"] = r.acquisition;
  nlohmann::json effects = nlohmann::json::array();
  for (const FittedEffect& e : r.effects) {
    effects.push_back({{"id", e.id},
                       {"parameters", e.parameters},
                       {"uncertainty", e.uncertainty},
                       {"per_recording", e.per_recording},
                       {"evidence", e.evidence},
                       {"validated", optional_json(e.validated)},
                       {"heldout_gain", e.validated ? nlohmann::json(e.heldout_gain) : nullptr},
                       {"confounded", confounds_json(e.confounded)}});
  }
  j["effects"] = effects;
  j["final"] = {
      {"rmse", r.final_rmse}, {"improvement", r.improvement}, {"parameters", r.final_parameters}};
  nlohmann::json cands = nlohmann::json::array();
  for (const CandidateScore& c : r.candidates) {
    cands.push_back({{"id", c.id},
                     {"score", c.bic},
                     {"rmse", c.rmse},
                     {"aic", c.aic},
                     {"delta_bic", c.delta_bic},
                     {"chi2", c.cost},
                     {"status", c.status},
                     {"on_top_of", c.on_top_of},
                     {"validated", optional_json(c.validated)},
                     {"windows_before", c.windows_before},
                     {"windows_after", c.windows_after},
                     {"located_mismatch_before", c.located_before},
                     {"located_mismatch_after", c.located_after},
                     {"short_event_samples", c.short_samples},
                     {"short_mismatch_before", c.short_before},
                     {"short_mismatch_after", c.short_after},
                     {"short_noise_level", c.short_level},
                     {"heldout_gain", c.validated ? nlohmann::json(c.heldout_gain) : nullptr},
                     {"parameters", c.parameters}});
  }
  j["candidates"] = cands;
  j["unexplained"] = r.unexplained;
  j["remaining"] = windows_json(r.remaining);
  j["noise"] = r.noise;
  j["timing_noise"] = r.timing_noise;
  j["verdict"] = r.verdict;
  j["validation"] = r.not_validated_reason.empty()
                        ? nlohmann::json({{"held_out", true}})
                        : nlohmann::json({{"held_out", false}, {"reason", r.not_validated_reason}});
  if (!r.warnings.empty()) j["warnings"] = r.warnings;
  j["time_split"] = r.time_split;
  j["statistics"] = {{"samples", r.samples},
                     {"baseline_chi2", r.baseline_chi2},
                     {"calibrated_chi2", r.calibrated_chi2},
                     {"final_chi2", r.final_chi2},
                     {"simulations", r.simulations},
                     {"seconds", r.seconds}};
  // A recording's name in another encoding is written with U+FFFD, not an exception.
  return j.dump(2, ' ', false, nlohmann::json::error_handler_t::replace) + "\n";
}

namespace {
// "What the data cannot tell apart": each confounded pair with the test that separates it.
std::string confounds_markdown(const DiagnosisReport& r) {
  std::string s;
  for (const FittedEffect& e : r.effects)
    for (const Confound& c : e.confounded)
      s += fmt::format(
          "- **{}** vs **{}**: {}. {}: {}.\n", e.id, c.rival, c.evidence,
          c.settled ? "Separated here by the held-out check; in general" : "To separate them",
          c.test);
  if (s.empty()) return s;
  return "\n## What the data cannot tell apart\n\n" + s;
}

// Acquisition effects fitted per acquisition: one row per recording, its values side by side.
std::string per_recording_markdown(const DiagnosisReport& r) {
  std::string s;
  for (const FittedEffect& e : r.effects) {
    if (e.per_recording.empty()) continue;
    std::vector<std::string> names;
    for (const auto& [rec, values] : e.per_recording)
      for (const auto& [name, v] : values)
        if (std::find(names.begin(), names.end(), name) == names.end()) names.push_back(name);
    s += fmt::format(
        "\n**{}** per recording (each acquisition fitted on its own recordings):\n\n"
        "| recording | acquisition |",
        e.id);
    for (const std::string& n : names) s += fmt::format(" {} [{}] |", n, unit_of(e.id, n));
    s += "\n|---|---|";
    for (size_t i = 0; i < names.size(); ++i) s += "---|";
    s += "\n";
    for (const std::string& rec : r.recordings) {
      if (!e.per_recording.count(rec)) continue;
      s += fmt::format("| {} | {} |", rec, r.acquisition.count(rec) ? r.acquisition.at(rec) : "");
      for (const std::string& n : names) {
        const auto& values = e.per_recording.at(rec);
        s += values.count(n) ? " " + finite_cell(values.at(n)) + " |" : std::string(" - |");
      }
      s += "\n";
    }
  }
  return s;
}
}  // namespace

std::string report_markdown(const DiagnosisReport& r) {
  std::string s = "# Diagnosis\n\n**Verdict.** " + r.verdict + "\n\n";
  s += provenance_text(diagnosis_provenance(r)) + "\n\n";
  s += fmt::format("Recordings: {}. Samples N = {}; {} simulations in {:.1f} s.\n\n",
                   fmt::join(r.recordings, ", "), r.samples, r.simulations, r.seconds);
  s += "## RMSE per channel\n\n| channel | baseline | calibrated | final | improvement |\n"
       "|---|---|---|---|---|\n";
  for (const auto& entry : r.baseline_rmse) {
    // Named copies, not structured bindings: C++20 lets a lambda capture a binding, clang 14
    // (the fuzz build) does not.
    const std::string& ch = entry.first;
    const double b = entry.second;
    const double k = channel_display_scale(ch);
    auto at = [&](const std::map<std::string, double>& m) {
      return m.count(ch) ? finite_cell(k * m.at(ch)) : std::string("-");
    };
    s += fmt::format("| {} [{}] | {} | {} | {} | {:.1f} % |\n", ch, channel_display_unit(ch),
                     finite_cell(k * b), at(r.calibrated_rmse), at(r.final_rmse),
                     100.0 * (r.improvement.count(ch) ? r.improvement.at(ch) : 0.0));
  }
  s += "\nUnits: F in N, p in kPa, T in K (report.json: SI, p in Pa).\n\n";
  if (!r.warnings.empty()) {
    s += "## Warnings about the recordings\n\n";
    for (const std::string& w : r.warnings) s += "- " + w + "\n";
    s += "\n";
  }
  s += "## Effects named\n\n";
  if (r.effects.empty()) s += "None.\n";
  if (r.stopped_at_noise_level)
    s += "(The model left no mismatch window of at least the decisive size: at the noise level "
         "no further effect was tried.)\n";
  for (const FittedEffect& e : r.effects) {
    s += fmt::format("- **{}**: ", e.id);
    for (const auto& [name, v] : e.parameters)
      s += fmt::format("{} = {} +- {} {}; ", name, finite_cell(v),
                       finite_cell(e.uncertainty.at(name), 2), unit_of(e.id, name));
    s += e.evidence;
    s += e.validated ? fmt::format("; validated on held-out recordings (gain {})\n",
                                   finite_cell(e.heldout_gain))
                     : "; not validated (" + r.not_validated_reason + ")\n";
  }
  s += per_recording_markdown(r);
  s += "\nUncertainties are one sigma from the Gauss-Newton covariance of the noise-scaled "
       "residuals: they hold for the noise only, not for model-form error (the proof study, "
       "results/diagnosis/proof.md, shows the actual errors).\n";
  s += "\n## Nominal parameters\n\n| parameter | nominal recalibrated alone | final model |\n"
       "|---|---|---|\n";
  for (const auto& [name, v] : r.calibrated_parameters) {
    const std::string u = unit_of("", name);
    s += fmt::format("| {}{} | {} +- {} | {} |\n", name, u == "-" ? "" : " [" + u + "]",
                     finite_cell(v), finite_cell(r.calibrated_uncertainty.at(name), 2),
                     r.final_parameters.count(name) ? finite_cell(r.final_parameters.at(name))
                                                    : std::string("-"));
  }
  s += "\n## Candidates (BIC = chi2 + k ln N; dBIC > 0 is better than the model it was added "
       "to)\n\n| id | on top of | chi2 | dBIC | validated | status |\n|---|---|---|---|---|---|\n";
  for (const CandidateScore& c : r.candidates) {
    s += fmt::format("| {} | {} | {} | {} | {} | {} |\n", c.id,
                     c.on_top_of.empty() ? "-" : fmt::format("{}", fmt::join(c.on_top_of, "+")),
                     finite_cell(c.cost), finite_cell(c.delta_bic),
                     c.validated ? (*c.validated ? "yes" : "no") : "-", c.status);
  }
  s += confounds_markdown(r);
  auto table = [&](const std::vector<MismatchWindow>& ws, size_t limit) {
    std::string t =
        "| recording | channel | t_start [s] | t_end [s] | phase | size [N, kPa, K] | "
        "size/noise |\n"
        "|---|---|---|---|---|---|---|\n";
    for (size_t i = 0; i < ws.size() && i < limit; ++i) {
      const MismatchWindow& w = ws[i];
      t += fmt::format("| {} | {} | {:.4f} | {:.4f} | {} | {} | {} |\n", w.recording, w.channel,
                       w.t_start, w.t_end, w.phase,
                       finite_cell(w.size * channel_display_scale(w.channel)),
                       finite_cell(w.size_in_noise, 3));
    }
    if (ws.size() > limit) t += fmt::format("\n({} more in report.json)\n", ws.size() - limit);
    return t;
  };
  s += fmt::format("\n## Mismatch of the nominal baseline ({} windows, largest first)\n\n",
                   r.mismatch.size());
  s += r.mismatch.empty() ? std::string("None.\n") : table(r.mismatch, 15);
  s += fmt::format("\n## Mismatch left by the final model ({} windows)\n\n", r.remaining.size());
  s += r.remaining.empty() ? std::string("None.\n") : table(r.remaining, 15);
  s += "\n## Time split (wall time, s)\n\n| phase | s |\n|---|---|\n";
  for (const auto& [phase, t] : r.time_split) s += fmt::format("| {} | {:.2f} |\n", phase, t);
  s += "\n## Noise estimated from the data (1 sigma)\n\n";
  for (const auto& [rec, chans] : r.noise) {
    s += "- " + rec + ":";
    for (const auto& [ch, v] : chans)
      s += fmt::format(" {} {} {};", ch, finite_cell(v * channel_display_scale(ch), 3),
                       channel_display_unit(ch));
    const auto timing = r.timing_noise.find(rec);
    if (timing != r.timing_noise.end())
      s += fmt::format(" sample times {} ms (timing noise sigma_t, on the final model);",
                       finite_cell(timing->second * 1e3, 3));
    s += "\n";
  }
  return s;
}

std::string calibrated_toml(const DiagnosisReport& r) {
  std::string s = fmt::format(
      "# Calibrated model written by `paa diagnose` (app/diagnosis_report.h calibrated_toml): the "
      "nominal\n# device of {} with the values fitted on {}.\n# Verdict: {}\n#\n"
      "# Loadable as a config (`paa simulate FILE`: no [test] table, so the default impact "
      "drive;\n# add a [test] table for your test), as the device tables of a `paa optimize` "
      "problem\n# file or a `paa sweep` study, and by `paa replay FILE R.csv`, which drives it "
      "with a\n# recording's z(t) and valve column and reports the residual per channel.\n#\n",
      one_line(r.calibrated_from), one_line(fmt::format("{}", fmt::join(r.recordings, ", "))),
      one_line(r.verdict));
  // The measurement chain is not the device (RECORDINGS.md): its values belong to a recording.
  bool any_acquisition = false;
  for (const FittedEffect& e : r.effects) {
    const int id = find_effect(e.id);
    if (id < 0 || kEffects[id].domain != EffectDomain::kAcquisition) continue;
    any_acquisition = true;
    if (r.single_acquisition) {
      s += fmt::format(
          "# [effects.{}] describes the measurement chain, not the device: it is the acquisition "
          "of\n# {} (one acquisition). A recording made with another logger or sensor needs its "
          "own:\n# `paa replay FILE R.csv --fit-acquisition` fits it on that recording.\n",
          e.id, one_line(fmt::format("{}", fmt::join(r.recordings, ", "))));
      continue;
    }
    s += fmt::format(
        "# {} (measurement chain, not the device) differs per acquisition and is left out of "
        "the\n# tables; replay one of these recordings with `--fit-acquisition` (or add the "
        "table):\n",
        e.id);
    for (const auto& [rec, values] : e.per_recording) {
      s += "#   " + one_line(rec) + ":";
      for (const auto& [name, v] : values) s += fmt::format(" {} = {:.6g}", name, v);
      s += "\n";
    }
  }
  if (!any_acquisition) s += "# No acquisition effect (channel delay, sensor lag) was named.\n";
  std::string fitted_initial;
  for (const auto& [name, v] : r.final_parameters)
    if (name.rfind("temperature_", 0) == 0)
      fitted_initial += fmt::format(" {} = {:.6g} K;", name, v);
  s += fmt::format(
      "# [initial] is the state at the first sample of {} (its toml){}.\n"
      "# Modelling choices of the diagnosis that are not config keys: Coulomb friction smoothed "
      "as\n# f tanh(zdot / v_s) and the recorded z smoothed before it drives the model "
      "(DiagnosisOptions).\n\n",
      one_line(r.calibrated_from),
      fitted_initial.empty()
          ? std::string()
          : "; the initial temperatures the diagnosis fitted per recording\n# (no temperature "
            "channel) were:" +
                fitted_initial);
  // Everything but [test]: the drive is the user's (a recording's table drive would need its csv).
  const std::string tables = to_toml(r.calibrated_model);
  return s + tables.substr(0, tables.find("\n[test]\n")) + "\n";
}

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
    // (core/text.h safe_file_stem) so that no name reaches gnuplot or the file system as anything
    // else.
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

}  // namespace paa
