// The shared pieces of the diagnosis and replay plots: app/diagnosis_plots.h.
#include "app/diagnosis_plots.h"

#include <fmt/format.h>

#include "app/io.h"
#include "app/plots.h"
#include "core/tables.h"
#include "core/text.h"

namespace paa {

const char* channel_display_unit(const std::string& ch) {
  if (ch == "F") return "N";
  if (ch == "p_C" || ch == "p_D") return "kPa";
  return "K";
}

double channel_display_scale(const std::string& ch) {
  return (ch == "p_C" || ch == "p_D") ? 1e-3 : 1.0;
}

const char* channel_si_unit(const std::string& ch) {
  if (ch == "F") return "N";
  if (ch == "p_C" || ch == "p_D") return "Pa";
  return "K";
}

std::string plot_every(size_t n) {
  const size_t k = (n + kMaxPlottedPoints - 1) / kMaxPlottedPoints;
  return k > 1 ? fmt::format(" every {}", k) : std::string();
}

std::string panel_settings(double t0, double t1) {
  std::string s = "set datafile separator ','\nset datafile columnheaders\nset grid\n";
  // Fixed margins [character widths]: the panels of both columns line up on the time axis.
  s += "set lmargin 11\nset rmargin 3\n";
  s += "set key outside top center horizontal font ',9' samplen 2\n";
  s += "unset xlabel\n";
  if (t1 > t0) s += fmt::format("set xrange [{}:{}]\n", format_number(t0), format_number(t1));
  return s;
}

std::string time_axis_label() { return "set xlabel 't [s]'\n"; }

DrivePanels drive_panels(const DriveTrace& d, const std::string& dir, const std::string& stem,
                         bool z_on_last_row) {
  DrivePanels out;
  const std::string drive_name = "traces/" + stem + "_drive.csv";
  CsvTable csv({"t [s]", "z [m]", "valve_model [-]"});
  for (size_t i = 0; i < d.t.size(); ++i) {
    const std::string v = i < d.model_valve.size() ? std::to_string(d.model_valve[i]) : "";
    csv.add_row({format_number(d.t[i]), format_number(d.z[i]), v});
  }
  write_file_atomic(dir + "/" + drive_name, csv.str());
  const std::string drive_file = gnuplot_file(drive_name);
  // The time axis's label under the panels of the last row only.
  out.displacement =
      (z_on_last_row ? time_axis_label() : std::string("unset xlabel\n")) + "set ylabel 'z [mm]'\n";
  // The recorded z as a line through every row: a drive reads as a curve, and a line does not
  // hide anything under it (no thinning needed).
  out.displacement += fmt::format(
      "plot {} using 1:($2*1e3) with lines lw 1.2 lc rgb '#333333' title 'z of the drive "
      "(recorded)'\n",
      drive_file);

  std::string plots;
  if (!d.model_valve.empty()) {
    // Drawn first, wide and light: the recorded command stays readable on top of it.
    plots += fmt::format("{} using 1:3 with steps lw 5 lc rgb '#9ecae1' title 'model valve state'",
                         drive_file);
  }
  if (!d.command.empty()) {
    const std::string command_name = "traces/" + stem + "_valve.csv";
    CsvTable cmd({"t [s]", "valve_command [-]"});
    for (size_t i = 0; i < d.command_t.size(); ++i)
      cmd.add_row({format_number(d.command_t[i]), format_number(d.command[i])});
    write_file_atomic(dir + "/" + command_name, cmd.str());
    plots += std::string(plots.empty() ? "" : ", ") +
             fmt::format(
                 "{} using 1:2 with steps lw 1.2 lc rgb '#000000' title 'recorded valve "
                 "command'",
                 gnuplot_file(command_name));
  }
  out.valve = time_axis_label() +
              "set ylabel 'valve [-]'\nset yrange [-0.15:1.15]\nset ytics ('closed' 0, 'open' 1)\n";
  if (plots.empty()) {
    // Neither a command nor a model state (a failed model): an empty panel that says so.
    plots = fmt::format(
        "{} using 1:(0) with lines lc rgb '#ffffff' notitle, keyentry title 'no valve command "
        "recorded; the model failed'",
        drive_file);
  } else if (d.command.empty()) {
    plots += ", keyentry title '(no valve command recorded)'";
  }
  out.valve += "plot " + plots + "\nset autoscale y\nset ytics autofreq\n";
  return out;
}

}  // namespace paa
