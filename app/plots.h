// plots.h: reusable gnuplot plots (PNG) of CSV data: time plots of a simulation, force-
// displacement loops, and overlays of several curves from several files.
//
// Contract: every function writes DIR/NAME.png and keeps its script beside it as DIR/NAME.gp
// (run_gnuplot below), and returns false with `error` filled when gnuplot is missing
// or fails: a plot is never fatal for the study that asks for it. Data files are named
// relative to DIR and must be CSV files with a header row (as CsvTable writes them); columns
// are named by their header (e.g. "t [s]", "F_e [N]"), or by a 1-based number given as digits.
// Images are 900 x 600 pixels, terminal pngcairo when this gnuplot has it, else png.
// Units: the data are SI (timeseries_csv); a Curve's scale factors convert them for display
// (e.g. y_scale = 1e-6 for Pa -> MPa), and the axis labels must name the displayed unit.
#pragma once

#include <string>
#include <utility>
#include <vector>

namespace paa {

// One curve of a plot: column `y` against column `x` of a CSV file. Brace-initialisable
// in field order, e.g. {"run.csv", "t", "p_C", "p_C", 1.0, 1e-6}.
struct Curve {
  Curve() = default;
  Curve(std::string data_file_, std::string x_, std::string y_, std::string legend_ = "",
        double x_scale_ = 1.0, double y_scale_ = 1.0, std::string style_ = "lines",
        std::string options_ = "")
      : data_file(std::move(data_file_)),
        x(std::move(x_)),
        y(std::move(y_)),
        legend(std::move(legend_)),
        x_scale(x_scale_),
        y_scale(y_scale_),
        style(std::move(style_)),
        options(std::move(options_)) {}

  std::string data_file;        // CSV file, relative to the plot's folder
  std::string x;                // column header name, or a 1-based column number as digits
  std::string y;                // column header name, or a 1-based column number as digits
  std::string legend;           // key entry; empty = no key entry
  double x_scale = 1.0;         // [-] displayed x = x_scale * column value
  double y_scale = 1.0;         // [-] displayed y = y_scale * column value
  std::string style = "lines";  // gnuplot style: "lines", "steps", "points", "linespoints"
  // Extra gnuplot plot-element options, e.g. "lc 3 dt 2" (colour 3, dashed); empty = automatic.
  std::string options;
};

// Axis and image settings of a plot. Brace-initialisable in field order.
struct PlotStyle {
  PlotStyle(int width_ = 900, int height_ = 600, std::string key_ = "top right",
            double line_width_ = 1.5, bool x_tight_ = true, std::string preamble_ = "")
      : width(width_),
        height(height_),
        key(std::move(key_)),
        line_width(line_width_),
        x_tight(x_tight_),
        preamble(std::move(preamble_)) {}

  int width;          // [px]
  int height;         // [px]
  std::string key;    // gnuplot `set key` argument, e.g. "top left", "below"; "off" hides it
  double line_width;  // [-] gnuplot lw
  bool x_tight;       // x axis ends at the data (gnuplot `set autoscale xfix`)
  // gnuplot commands put right before `plot` (after the axes and the key): ranges, limit lines
  // (`set arrow`), their labels, a palette and its colour box; empty = none.
  std::string preamble;
};

// DIR/NAME.png: every curve on one pair of axes.
bool plot_lines(const std::string& dir, const std::string& name, const std::string& title,
                const std::string& xlabel, const std::string& ylabel,
                const std::vector<Curve>& curves, std::string* error, const PlotStyle& style = {});

// The four plots of one simulation from a timeseries.csv (columns t [s], z [m], F_e [N], p_C, p_D
// [Pa]: studies/summary.h timeseries_column) in DIR: PREFIX_displacement.png (z [mm] vs t [s]),
// PREFIX_force.png (F_e [N] vs t), PREFIX_pressures.png (p_C, p_D [MPa absolute] vs t) and
// PREFIX_force_displacement.png (F_e [N] vs z [mm]). `title` heads each plot. Returns false
// (error: every failure, one per line) when any plot failed; the others are still made.
// An empty prefix names them displacement.png, force.png, ... `written` (optional) receives the
// names of the PNG files made.
// What a reviewer reads a simulation against: the stroke s, the relay's thresholds
// F_ref +- dF (on |F_gas|, MODEL.md 5) and whether there is a valve at all.
struct SimulationMarks {
  double stroke = 0.0;      // [m]
  double force_ref = 0.0;   // [N] the run's F_ref (an impact's scheduled one)
  double hysteresis = 0.0;  // [N] dF
  bool valve = true;        // false: a sealed gas spring (no thresholds drawn)
};

// DIR/NAME.png: one figure of a simulation from a timeseries.csv (studies/summary.h), five
// panels on one time axis: z [mm] with the stroke s; |F_gas| (the relay's input) and F_e [N]
// with F_ref + dF (opens) and F_ref - dF (closes); the valve state; p_C, p_D [MPa absolute];
// T_C, T_D [K]. Legends outside the panels, right. Returns false (error) when gnuplot failed.
bool plot_simulation(const std::string& dir, const std::string& name, const std::string& csv_file,
                     const std::string& title, const SimulationMarks& marks, std::string* error);

bool plot_timeseries(const std::string& dir, const std::string& csv_file, const std::string& prefix,
                     const std::string& title, std::string* error,
                     std::vector<std::string>* written = nullptr);

// Runs gnuplot on `script` in `dir` to make DIR/NAME.png, without a shell (process.h): the
// script must not set its output. gnuplot writes a temporary file in DIR (`set output` is put
// after the script's leading `set terminal` line), which is renamed to NAME.png once gnuplot
// ended and the file is a whole PNG (it ends with the IEND chunk). The script is kept beside the
// plot as NAME.gp with `set output 'NAME.png'`, so that a reader can rerun it. NAME must be a
// plain file name (no '/', no control character): a programmer error otherwise.
// Returns false and fills `error` when gnuplot is missing or fails on the script (not fatal: a
// study reports it). Throws std::runtime_error naming the file when a file could not be
// written whole (a full disk is an error, never a truncated plot).
bool run_gnuplot(const std::string& dir, const std::string& name, const std::string& script,
                 std::string* error);

// A file name for a gnuplot script: quoted (gnuplot_quote of plots.h) and, when it starts with
// anything but a letter, digit or '_', prefixed by "./" so that gnuplot never reads it as a
// pipe ('<cmd' or '|cmd').
std::string gnuplot_file(const std::string& name);

// Quotes a text for a gnuplot script (single quotes, '' inside).
std::string gnuplot_quote(const std::string& text);

// The terminal line this machine's gnuplot supports ("set terminal pngcairo ..." or png).
std::string gnuplot_png_terminal(int width, int height);

}  // namespace paa
