#include "app/plots.h"

#include <signal.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cctype>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <mutex>
#include <stdexcept>

#include "app/io.h"
#include "app/process.h"
#include "studies/summary.h"

namespace paa {

namespace fs = std::filesystem;

namespace {

// True when gnuplot accepts the pngcairo terminal (checked once per process).
bool have_pngcairo() {
  static std::once_flag once;
  static bool cairo = false;
  std::call_once(once, [] {
    const ProcessResult run = run_process({"gnuplot", "-e", "set terminal pngcairo"});
    cairo = run.ok() && run.output.find("unknown") == std::string::npos;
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

std::string gnuplot_file(const std::string& name) {
  const bool plain = !name.empty() && (std::isalnum(static_cast<unsigned char>(name[0])) ||
                                       name[0] == '_' || name[0] == '/');
  std::string text = plain ? name : "./" + name;
  std::string out = "'";
  for (char c : text) {
    if (c == '\'') out += '\'';
    out += c;
  }
  return out + "'";
}

namespace {

std::atomic<unsigned long> plot_counter{0};

// A PNG ends with its IEND chunk: length 0, "IEND", CRC ae 42 60 82.
bool whole_png(const fs::path& path) {
  static const unsigned char kEnd[12] = {0, 0, 0, 0, 'I', 'E', 'N', 'D', 0xae, 0x42, 0x60, 0x82};
  std::ifstream in(path, std::ios::binary | std::ios::ate);
  if (!in) return false;
  const std::streamoff size = in.tellg();
  if (size < 8 + 12) return false;
  in.seekg(size - 12);
  unsigned char tail[12];
  if (!in.read(reinterpret_cast<char*>(tail), 12)) return false;
  return std::equal(tail, tail + 12, kEnd);
}

// The script with `set output <file>` after its leading `set terminal` line (or first).
std::string with_output(const std::string& script, const std::string& file) {
  const std::string line = "set output " + gnuplot_file(file) + "\n";
  if (script.rfind("set terminal", 0) == 0) {
    const size_t eol = script.find('\n');
    if (eol != std::string::npos) return script.substr(0, eol + 1) + line + script.substr(eol + 1);
  }
  return line + script;
}

}  // namespace

bool run_gnuplot(const std::string& dir, const std::string& name, const std::string& script,
                 std::string* error) {
  for (char c : name) {
    if (c == '/' || static_cast<unsigned char>(c) < 0x20) {
      throw std::logic_error("run_gnuplot: plot name is not a plain file name (safe_file_stem)");
    }
  }
  if (name.empty()) throw std::logic_error("run_gnuplot: empty plot name");
  const fs::path folder = dir.empty() ? fs::path(".") : fs::path(dir);
  const std::string png = name + ".png";
  const std::string unique =
      std::to_string(::getpid()) + "-" + std::to_string(plot_counter.fetch_add(1));
  const std::string tmp_png = ".paa-plot-" + unique + ".png";
  const std::string tmp_script = ".paa-plot-" + unique + ".gp";
  write_file_atomic((folder / tmp_script).string(), with_output(script, tmp_png));
  const ProcessResult run = run_process({"gnuplot", tmp_script}, folder.string());
  std::error_code ec;
  fs::remove(folder / tmp_script, ec);
  auto fail = [&](const std::string& why) {
    fs::remove(folder / tmp_png, ec);
    if (error) *error = why;
    return false;
  };
  if (!run.started) return fail("gnuplot not run: " + run.error);
  if (!run.ok()) {
    // A full disk (or a file size limit: SIGXFSZ) is a write error, not a failed plot.
    const bool no_space = run.output.find("No space left") != std::string::npos ||
                          run.output.find("File too large") != std::string::npos ||
                          run.signal == SIGXFSZ;
    if (no_space) {
      fs::remove(folder / tmp_png, ec);
      throw std::runtime_error((folder / png).string() + ": cannot write (gnuplot: " +
                               (run.output.empty() ? "file size limit exceeded" : run.output) +
                               ")");
    }
    return fail("gnuplot failed on " + (folder / (name + ".gp")).string() + ": " +
                (run.signal ? "killed by signal " + std::to_string(run.signal) : run.output));
  }
  if (!whole_png(folder / tmp_png)) {
    fs::remove(folder / tmp_png, ec);
    throw std::runtime_error((folder / png).string() +
                             ": cannot write: gnuplot left an incomplete PNG (disk full?)" +
                             (run.output.empty() ? "" : ": " + run.output));
  }
  if (::rename((folder / tmp_png).c_str(), (folder / png).c_str()) != 0) {
    const int rename_error = errno;
    fs::remove(folder / tmp_png, ec);
    throw std::runtime_error((folder / png).string() +
                             ": cannot rename into place: " + std::strerror(rename_error));
  }
  write_file_atomic((folder / (name + ".gp")).string(), with_output(script, png));
  return true;
}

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
  s += style.preamble;
  if (!style.preamble.empty() && style.preamble.back() != '\n') s += "\n";
  s += "plot ";
  for (size_t i = 0; i < curves.size(); ++i) {
    const Curve& c = curves[i];
    if (i) s += ", \\\n     ";
    s += gnuplot_file(c.data_file) + " using " + column_expr(c.x, c.x_scale) + ":" +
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
  namespace c = timeseries_column;
  const std::vector<Spec> specs = {
      {"displacement",
       "displacement",
       "t [s]",
       "z [mm]",
       {{csv_file, c::kTime, c::kDisplacement, "", 1.0, 1e3}}},
      {"force", "force", "t [s]", "F_e [N]", {{csv_file, c::kTime, c::kForce, "", 1.0, 1.0}}},
      {"pressures",
       "pressures",
       "t [s]",
       "p [MPa, absolute]",
       {{csv_file, c::kTime, c::kPressureC, "p_C", 1.0, 1e-6},
        {csv_file, c::kTime, c::kPressureD, "p_D", 1.0, 1e-6}}},
      {"force_displacement",
       "force against displacement",
       "z [mm]",
       "F_e [N]",
       {{csv_file, c::kDisplacement, c::kForce, "", 1e3, 1.0}}},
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

bool plot_simulation(const std::string& dir, const std::string& name, const std::string& csv_file,
                     const std::string& title, const SimulationMarks& marks, std::string* error) {
  const std::string f = gnuplot_file(csv_file);
  namespace c = timeseries_column;
  const std::string t = column_expr(c::kTime, 1.0);
  std::string s = gnuplot_png_terminal(1000, 1350);
  s += "set datafile separator ','\n";
  s += "set datafile columnheaders\n";
  s += "set grid\n";
  s += "set autoscale xfix\n";
  // The same plot area in every panel (the time axes line up), the legends right of it.
  s += "set lmargin at screen 0.10\nset rmargin at screen 0.70\n";
  s += "set offsets 0, 0, graph 0.06, graph 0.06\n";  // no curve or mark on a frame
  s += "set key outside right top\n";
  s += "set multiplot layout 5,1 title " + gnuplot_quote(title) + "\n";
  s += "set format x ''\n";
  s += "set ylabel 'z [mm]'\n";
  s += "plot " + f + " using " + t + ":" + column_expr(c::kDisplacement, 1e3) +
       " with lines lw 1.5 title 'z', \\\n";
  s += "     " + format_number(marks.stroke * 1e3) + " with lines dt 2 lw 1.5 lc rgb 'red' title " +
       gnuplot_quote("stroke s = " + format_number(marks.stroke * 1e3) + " mm") + "\n";
  s += "set ylabel 'force [N]'\n";
  s += "plot " + f + " using " + t + ":(abs(" + column_expr(c::kGasForce, 1.0) +
       ")) with lines lw 1.5 title '|F_gas|, the relay input', \\\n";
  s += "     " + f + " using " + t + ":" + column_expr(c::kForce, 1.0) +
       " with lines lw 1 lc rgb 'gray40' title 'F_e (reaction)'";
  if (marks.valve) {
    s += ", \\\n     " + format_number(marks.force_ref + marks.hysteresis) +
         " with lines dt 2 lw 1.5 lc rgb 'red' title " +
         gnuplot_quote("opens: F_ref + dF = " + format_number(marks.force_ref + marks.hysteresis) +
                       " N") +
         ", \\\n     " + format_number(marks.force_ref - marks.hysteresis) +
         " with lines dt 3 lw 1.5 lc rgb 'dark-green' title " +
         gnuplot_quote("closes: F_ref - dF = " + format_number(marks.force_ref - marks.hysteresis) +
                       " N");
  }
  s += "\n";
  s += "set ylabel 'valve'\nset yrange [-0.15:1.15]\nset ytics ('closed' 0, 'open' 1)\n";
  s += "plot " + f + " using " + t + ":" + column_expr(c::kValve, 1.0) +
       " with steps lw 1.5 title " +
       gnuplot_quote(marks.valve ? "valve state" : "valve state (no valve)") + "\n";
  s += "set autoscale y\nset ytics autofreq\n";
  s += "set ylabel 'p [MPa, absolute]'\n";
  s += "plot " + f + " using " + t + ":" + column_expr(c::kPressureC, 1e-6) +
       " with lines lw 1.5 title 'p_C', \\\n     " + f + " using " + t + ":" +
       column_expr(c::kPressureD, 1e-6) + " with lines lw 1.5 title 'p_D'\n";
  s += "set format x '% g'\nset xlabel 't [s]'\n";
  s += "set ylabel 'T [K]'\n";
  s += "plot " + f + " using " + t + ":" + column_expr(c::kTemperatureC, 1.0) +
       " with lines lw 1.5 title 'T_C', \\\n     " + f + " using " + t + ":" +
       column_expr(c::kTemperatureD, 1.0) + " with lines lw 1.5 title 'T_D'\n";
  s += "unset multiplot\n";
  return run_gnuplot(dir, name, s, error);
}

}  // namespace paa
