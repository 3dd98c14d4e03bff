#include "studies/plots.h"

#include <cstdio>
#include <mutex>

#include "studies/io.h"

namespace paa {

namespace {

// True when gnuplot accepts the pngcairo terminal (checked once per process).
bool have_pngcairo() {
  static std::once_flag once;
  static bool cairo = false;
  std::call_once(once, [] {
    FILE* pipe = ::popen("gnuplot -e 'set terminal pngcairo' 2>&1", "r");
    if (!pipe) return;
    std::string output;
    char buf[256];
    while (std::fgets(buf, sizeof buf, pipe)) output += buf;
    cairo = ::pclose(pipe) == 0 && output.find("unknown") == std::string::npos;
  });
  return cairo;
}

bool is_digits(const std::string& s) {
  if (s.empty()) return false;
  for (char c : s)
    if (c < '0' || c > '9') return false;
  return true;
}

// A gnuplot `using` expression for one column, scaled.
std::string column_expr(const std::string& column, double scale) {
  const std::string col =
      is_digits(column) ? "column(" + column + ")" : "column(" + gnuplot_quote(column) + ")";
  if (scale == 1.0) return "(" + col + ")";
  return "(" + col + "*" + format_number(scale) + ")";
}

}  // namespace

std::string gnuplot_quote(const std::string& text) {
  std::string out = "'";
  for (char c : text) {
    if (c == '\'') out += '\'';
    if (c == '\n') {
      out += ' ';
      continue;
    }
    out += c;
  }
  return out + "'";
}

std::string gnuplot_png_terminal(int width, int height) {
  const std::string size = " size " + std::to_string(width) + "," + std::to_string(height);
  if (have_pngcairo()) return "set terminal pngcairo" + size + " noenhanced font ',11'\n";
  return "set terminal png" + size + " noenhanced\n";
}

bool plot_lines(const std::string& dir, const std::string& name, const std::string& title,
                const std::string& xlabel, const std::string& ylabel,
                const std::vector<Curve>& curves, std::string* error, const PlotStyle& style) {
  if (curves.empty()) {
    if (error) *error = name + ": no curves to plot";
    return false;
  }
  std::string s = gnuplot_png_terminal(style.width, style.height);
  s += "set output " + gnuplot_quote(name + ".png") + "\n";
  s += "set datafile separator ','\n";
  s += "set datafile columnheaders\n";  // the first row names the columns
  s += "set title " + gnuplot_quote(title) + "\n";
  s += "set xlabel " + gnuplot_quote(xlabel) + "\n";
  s += "set ylabel " + gnuplot_quote(ylabel) + "\n";
  s += "set grid\n";
  if (style.x_tight) s += "set autoscale xfix\n";
  if (style.key == "off") {
    s += "unset key\n";
  } else {
    s += "set key " + style.key + "\n";
  }
  s += "plot ";
  for (size_t i = 0; i < curves.size(); ++i) {
    const Curve& c = curves[i];
    if (i) s += ", \\\n     ";
    s += gnuplot_quote(c.data_file) + " using " + column_expr(c.x, c.x_scale) + ":" +
         column_expr(c.y, c.y_scale) + " with " + c.style + " lw " +
         format_number(style.line_width) + (c.options.empty() ? "" : " " + c.options) +
         (c.legend.empty() ? " notitle" : " title " + gnuplot_quote(c.legend));
  }
  s += "\n";
  return run_gnuplot(dir, name, s, error);
}

bool plot_timeseries(const std::string& dir, const std::string& csv_file, const std::string& prefix,
                     const std::string& title, std::string* error,
                     std::vector<std::string>* written) {
  struct Spec {
    std::string suffix, what, xlabel, ylabel;
    std::vector<Curve> curves;
  };
  // Display units: z in mm (x 1e3), pressures in MPa absolute (x 1e-6), forces in N, t in s.
  const std::vector<Spec> specs = {
      {"displacement", "displacement", "t [s]", "z [mm]", {{csv_file, "t", "z", "", 1.0, 1e3}}},
      {"force", "force", "t [s]", "F_e [N]", {{csv_file, "t", "F_e", "", 1.0, 1.0}}},
      {"pressures",
       "pressures",
       "t [s]",
       "p [MPa, absolute]",
       {{csv_file, "t", "p_C", "p_C", 1.0, 1e-6}, {csv_file, "t", "p_D", "p_D", 1.0, 1e-6}}},
      {"force_displacement",
       "force against displacement",
       "z [mm]",
       "F_e [N]",
       {{csv_file, "z", "F_e", "", 1e3, 1.0}}},
  };
  bool ok = true;
  std::string errors;
  for (const Spec& spec : specs) {
    const std::string name = prefix.empty() ? spec.suffix : prefix + "_" + spec.suffix;
    std::string e;
    if (plot_lines(dir, name, title + ": " + spec.what, spec.xlabel, spec.ylabel, spec.curves,
                   &e)) {
      if (written) written->push_back(name + ".png");
    } else {
      ok = false;
      errors += e + "\n";
    }
  }
  if (!ok && error) *error = errors;
  return ok;
}

}  // namespace paa
