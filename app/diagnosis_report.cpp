// The files of a diagnosis (app/diagnosis_report.h).
#include "app/diagnosis_report.h"

#include <fmt/format.h>

#include <set>
#include <vector>

#include "core/text.h"
#include "studies/diagnosis_plots.h"
#include "studies/io.h"
#include "studies/plots.h"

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

}  // namespace paa
