// What is written of a replay: app/replay_report.h.
#include "app/replay_report.h"

#include <fmt/format.h>

#include <nlohmann/json.hpp>

#include "app/diagnosis_plots.h"
#include "app/io.h"
#include "app/plots.h"
#include "app/report_json.h"
#include "core/config.h"
#include "core/tables.h"
#include "core/text.h"

namespace paa {

namespace {

// The model file is the input (as every config's provenance), the recording beside it.
nlohmann::json replay_provenance(const ReplayResult& r, const std::string& model_path) {
  Config model;
  model.source = r.model_source.empty() ? model_path : r.model_source;
  model.source_hash = r.model_hash;
  model.overrides = r.model_overrides;
  nlohmann::json p = provenance_json(model);
  p["recordings"] = recordings_provenance_json({r.recording_files});
  return p;
}

std::string replay_json(const ReplayResult& r, const std::string& model_path) {
  nlohmann::json j;
  j["format"] = "paa-replay/1";
  j["provenance"] = replay_provenance(r, model_path);
  j["model"] = model_path;
  j["recording"] = r.recording;
  j["ok"] = r.ok;
  if (!r.ok) j["failure"] = r.failure;
  j["rmse"] = r.rmse;
  j["samples"] = r.samples;
  j["noise"] = r.noise;
  j["timing_noise"] = r.timing_noise;
  j["chi2"] = r.chi2;
  j["fitted"] = r.fitted;
  j["fit_status"] = r.fit_status;
  return j.dump(2, ' ', false, nlohmann::json::error_handler_t::replace) + "\n";
}

std::string replay_markdown(const ReplayResult& r, const std::string& model_path) {
  std::string s = fmt::format("# Replay of {} on {}\n\n", r.recording, model_path);
  s += provenance_text(replay_provenance(r, model_path)) + "\n\n";
  if (!r.ok) return s + "**Failed:** " + r.failure + "\n";
  s += "| channel | RMSE | noise (1 sigma, from the data) | samples |\n|---|---|---|---|\n";
  for (const auto& [ch, v] : r.rmse)
    s += fmt::format("| {} | {} {} | {} {} | {} |\n", ch,
                     table_number(v * channel_display_scale(ch)), channel_display_unit(ch),
                     table_number(r.noise.at(ch) * channel_display_scale(ch)),
                     channel_display_unit(ch), r.samples.at(ch));
  s += fmt::format("\nTiming noise of the sample times (sigma_t, from the data): {} ms.\n",
                   table_number(r.timing_noise * 1e3));
  s += "\nThe model's device and effects drive the recording's z(t) and valve column from its own "
       "initial state and controller.";
  if (r.fitted.empty()) {
    s += " Nothing was fitted on the recording.\n";
  } else {
    s += fmt::format(" Fitted on the recording itself ({}):", r.fit_status);
    for (const auto& [name, v] : r.fitted) s += fmt::format(" {} = {};", name, table_number(v));
    s += "\n";
  }
  return s;
}

}  // namespace

std::string write_replay(const ReplayResult& r, const std::string& model_path,
                         const std::string& dir) {
  make_directories(dir + "/traces");
  write_file_atomic(dir + "/summary.json", replay_json(r, model_path));
  write_file_atomic(dir + "/replay.md", replay_markdown(r, model_path));
  if (!r.ok || r.traces.empty()) return "";
  // A row per channel (the model line under the measured points), then the displacement and
  // the valve: one column, one time axis.
  const int rows = static_cast<int>(r.traces.size()) + 2;
  std::string s = gnuplot_png_terminal(1100, 240 * rows + 60);
  const double t0 = r.drive.t.empty() ? r.traces.front().t.front() : r.drive.t.front();
  const double t1 = r.drive.t.empty() ? r.traces.front().t.back() : r.drive.t.back();
  s += panel_settings(t0, t1);
  s += fmt::format("set multiplot layout {},1 title {}\n", rows,
                   gnuplot_quote(r.recording + " replayed on " + model_path));
  const std::string stem = "replay";  // traces/replay_drive.csv, traces/replay_valve.csv
  for (const ChannelTrace& tr : r.traces) {
    const char* u = channel_si_unit(tr.channel);
    CsvTable csv({"t [s]", fmt::format("measured [{}]", u), fmt::format("model [{}]", u),
                  fmt::format("residual [{}]", u)});
    auto g = [](double v) { return fmt::format("{:.7g}", v); };
    for (size_t i = 0; i < tr.t.size(); ++i)
      csv.add_row({format_number(tr.t[i]), g(tr.measured[i]), g(tr.final_model[i]),
                   g(tr.final_model[i] - tr.measured[i])});
    const std::string name = "traces/" + tr.channel + ".csv";
    write_file_atomic(dir + "/" + name, csv.str());
    const std::string file = gnuplot_file(name);
    s += "set ylabel " + gnuplot_quote(tr.channel + " [" + channel_display_unit(tr.channel) + "]") +
         "\n";
    // The model line first, the measured points after it: drawn above the line.
    s += fmt::format(
        "plot {0} using 1:($3*{1}) with lines lw 1.5 lc rgb '#1f77b4' title 'model (RMSE {2} "
        "{3})', {0} using 1:($2*{1}){4} with points pt 7 ps 0.2 lc rgb '#000000' title "
        "'measured'\n",
        file, format_number(channel_display_scale(tr.channel)),
        table_number(r.rmse.at(tr.channel) * channel_display_scale(tr.channel)),
        channel_display_unit(tr.channel), plot_every(tr.t.size()));
  }
  const DrivePanels panels = drive_panels(r.drive, dir, stem, false);
  s += panels.displacement + panels.valve;
  s += "unset multiplot\n";
  std::string err;
  if (!run_gnuplot(dir, "replay", s, &err)) return err;
  return "";
}

}  // namespace paa
