// catalogue.cpp: the bad inputs by class (catalogue.h).
//
// Each class is one of the issue's (issue 8: shell injection through names, unbounded runs,
// the suite's own files, half-written output, recordings that contradict their toml, unclear
// messages) or one the readers already refused (missing, empty, binary, truncated, wrong type,
// duplicate key, unknown key, non-UTF-8, CRLF and BOM, times, NaN cells, one row, huge files).
// The inputs are built from the project's own defaults (to_toml of the built-in config and
// problem, a synthetic recording) with one thing broken, so that the message must name exactly
// that thing.
#include "tests/robustness/catalogue.h"

#include <fmt/format.h>
#include <signal.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <limits>
#include <mutex>
#include <random>
#include <set>

#include "core/config.h"
#include "core/effects.h"
#include "core/parameters.h"
#include "core/recording.h"
#include "optim/design_problem.h"
#include "studies/diagnosis.h"

namespace paa::robustness {

namespace {

// ---------------------------------------------------------------------------------------------
// Inputs
// ---------------------------------------------------------------------------------------------

// Names that a shell would act on: quotes, $(), backquotes, ; & |, spaces and a newline, each
// in the output folder's name and in the names of the files read (configs, studies, problems,
// recording folders and recordings).
const std::string kHostile = "o'; touch INJECTED; echo '$(touch X)`touch Y` & | \" \nz";
const std::string kHostileStem = "a';touch PWNED;'b $(touch Q)`touch R` & | \" \nc";
const std::string kPipeStem = "|touch PIPE";

std::string impact_toml() { return to_toml(default_config()); }

std::string drive_toml(DriveKind kind) {
  Config c = default_config();
  c.drive.kind = kind;
  c.controller.force_ref = 300.0;
  return to_toml(c);
}

// `text` with `key = literal` in [table] (the line replaced, or added after the header).
std::string set_key(const std::string& text, const std::string& table, const std::string& key,
                    const std::string& literal) {
  const size_t header = text.find("[" + table + "]\n");
  if (header == std::string::npos) throw std::logic_error("set_key: no table " + table);
  const size_t body = header + table.size() + 3;
  size_t end = text.find("\n[", body);
  if (end == std::string::npos) end = text.size();
  for (size_t at = body; at < end;) {
    const size_t eol = text.find('\n', at);
    if (text.compare(at, key.size() + 3, key + " = ") == 0) {
      return text.substr(0, at) + key + " = " + literal + text.substr(eol);
    }
    at = eol + 1;
  }
  return text.substr(0, body) + key + " = " + literal + "\n" + text.substr(body);
}

// The 1-based line of `key = ` in [table].
int line_of(const std::string& text, const std::string& table, const std::string& key) {
  const size_t header = text.find("[" + table + "]\n");
  size_t at = text.find("\n" + key + " = ", header);
  if (header == std::string::npos || at == std::string::npos) return 0;
  int line = 1;
  for (size_t i = 0; i <= at; ++i) line += text[i] == '\n';
  return line;
}

std::string sweep_study(const std::string& sweep_extra = "") {
  return impact_toml() + "\n[sweep]\nchunk_size = 2\n" + sweep_extra +
         "\n[[sweep.parameter]]\nname = \"test.speed\"\nvalues = [3.0, 5.0]\n"
         "\n[[sweep.parameter]]\nname = \"initial.pressure\"\nmin = 3e5\nmax = 5e5\npoints = 3\n";
}

// A sweep that runs for about a second on one thread (kill -9 and concurrency cases).
std::string slow_sweep_study() {
  return drive_toml(DriveKind::kTriangle) +
         "\n[sweep]\nchunk_size = 4\n"
         "\n[[sweep.parameter]]\nname = \"controller.force_ref\"\nmin = 100\nmax = 600\npoints = "
         "40\n"
         "\n[[sweep.parameter]]\nname = \"initial.pressure\"\nmin = 3e5\nmax = 5e5\npoints = 50\n";
}

std::string thresholds_study(const std::string& extra = "") {
  return impact_toml() +
         "\n[thresholds]\nmasses = [5.0]\nspeeds = [5.0]\nrefine_tolerance = 5.0\n" + extra +
         "force_ref = { min = 0.0, max = 1200.0, points = 7 }\n";
}

std::string sensitivity_study() {
  return impact_toml() +
         "\n[sensitivity]\nrtol = 1e-8\n"
         "\n[sensitivity.global]\nmorris_trajectories = 2\nsobol_samples = 4\nbootstrap = 10\n"
         "\n[[sensitivity.global.parameter]]\nname = \"device.valve_area\"\nmin = 1e-6\nmax = "
         "6e-6\n"
         "\n[[sensitivity.global.parameter]]\nname = \"controller.force_ref\"\nmin = 300\nmax = "
         "900\n";
}

std::string problem_toml() {
  // One mass (the catalogue of issue 8; the [uncertainty] reader has its own bad-input test in
  // tests/optim/robust_design_test.cpp).
  DesignProblem p = default_design_problem();
  p.uncertainty.clear();
  std::string t = design_problem_toml(p);
  const size_t at = t.find("speeds = [");
  t.replace(at, t.find('\n', at) - at, "speeds = [3.0, 5.0]");
  return t;
}

// One synthetic recording (the proof's triangle at CTRL 300 N, 0.5 MPa; no effect), made once.
struct RecordingText {
  std::string csv, toml;
};
const RecordingText& recording_text() {
  static std::once_flag once;
  static RecordingText text;
  std::call_once(once, [] {
    SyntheticTest t;
    t.name = "tri";
    std::mt19937_64 rng(1);
    const Device nominal = default_config().device;
    ModelOptions options;
    options.friction_smoothing_speed = DiagnosisOptions().friction_smoothing_speed;
    const Recording rec =
        synthesize_recording(t, nominal, nominal, EffectValues{}, options, SyntheticNoise{}, rng);
    const fs::path dir =
        fs::temp_directory_path() / ("paa_robustness_recording_" + std::to_string(::getpid()));
    write_recording(rec, dir.string());
    text.csv = read_text(dir / "tri.csv");
    text.toml = read_text(dir / "tri.toml");
    fs::remove_all(dir);
  });
  return text;
}

// The recording's csv with column `column` changed row by row by f(value).
std::string map_column(const std::string& csv, const std::string& column,
                       const std::function<std::string(const std::string&)>& f) {
  std::string out;
  size_t index = std::string::npos;
  size_t start = 0;
  bool header = true;
  while (start < csv.size()) {
    const size_t eol = csv.find('\n', start);
    const std::string line = csv.substr(start, eol - start);
    start = eol + 1;
    std::vector<std::string> cells;
    size_t a = 0;
    for (size_t b; (b = line.find(',', a)) != std::string::npos; a = b + 1)
      cells.push_back(line.substr(a, b - a));
    cells.push_back(line.substr(a));
    if (header) {
      for (size_t i = 0; i < cells.size(); ++i)
        if (cells[i] == column) index = i;
      header = false;
    } else if (index < cells.size() && !cells[index].empty()) {
      cells[index] = f(cells[index]);
    }
    for (size_t i = 0; i < cells.size(); ++i) out += (i ? "," : "") + cells[i];
    out += "\n";
  }
  return out;
}

std::string scaled(const std::string& cell, double factor, double offset = 0.0) {
  return fmt::format("{:.10g}", std::stod(cell) * factor + offset);
}

std::string fmt_literal(double v) {
  if (std::isnan(v)) return "nan";
  if (std::isinf(v)) return v > 0 ? "inf" : "-inf";
  std::string s = fmt::format("{}", v);
  if (s.find_first_of(".en") == std::string::npos) s += ".0";
  return s;
}

// ---------------------------------------------------------------------------------------------
// Builders
// ---------------------------------------------------------------------------------------------

std::vector<Case> g_cases;

Case& add(const std::string& cls, const std::string& name, std::vector<std::string> args,
          std::vector<std::string> words, std::function<void(const Sandbox&)> setup = {}) {
  Case c;
  c.cls = cls;
  c.name = name;
  c.args = std::move(args);
  c.words = std::move(words);
  c.setup = std::move(setup);
  g_cases.push_back(std::move(c));
  return g_cases.back();
}

auto file(const std::string& name, const std::string& text) {
  return [name, text](const Sandbox& s) { s.write(name, text); };
}

// A case that must write its output folder `out` (exit 0 unless said otherwise).
Case& writes(Case& c, const std::string& out, std::vector<int> codes = {0}) {
  c.nothing_written = false;
  c.out_dir = out;
  c.exit_codes = std::move(codes);
  return c;
}

// ---- classes the readers already refused

void missing_files() {
  const char* cls = "missing file";
  add(cls, "simulate: config file absent", {"simulate", "nope.toml", "--out", "o"},
      {"nope.toml", "does not exist"});
  add(cls, "sweep: study file absent", {"sweep", "nope.toml", "--out", "o"},
      {"nope.toml", "does not exist"});
  add(cls, "thresholds: study file absent", {"thresholds", "nope.toml", "--out", "o"},
      {"nope.toml", "does not exist"});
  add(cls, "sensitivity: study file absent", {"sensitivity", "nope.toml", "--out", "o"},
      {"nope.toml", "does not exist"});
  add(cls, "optimize: problem file absent", {"optimize", "nope.toml", "--out", "o"},
      {"nope.toml", "does not exist"});
  add(cls, "diagnose: recording folder absent", {"diagnose", "nodir", "--out", "o"},
      {"nodir", "not a folder"});
  add(cls, "kinematic config names an absent csv", {"simulate", "k.toml", "--out", "o"},
      {"k.toml", "[test] drive = \"kinematic\"", "gone.csv", "does not exist"},
      file("k.toml", "[test]\ndrive = \"kinematic\"\nrecording = \"gone.csv\"\n"));
  add(cls, "recording csv without its toml", {"diagnose", "rec", "--out", "o"},
      {"rec/tri.csv", "orphan", "tri.toml is missing"},
      [](const Sandbox& s) { s.write("rec/tri.csv", recording_text().csv); });
}

void empty_files() {
  const char* cls = "empty file";
  Case& c = add(cls, "simulate: empty config (the defaults, with a warning)",
                {"simulate", "e.toml", "--out", "o", "--no-plots"},
                {"e.toml: no table at all", "built-in default"}, file("e.toml", ""));
  writes(c, "o");
  add(cls, "sweep: empty study", {"sweep", "e.toml", "--out", "o"},
      {"e.toml: [sweep]: missing table"}, file("e.toml", ""));
  add(cls, "thresholds: empty study", {"thresholds", "e.toml", "--out", "o"},
      {"e.toml: [thresholds]: missing table"}, file("e.toml", ""));
  add(cls, "optimize: empty problem", {"optimize", "e.toml", "--out", "o"},
      {"e.toml: [problem]: missing table"}, file("e.toml", ""));
  add(cls, "recording: empty csv", {"diagnose", "rec", "--out", "o"}, {"rec/tri.csv:1: empty file"},
      [](const Sandbox& s) {
        s.write("rec/tri.csv", "");
        s.write("rec/tri.toml", recording_text().toml);
      });
  add(cls, "recording: empty toml", {"diagnose", "rec", "--out", "o"},
      {"rec/tri.toml: [device]: missing table"}, [](const Sandbox& s) {
        s.write("rec/tri.csv", recording_text().csv);
        s.write("rec/tri.toml", "");
      });
}

void binary_files() {
  const char* cls = "binary file";
  std::string bytes;
  std::mt19937 rng(7);
  for (int i = 0; i < 512; ++i) bytes += static_cast<char>(rng() & 0xff);
  const std::string nul = std::string("[device]\nbore = 0.0\0\0\0\x01\x02", 20);
  add(cls, "simulate: random bytes", {"simulate", "b.toml", "--out", "o"},
      {"b.toml:", "TOML syntax error"}, file("b.toml", bytes));
  add(cls, "simulate: NUL bytes in a value", {"simulate", "b.toml", "--out", "o"},
      {"b.toml:2:", "TOML syntax error"}, file("b.toml", nul));
  add(cls, "sweep: random bytes", {"sweep", "b.toml", "--out", "o"},
      {"b.toml:", "TOML syntax error"}, file("b.toml", bytes));
  add(cls, "optimize: random bytes", {"optimize", "b.toml", "--out", "o"},
      {"b.toml:", "TOML syntax error"}, file("b.toml", bytes));
  add(cls, "recording: random bytes as csv", {"diagnose", "rec", "--out", "o"}, {"rec/tri.csv:"},
      [bytes](const Sandbox& s) {
        s.write("rec/tri.csv", bytes);
        s.write("rec/tri.toml", recording_text().toml);
      });
}

void truncated_files() {
  const char* cls = "truncated file";
  const std::string t = impact_toml();
  add(cls, "config cut inside a table header", {"simulate", "t.toml", "--out", "o"},
      {"t.toml:", "TOML syntax error"}, file("t.toml", t.substr(0, t.find("[gas]") + 3)));
  add(cls, "config cut inside a string", {"simulate", "t.toml", "--out", "o"},
      {"t.toml:", "TOML syntax error"},
      file("t.toml", t.substr(0, t.find("note = \"") + 8) + "ab"));
  add(cls, "config cut inside [device]", {"simulate", "t.toml", "--out", "o"},
      {"t.toml: [device] stroke: missing (required key)"},
      file("t.toml", t.substr(0, t.find("stroke = "))));
  const std::string study = sweep_study();
  add(cls, "study cut inside an array", {"sweep", "s.toml", "--out", "o"},
      {"s.toml:", "TOML syntax error"},
      file("s.toml", study.substr(0, study.find("values = [3.0") + 12)));
  const std::string csv = recording_text().csv;
  add(cls, "recording csv cut inside a row", {"diagnose", "rec", "--out", "o"},
      {"rec/tri.csv:", "cells, the header has"}, [csv](const Sandbox& s) {
        s.write("rec/tri.csv", csv.substr(0, csv.size() / 2));
        s.write("rec/tri.toml", recording_text().toml);
      });
}

void wrong_types() {
  const char* cls = "wrong type";
  const std::string t = impact_toml();
  add(cls, "bore as a string", {"simulate", "w.toml", "--out", "o"},
      {fmt::format("w.toml:{}:", line_of(t, "device", "bore")), "[device] bore",
       "must be a number, got a string"},
      file("w.toml", set_key(t, "device", "bore", "\"0.032\"")));
  add(cls, "mass as a boolean", {"simulate", "w.toml", "--out", "o"},
      {"[test] mass", "must be a number, got a boolean"},
      file("w.toml", set_key(t, "test", "mass", "true")));
  add(cls, "bore as an array in a study file (its own line)", {"sweep", "w.toml", "--out", "o"},
      {fmt::format("w.toml:{}:", line_of(sweep_study(), "device", "bore")), "[device] bore",
       "must be a number, got an array"},
      file("w.toml", set_key(sweep_study(), "device", "bore", "[0.03, 0.04]")));
  add(cls, "friction as an array in a problem file (its own line)",
      {"optimize", "w.toml", "--out", "o"},
      {fmt::format("w.toml:{}:", line_of(problem_toml(), "device", "friction")),
       "[device] friction", "must be a number, got an array"},
      file("w.toml", set_key(problem_toml(), "device", "friction", "[15.0]")));
  add(cls, "device as a key, not a table", {"simulate", "w.toml", "--out", "o"},
      {"w.toml: device: must be a table, got an integer"}, file("w.toml", "device = 3\n"));
  add(cls, "chunk_size as a string", {"sweep", "w.toml", "--out", "o"},
      {"[sweep] chunk_size: must be an integer"},
      file("w.toml", sweep_study("chunk_size = \"4\"\n")
                         .replace(sweep_study().find("chunk_size = 2\n"), 15, "")));
  add(cls, "masses as a number", {"thresholds", "w.toml", "--out", "o"},
      {"[thresholds] masses: must be an array of numbers"}, file("w.toml", [] {
        std::string s = thresholds_study();
        s.replace(s.find("masses = [5.0]"), 14, "masses = 5.0");
        return s;
      }()));
  add(cls, "problem mass as a string", {"optimize", "w.toml", "--out", "o"},
      {"[problem] mass: must be a number, got a string"}, file("w.toml", [] {
        std::string s = problem_toml();
        s.replace(s.find("mass = 3.0"), 10, "mass = \"3\"");
        return s;
      }()));
}

void duplicate_keys() {
  const char* cls = "duplicate key";
  const std::string t = impact_toml();
  const std::string dup =
      t.substr(0, t.find("stroke = ")) + "bore = 0.04\n" + t.substr(t.find("stroke = "));
  add(cls, "config: bore twice", {"simulate", "d.toml", "--out", "o"},
      {fmt::format("d.toml:{}:", line_of(t, "device", "stroke")), "TOML syntax error"},
      file("d.toml", dup));
  add(cls, "config: [device] twice", {"simulate", "d.toml", "--out", "o"},
      {"d.toml:", "TOML syntax error"}, file("d.toml", t + "\n[device]\nbore = 0.04\n"));
  add(cls, "study: [sweep] chunk_size twice", {"sweep", "d.toml", "--out", "o"},
      {"d.toml:", "TOML syntax error"}, file("d.toml", sweep_study("chunk_size = 3\n")));
  add(cls, "recording: column t twice", {"diagnose", "rec", "--out", "o"},
      {"rec/tri.csv:1: column 't' appears twice"}, [](const Sandbox& s) {
        s.write("rec/tri.csv", "t,z,t\n0,0,0\n0.001,0,0.001\n");
        s.write("rec/tri.toml", recording_text().toml);
      });
}

void unknown_keys() {
  const char* cls = "unknown key or table";
  const std::string t = impact_toml();
  add(cls, "config: [devise]", {"simulate", "u.toml", "--out", "o"},
      {"u.toml: [devise]: unknown table", "allowed: device, gas"},
      file("u.toml", t + "\n[devise]\nbore = 1.0\n"));
  add(cls, "config: bore_diameter", {"simulate", "u.toml", "--out", "o"},
      {"u.toml:", "[device] bore_diameter: unknown key"},
      file("u.toml", set_key(t, "device", "bore_diameter", "0.032")));
  add(cls, "study: [sweep] chunk_sise", {"sweep", "u.toml", "--out", "o"},
      {"u.toml:", "[sweep] chunk_sise: unknown key"},
      file("u.toml", sweep_study("chunk_sise = 3\n")));
  add(cls, "study: [thresholds] table in a sweep study", {"sweep", "u.toml", "--out", "o"},
      {"u.toml: [thresholds]: unknown table", "sweep"},
      file("u.toml", sweep_study() + "\n[thresholds]\nmasses = [1.0]\n"));
  add(cls, "problem: [problme] (every table of a problem listed)",
      {"optimize", "u.toml", "--out", "o"}, {"u.toml: [problme]: unknown table", "problem, design"},
      file("u.toml", problem_toml() + "\n[problme]\nmass = 1.0\n"));
  add(cls, "study: unknown parameter name", {"sweep", "u.toml", "--out", "o"},
      {"[sweep.parameter #1] name", "unknown parameter \"device.colour\""}, file("u.toml", [] {
        std::string s = sweep_study();
        s.replace(s.find("\"test.speed\""), 12, "\"device.colour\"");
        return s;
      }()));
}

void non_utf8() {
  const char* cls = "non-UTF-8";
  const std::string t = impact_toml();
  add(cls, "a byte 0xff after a value", {"simulate", "n.toml", "--out", "o"},
      {fmt::format("n.toml:{}:", line_of(t, "device", "bore")), "non-ASCII"},
      file("n.toml", set_key(t, "device", "bore", "0.032\xff")));
  add(cls, "0xff in a key of a study", {"sweep", "n.toml", "--out", "o"}, {"n.toml:", "non-ASCII"},
      file("n.toml", sweep_study("chunk\xff = 3\n")));
  Case& name =
      add(cls, "a config file name that is not UTF-8 (summary.json still written)",
          {"simulate", "cfg\xff.toml", "--out", "o", "--no-plots"}, {}, file("cfg\xff.toml", t));
  writes(name, "o");
  name.check = [](const Sandbox& s, const RunResult&) -> std::string {
    const std::string j = read_text(s.root / "o" / "summary.json");
    return j.find("cfg\xef\xbf\xbd.toml") != std::string::npos
               ? ""
               : "summary.json lacks the name with U+FFFD";
  };
}

void crlf_bom() {
  const char* cls = "CRLF and BOM";
  std::string crlf;
  for (char ch : impact_toml()) crlf += ch == '\n' ? std::string("\r\n") : std::string(1, ch);
  writes(add(cls, "config with CRLF line ends", {"simulate", "c.toml", "--out", "o", "--no-plots"},
             {}, file("c.toml", crlf)),
         "o");
  writes(add(cls, "config with a UTF-8 BOM", {"simulate", "c.toml", "--out", "o", "--no-plots"}, {},
             file("c.toml", "\xEF\xBB\xBF" + impact_toml())),
         "o");
  Case& k = add(cls, "kinematic csv with BOM and CRLF",
                {"simulate", "k.toml", "--out", "o", "--no-plots"}, {}, [](const Sandbox& s) {
                  s.write("k.toml", "[test]\ndrive = \"kinematic\"\nrecording = \"k.csv\"\n");
                  s.write("k.csv", "\xEF\xBB\xBFt,z\r\n0,0\r\n0.1,0.01\r\n0.2,0.02\r\n");
                });
  writes(k, "o");
}

void recording_rows() {
  const char* cls = "times, NaN cells, one row";
  auto with_csv = [](const std::string& csv) {
    return [csv](const Sandbox& s) {
      s.write("rec/tri.csv", csv);
      s.write("rec/tri.toml", recording_text().toml);
    };
  };
  add(cls, "time going backwards", {"diagnose", "rec", "--out", "o"},
      {"rec/tri.csv:4: column 't': time must be strictly increasing"},
      with_csv("t,z,F\n0,0,1\n0.002,0,1\n0.001,0,1\n"));
  add(cls, "a duplicate time", {"diagnose", "rec", "--out", "o"},
      {"rec/tri.csv:4: column 't'", "strictly increasing"},
      with_csv("t,z,F\n0,0,1\n0.001,0,1\n0.001,0,1\n"));
  add(cls, "a NaN cell", {"diagnose", "rec", "--out", "o"},
      {"rec/tri.csv:3: column 'F': 'nan' is not a finite number"},
      with_csv("t,z,F\n0,0,1\n0.001,0,nan\n"));
  add(cls, "a decimal comma (a cell too many)", {"diagnose", "rec", "--out", "o"},
      {"rec/tri.csv:2: 4 cells, the header has 3"}, with_csv("t,z,F\n0,0,1,5\n"));
  add(cls, "one data row", {"diagnose", "rec", "--out", "o"},
      {"rec/tri.csv: 1 data row(s): at least 2 are needed"}, with_csv("t,z,F\n0,0,1\n"));
  add(cls, "a config value nan", {"simulate", "n.toml", "--out", "o"},
      {"[device] friction = nan: must be finite"},
      file("n.toml", set_key(impact_toml(), "device", "friction", "nan")));
}

void huge_inputs() {
  const char* cls = "huge input";
  auto sparse = [](const std::string& name, const std::string& head, std::uintmax_t size) {
    return [=](const Sandbox& s) {
      s.write(name, head);
      fs::resize_file(s.root / name, size);  // sparse: no disk used
    };
  };
  add(cls, "a 2 GiB config file", {"simulate", "h.toml", "--out", "o"},
      {"h.toml", "larger than 1073741824 bytes"}, sparse("h.toml", "[device]\n", 2ull << 30));
  add(cls, "a 2 GiB recording csv", {"diagnose", "rec", "--out", "o"},
      {"rec/tri.csv", "larger than 1073741824 bytes"}, [](const Sandbox& s) {
        s.write("rec/tri.toml", recording_text().toml);
        s.write("rec/tri.csv", "t,z\n");
        fs::resize_file(s.root / "rec/tri.csv", 2ull << 30);
      });
  add(cls, "a 64 MiB study file", {"sweep", "h.toml", "--out", "o"},
      {"h.toml: the study file is 67108864 bytes"}, sparse("h.toml", sweep_study(), 64u << 20));
  add(cls, "a sweep grid of 1e10 points", {"sweep", "h.toml", "--out", "o"},
      {"[sweep] parameter", "the design has 1e+10 points"}, file("h.toml", [] {
        std::string s = sweep_study();
        s.replace(s.find("values = [3.0, 5.0]"), 19, "min = 1.0\nmax = 5.0\npoints = 100000");
        s.replace(s.find("points = 3"), 10, "points = 100000");
        return s;
      }()));
  add(cls, "a sweep estimated at hours (needs --force)", {"sweep", "h.toml", "--out", "o"},
      {"paa sweep: 1e+06 simulations", "rerun with --force"}, file("h.toml", [] {
        // 200-cycle sines: a second or so each, a million of them.
        std::string s = set_key(drive_toml(DriveKind::kSine), "test", "cycles", "200") +
                        "\n[sweep]\n[[sweep.parameter]]\nname = \"controller.force_ref\"\nmin = "
                        "100\nmax = 600\npoints = 1000\n[[sweep.parameter]]\nname = "
                        "\"initial.pressure\"\nmin = 3e5\nmax = 5e5\npoints = 1000\n";
        return s;
      }()));
  add(cls, "tradeoffs over 2 x 10000 limits (needs --force)",
      {"tradeoffs", "--deceleration-limits", "10:25:10000", "--stroke-limits", "60:90:10000",
       "--out", "o"},
      {"paa tradeoffs:", "simulations, about", "rerun with --force"});
  add(cls, "sobol_samples = 1e8", {"sensitivity", "h.toml", "--out", "o"},
      {"[sensitivity.global] sobol_samples", "at most 1e8"}, file("h.toml", [] {
        std::string s = sensitivity_study();
        s.replace(s.find("sobol_samples = 4"), 17, "sobol_samples = 100000000");
        return s;
      }()));
  add(cls, "simulate --points 1e9", {"simulate", "--points", "1000000000", "--out", "o"},
      {"--points", "must be an integer in [0, 100000000]"});
  add(cls, "simulate --points 5e6 without --force",
      {"simulate", "--points", "5000000", "--out", "o"}, {"--points 5000000", "without --force"});
  add(cls, "thresholds over 1e5 force_ref points x 1e6 cells",
      {"thresholds", "h.toml", "--out", "o"}, {"paa thresholds:", "rerun with --force"},
      file("h.toml", [] {
        std::string masses, speeds;
        for (int i = 0; i < 1000; ++i) {
          masses += fmt::format("{}{}", i ? ", " : "", 1.0 + 0.009 * i);
          speeds += fmt::format("{}{}", i ? ", " : "", 1.0 + 0.004 * i);
        }
        std::string s = thresholds_study();
        s.replace(s.find("masses = [5.0]"), 14, "masses = [" + masses + "]");
        s.replace(s.find("speeds = [5.0]"), 14, "speeds = [" + speeds + "]");
        s.replace(s.find("points = 7"), 10, "points = 100000");
        return s;
      }()));
}

// ---- the issue's classes

void unit_mistakes() {
  const char* cls = "unit mistakes";
  const std::string t = impact_toml();
  struct Mistake {
    const char* table;
    const char* key;
    const char* literal;
    const char* words;
  };
  const Mistake refused[] = {
      {"initial", "pressure", "5.0", "was it given in bar (5 bar = 500000 Pa)"},
      {"initial", "pressure", "500.0", "kPa (500 kPa = 500000 Pa)"},
      {"initial", "temperature", "20.0", "degrees Celsius (20 degrees Celsius = 293.15 K)"},
      {"ambient", "temperature", "19.0", "degrees Celsius"},
      {"ambient", "pressure", "1.0", "bar (1 bar = 100000 Pa)"},
      {"device", "bore", "32.0", "mm (32 mm = 0.032 m)"},
      {"device", "stroke", "100.0", "mm (100 mm = 0.1 m)"},
      {"device", "valve_area", "3.0", "mm^2 (3 mm^2 = 3e-06 m^2)"},
      {"device", "volume_C0", "94.02", "cm^3 (94.02 cm^3 = 9.402e-05 m^3)"},
      {"gas", "R", "0.2968", "kJ/(kg K)"},
  };
  for (const Mistake& m : refused) {
    const std::string text = set_key(t, m.table, m.key, m.literal);
    add(cls, fmt::format("[{}] {} = {}", m.table, m.key, m.literal),
        {"simulate", "u.toml", "--out", "o"},
        {fmt::format("u.toml:{}:", line_of(text, m.table, m.key)),
         fmt::format("[{}] {} = ", m.table, m.key), m.words},
        file("u.toml", text));
  }
  const Mistake warned[] = {
      {"controller", "delay", "3.0", "was it given in ms (3 ms = 0.003 s)"},
      {"test", "speed", "250.0", "mm/s (250 mm/s = 0.25 m/s)"},
      {"initial", "pressure", "20000.0", "below the ambient pressure"},
  };
  for (const Mistake& m : warned) {
    const std::string text = set_key(t, m.table, m.key, m.literal);
    Case& c =
        add(cls, fmt::format("[{}] {} = {} (possible: a warning)", m.table, m.key, m.literal),
            {"simulate", "u.toml", "--out", "o", "--no-plots"},
            {"warning", fmt::format("[{}] {} = ", m.table, m.key), m.words}, file("u.toml", text));
    writes(c, "o", {0, 2, 3});
    c.check = [](const Sandbox& s, const RunResult&) -> std::string {
      return read_text(s.root / "o/summary.json").find("\"warnings\": [\n") != std::string::npos
                 ? ""
                 : "summary.json has no warnings list";
    };
  }
  // Recordings: the csv in another unit, the toml in another unit.
  auto recording = [](const std::string& csv, const std::string& toml) {
    return [csv, toml](const Sandbox& s) {
      s.write("rec/tri.csv", csv);
      s.write("rec/tri.toml", toml);
    };
  };
  const RecordingText& r = recording_text();
  add(cls, "recording: pressures in bar", {"diagnose", "rec", "--out", "o"},
      {"rec/tri.csv: column 'p_C'", "was it given in bar"},
      recording(map_column(map_column(r.csv, "p_C", [](auto& v) { return scaled(v, 1e-5); }), "p_D",
                           [](auto& v) { return scaled(v, 1e-5); }),
                r.toml));
  add(cls, "recording: temperatures in degrees Celsius", {"diagnose", "rec", "--out", "o"},
      {"rec/tri.csv:", "column 'T_", "degrees Celsius"},
      recording(map_column(map_column(r.csv, "T_C", [](auto& v) { return scaled(v, 1, -273.15); }),
                           "T_D", [](auto& v) { return scaled(v, 1, -273.15); }),
                r.toml));
  add(cls, "recording: time in ms", {"diagnose", "rec", "--out", "o"},
      {"rec/tri.csv: column 't'", "was t given in ms"},
      recording(map_column(r.csv, "t", [](auto& v) { return scaled(v, 1e3); }), r.toml));
  add(cls, "recording: z in mm", {"diagnose", "rec", "--out", "o"},
      {"rec/tri.csv: column 'z'", "was z given in mm?"},
      recording(map_column(r.csv, "z", [](auto& v) { return scaled(v, 1e3); }), r.toml));
  add(cls, "recording: toml pressure in bar", {"diagnose", "rec", "--out", "o"},
      {"rec/tri.toml:", "[initial] pressure = 5", "bar (5 bar = 500000 Pa)"},
      recording(r.csv, set_key(r.toml, "initial", "pressure", "5.0")));
}

void contradicting_recordings() {
  const char* cls = "recording contradicts its toml";
  const RecordingText& r = recording_text();
  auto recording = [](const std::string& csv, const std::string& toml) {
    return [csv, toml](const Sandbox& s) {
      s.write("rec/tri.csv", csv);
      s.write("rec/tri.toml", toml);
    };
  };
  add(cls, "toml 0.3 MPa, csv starting at 0.5 MPa", {"diagnose", "rec", "--out", "o"},
      {"rec/tri.toml: [initial] pressure (chamber C) = 300000 Pa", "column 'p_C'", "starts at"},
      recording(r.csv, set_key(r.toml, "initial", "pressure", "300000.0")));
  add(cls, "toml 320 K, csv starting at 292 K", {"diagnose", "rec", "--out", "o"},
      {"[initial] temperature (chamber C) = 320 K", "column 'T_C'"},
      recording(r.csv, set_key(r.toml, "initial", "temperature", "320.0")));
  add(cls, "stroke 0.01 m, z up to 0.08 m", {"diagnose", "rec", "--out", "o"},
      {"rec/tri.csv: column 'z'", "leave the stroke [0, 0.01] m"},
      recording(r.csv, set_key(set_key(r.toml, "device", "stroke", "0.01"), "device", "volume_C0",
                               "9.402e-05")));
  add(cls, "a valve column with valve_area = 0", {"diagnose", "rec", "--out", "o"},
      {"rec/tri.csv: column 'valve'", "valve_area = 0"},
      recording(r.csv, set_key(r.toml, "device", "valve_area", "0.0")));
  add(cls, "a semicolon-separated csv", {"diagnose", "rec", "--out", "o"},
      {"rec/tri.csv:1: the columns are separated by semicolons"},
      recording("t;z;F\n0;0;1\n0,001;0;1\n", r.toml));
  Case& unknown = add(cls, "an unknown column (a warning, named)",
                      {"simulate", "k.toml", "--out", "o", "--no-plots"},
                      {"warning", "k.csv: column 'speed' is not a RECORDINGS.md channel"},
                      [](const Sandbox& s) {
                        s.write("k.toml", "[test]\ndrive = \"kinematic\"\nrecording = \"k.csv\"\n");
                        s.write("k.csv", "t,z,speed\n0,0,0\n0.1,0.01,0.1\n0.2,0.02,0.1\n");
                      });
  writes(unknown, "o");
  add(cls, "--significance nan", {"diagnose", "rec", "--significance", "nan", "--out", "o"},
      {"--significance", "must be a finite number >= 0"}, recording(r.csv, r.toml));
  add(cls, "--significance -1", {"diagnose", "rec", "--significance", "-1", "--out", "o"},
      {"--significance", "must be a finite number >= 0"}, recording(r.csv, r.toml));
  // The baseline itself fails (a work budget no run of the recording can keep): the error names
  // the recording and the reason, and nothing is written.
  add(cls, "a baseline simulation that fails",
      {"diagnose", "rec", "--max-steps", "5", "--out", "o"},
      {"baseline simulation of recording tri.csv", "work budget exceeded"},
      recording(r.csv, r.toml));
}

void bad_flags() {
  const char* cls = "command-line flags";
  const std::pair<std::vector<std::string>, std::vector<std::string>> flags[] = {
      {{"simulate", "--rtol", "nan"}, {"--rtol: nan", "[1e-14, 1e-2]"}},
      {{"simulate", "--rtol", "1e-300"}, {"--rtol: 1e-300", "[1e-14, 1e-2]"}},
      {{"simulate", "--rtol", "0.5"}, {"--rtol: 0.5"}},
      {{"paper", "--rtol", "1e-300"}, {"--rtol: 1e-300"}},
      {{"simulate", "--max-steps", "0"}, {"--max-steps: 0", "[1, 1000000000]"}},
      {{"simulate", "--max-steps", "-5"}, {"--max-steps: -5"}},
      {{"simulate", "--points", "-1"}, {"--points: -1"}},
      {{"simulate", "--model", "polytropic", "--polytropic-exponent", "nan"},
       {"--polytropic-exponent nan"}},
      {{"sweep", "s.toml", "--threads", "0"}, {"--threads: 0", "[1, 1024]"}},
      {{"sweep", "s.toml", "--threads", "-2"}, {"--threads: -2"}},
      {{"thresholds", "s.toml", "--threads", "0"}, {"--threads: 0"}},
      {{"optimize", "--seed", "-1"}, {"--seed: -1", "without a sign"}},
      {{"optimize", "--threads", "0"}, {"--threads: 0"}},
      {{"optimize", "--evaluations", "0"}, {"--evaluations"}},
      {{"diagnosis-proof", "--seed", "-1"}, {"--seed: -1"}},
      {{"diagnosis-proof", "--effects", "telepathy"}, {"--effects: unknown set 'telepathy'"}},
      {{"diagnose", "rec", "--candidates", "telepathy"}, {"--candidates: unknown effect id"}},
  };
  for (const auto& [args, words] : flags) {
    std::string name;
    for (const std::string& a : args) name += (name.empty() ? "" : " ") + a;
    std::vector<std::string> with_out = args;
    with_out.insert(with_out.end(), {"--out", "o"});
    add(cls, name, with_out, words, [](const Sandbox& s) {
      s.write("s.toml", sweep_study());
      s.write("rec/tri.csv", recording_text().csv);
      s.write("rec/tri.toml", recording_text().toml);
    });
  }
}

void long_jobs() {
  const char* cls = "runs that would not end";
  const std::string t = impact_toml();
  // The issue's hanging inputs: each is refused, by name, before any work.
  const std::tuple<const char*, const char*, const char*> hangs[] = {
      {"test", "speed", "5e-324"},
      {"device", "stroke", "5e-324"},
      {"initial", "temperature", "1e308"},
      {"ambient", "temperature", "1e308"},
      {"gas", "R", "1e308"},
      {"device", "bore", "1e308"},
      {"device", "volume_C0", "1e308"},
      {"initial", "pressure", "1e-308"},
  };
  for (const auto& [table, key, literal] : hangs) {
    const std::string text = set_key(t, table, key, literal);
    add(cls, fmt::format("simulate [{}] {} = {}", table, key, literal),
        {"simulate", "h.toml", "--out", "o"},
        {fmt::format("h.toml:{}:", line_of(text, table, key)),
         fmt::format("[{}] {} = ", table, key), "must be"},
        file("h.toml", text));
  }
  add(cls, "thresholds refine_tolerance = 1e-14", {"thresholds", "h.toml", "--out", "o"},
      {"[thresholds] refine_tolerance", "must be in [1e-6"}, file("h.toml", [] {
        std::string s = thresholds_study();
        s.replace(s.find("refine_tolerance = 5.0"), 22, "refine_tolerance = 1e-14");
        return s;
      }()));
  add(cls, "optimize initial_pressure = [1e-300, 1e300]", {"optimize", "h.toml", "--out", "o"},
      {"[design] initial_pressure", "min = 1e-300", "must be >= 1000 Pa"}, file("h.toml", [] {
        std::string s = problem_toml();
        const size_t at = s.find("initial_pressure = [");
        s.replace(at, s.find('\n', at) - at, "initial_pressure = [1e-300, 1e300]");
        return s;
      }()));
  add(cls, "optimize speeds = [5e-324]", {"optimize", "h.toml", "--out", "o"},
      {"[problem] speeds[0] = 5e-324", "must be >= 0.001 m/s"}, file("h.toml", [] {
        std::string s = problem_toml();
        s.replace(s.find("speeds = [3.0, 5.0]"), 19, "speeds = [5e-324]");
        return s;
      }()));
  add(cls, "sweep over a huge value array", {"sweep", "h.toml", "--out", "o"},
      {"[sweep.parameter #1] values[1]", "must be <= 500 m/s"}, file("h.toml", [] {
        std::string s = sweep_study();
        s.replace(s.find("values = [3.0, 5.0]"), 19, "values = [3.0, 1e300]");
        return s;
      }()));
}

// ---- odd names: every plotting command, names a shell would act on, nothing outside `out`.

std::string no_injection(const Sandbox& s, const RunResult&) {
  for (const char* f : {"INJECTED", "X", "Y", "PWNED", "Q", "R", "PIPE"}) {
    for (const auto& e : fs::recursive_directory_iterator(s.root)) {
      if (e.path().filename() == f) return std::string("a command ran: ") + e.path().string();
    }
  }
  return "";
}

std::string has_png(const Sandbox& s, const std::string& out) {
  for (const auto& e : fs::recursive_directory_iterator(s.root / out)) {
    if (e.path().extension() == ".png") return "";
  }
  return "no plot was made in " + out;
}

// "" when the TOML file `relative` (written by a run under a hostile name) reads back as a
// config: a name with a newline in one of its comments must not break the file.
std::string loads_as_config(const Sandbox& s, const std::string& relative) {
  try {
    load_config((s.root / relative).string());
  } catch (const std::exception& e) {
    return relative + " does not load: " + e.what();
  }
  return "";
}

// Issue 8 section 2: a command that can run long shows its progress with the time left (the
// runs here are small, but they print the same lines): `word` must be on stderr.
void with_progress(Case& c, const std::string& word) {
  auto inner = c.check;
  c.check = [inner, word](const Sandbox& s, const RunResult& r) {
    std::string e = inner(s, r);
    if (e.empty() && r.err.find(word) == std::string::npos)
      e = "no progress line with '" + word + "' on stderr";
    return e;
  };
}

void odd_names() {
  const char* cls = "odd names";
  auto odd = [&](const std::string& name, std::vector<std::string> args,
                 std::function<void(const Sandbox&)> setup) -> Case& {
    args.insert(args.end(), {"--out", kHostile});
    Case& c = add(cls, name, args, {}, std::move(setup));
    writes(c, kHostile, {0, 3});  // optimize: 3 when no design is feasible
    c.check = [](const Sandbox& s, const RunResult& r) {
      std::string e = no_injection(s, r);
      return e.empty() ? has_png(s, kHostile) : e;
    };
    return c;
  };
  odd("simulate: config and folder named like shell commands", {"simulate", kHostileStem + ".toml"},
      file(kHostileStem + ".toml", impact_toml()));
  with_progress(odd("paper", {"paper", "--no-cross-check", "--points", "100"}, {}), " left");
  with_progress(odd("optimize",
                    {"optimize", "--evaluations", "5", "--adaptive-evaluations", "2", "--no-bound",
                     "--no-compare-global", "--threads", "2"},
                    {}),
                " left");
  with_progress(odd("tradeoffs",
                    {"tradeoffs", "--deceleration-limits", "15:20:2", "--stroke-limits", "90:90:1",
                     "--evaluations", "5", "--adaptive-evaluations", "2", "--robust-rounds", "1",
                     "--threads", "2"},
                    {}),
                " left");
  with_progress(odd("sweep (with a heat map)", {"sweep", kHostileStem + ".toml", "--threads", "2"},
                    file(kHostileStem + ".toml",
                         sweep_study("heatmap = { figure = \"peak_force\", x = \"test.speed\", y = "
                                     "\"initial.pressure\" }\n"))),
                " left");
  with_progress(odd("thresholds", {"thresholds", kHostileStem + ".toml", "--threads", "2"},
                    file(kHostileStem + ".toml", thresholds_study())),
                "paa thresholds: 1/1");  // one cell: done at once, so no time left is stated
  with_progress(odd("sensitivity", {"sensitivity", kHostileStem + ".toml", "--threads", "2"},
                    file(kHostileStem + ".toml", sensitivity_study())),
                " left");
  Case& diagnose =
      odd("diagnose: recordings named like shell commands and pipes",
          {"diagnose", kHostileStem, "--candidates", "seal_leakage", "--no-validation"},
          [](const Sandbox& s) {
            for (const std::string& stem : {kHostileStem, kPipeStem}) {
              s.write(kHostileStem + "/" + stem + ".csv", recording_text().csv);
              s.write(kHostileStem + "/" + stem + ".toml", recording_text().toml);
            }
          });
  // calibrated.toml names the recordings in its comments: it must still load.
  diagnose.check = [](const Sandbox& s, const RunResult& r) {
    std::string e = no_injection(s, r);
    if (e.empty()) e = has_png(s, kHostile);
    return e.empty() ? loads_as_config(s, kHostile + "/calibrated.toml") : e;
  };
  with_progress(diagnose, "estimated about");  // and a line every 15 s (Heartbeat) on long runs
  odd("diagnosis-proof", {"diagnosis-proof", "--effects", "none"}, {});
  odd("replay: a model and a recording named like shell commands",
      {"replay", kHostileStem + ".toml", kHostileStem + "/" + kHostileStem + ".csv"},
      [](const Sandbox& s) {
        s.write(kHostileStem + ".toml", impact_toml());
        s.write(kHostileStem + "/" + kHostileStem + ".csv", recording_text().csv);
        s.write(kHostileStem + "/" + kHostileStem + ".toml", recording_text().toml);
      });
  odd("force-ref-scan: a problem named like shell commands",
      {"force-ref-scan", kHostileStem + ".toml"}, file(kHostileStem + ".toml", problem_toml()));
  // Not a plotting command, but it writes the names it was given into a comment of a TOML file.
  Case& problem = add(cls, "optimize --write-problem: a problem file named like shell commands",
                      {"optimize", kHostileStem + ".toml", "--write-problem",
                       kHostile + "/" + kHostileStem + ".toml"},
                      {}, [](const Sandbox& s) {
                        s.write(kHostileStem + ".toml", problem_toml());
                        fs::create_directories(s.root / kHostile);
                      });
  writes(problem, kHostile);
  problem.check = [](const Sandbox& s, const RunResult& r) -> std::string {
    std::string e = no_injection(s, r);
    if (!e.empty()) return e;
    const fs::path written = s.root / kHostile / (kHostileStem + ".toml");
    try {
      parse_design_problem(read_text(written), written.string(), s.root.string());
    } catch (const std::exception& x) {
      return "the written problem does not load: " + std::string(x.what());
    }
    return "";
  };
}

// ---- the suite's own files, killed and concurrent runs, full disk

// A complete sweep of `study` in folder `out` of a fresh sibling sandbox: the reference.
std::string reference_sweep(const Sandbox& s, const std::string& study) {
  const fs::path ref = s.root.parent_path() / (s.root.filename().string() + "-reference");
  fs::remove_all(ref);
  fs::create_directories(ref);
  write_text(ref / "s.toml", study);
  Sandbox r{ref, s.capture, s.paa};
  const RunResult run = r.run({"sweep", "s.toml", "--out", "o", "--threads", "1"});
  if (run.exit_code != 0) return "reference sweep failed: " + run.err;
  const std::string csv = read_text(ref / "o/sweep.csv");
  fs::remove_all(ref);
  return csv;
}

void suite_files() {
  const char* cls = "the suite's own files";
  struct Corruption {
    const char* name;
    std::function<std::string(const std::string&)> edit;
    const char* words;
  };
  const Corruption parts[] = {
      {"a part with a short row (a crash or full disk)",
       [](const std::string& t) { return t.substr(0, t.rfind(',', t.size() - 2)) + "\n"; },
       "cells, the header has"},
      {"a part cut in the middle of a line",
       [](const std::string& t) { return t.substr(0, t.size() - 5); }, "cut short"},
      {"a part with a bad number (stod would take 8)",
       [](const std::string& t) {
         std::string s = t;
         const size_t ok = s.find(",ok,");
         s.insert(ok + 4, "8x");
         return s;
       },
       "is not a finite number"},
      {"a part with a NaN figure",
       [](const std::string& t) {
         std::string s = t;
         const size_t ok = s.find(",ok,");
         const size_t comma = s.find(',', ok + 4);
         s.replace(ok + 4, comma - ok - 4, "nan");
         return s;
       },
       "is not a finite number"},
      {"a part of another study (other inputs)",
       [](const std::string& t) {
         std::string s = t;
         s.replace(s.find("\n0,3,"), 5, "\n0,4,");
         return s;
       },
       "this sweep's point has 3"},
  };
  for (const Corruption& p : parts) {
    Case& c = add(cls, std::string("sweep: ") + p.name, {}, {p.words});
    writes(c, "o");
    c.custom = [edit = p.edit, words = std::string(p.words)](const Sandbox& s,
                                                             std::string* failure) {
      s.write("s.toml", sweep_study());
      const std::string reference = reference_sweep(s, sweep_study());
      RunResult first = s.run({"sweep", "s.toml", "--out", "o", "--threads", "1"});
      const fs::path part = s.root / "o/parts/chunk_000000.csv";
      write_text(part, edit(read_text(part)));
      RunResult second = s.run({"sweep", "s.toml", "--out", "o", "--threads", "1"});
      if (first.exit_code != 0)
        *failure = "first run failed: " + first.err;
      else if (second.exit_code != 0)
        *failure = "rerun failed: " + second.err;
      else if (second.err.find("chunk_000000.csv") == std::string::npos)
        *failure = "the corrupt part was not reported: " + second.err;
      else if (read_text(s.root / "o/sweep.csv") != reference)
        *failure = "sweep.csv differs from a clean run's";
      return second;
    };
  }
  Case& drive = add(cls, "sweep: the drive csv edited after a run (refused, then --restart)", {},
                    {"holds the parts of another sweep", "--restart"});
  writes(drive, "o", {1});
  drive.custom = [](const Sandbox& s, std::string* failure) {
    const std::string study =
        "[test]\ndrive = \"kinematic\"\nrecording = \"k.csv\"\n"
        "[sweep]\n[[sweep.parameter]]\nname = \"controller.force_ref\"\n"
        "values = [100.0, 300.0]\n";
    s.write("s.toml", study);
    s.write("k.csv", "t,z\n0,0\n0.1,0.02\n0.2,0.04\n0.3,0.02\n0.4,0\n");
    const RunResult first = s.run({"sweep", "s.toml", "--out", "o"});
    const std::string before = read_text(s.root / "o/sweep.csv");
    s.write("k.csv", "t,z\n0,0\n0.1,0.03\n0.2,0.06\n0.3,0.03\n0.4,0\n");
    const RunResult refused = s.run({"sweep", "s.toml", "--out", "o"});
    const RunResult restarted = s.run({"sweep", "s.toml", "--out", "o", "--restart"});
    if (first.exit_code != 0)
      *failure = "first run failed: " + first.err;
    else if (refused.exit_code != 1)
      *failure = "the edited drive was not refused";
    else if (read_text(s.root / "o/sweep.csv") == before)
      *failure = "--restart kept old rows";
    else if (restarted.exit_code != 0)
      *failure = "--restart failed: " + restarted.err;
    RunResult r = refused;
    r.err += restarted.err;
    return r;
  };
  Case& hash = add(cls, "sweep: another study into the same folder (refused, then --restart)", {},
                   {"holds the parts of another sweep", "rerun with --restart"});
  writes(hash, "o", {1});
  hash.custom = [](const Sandbox& s, std::string* failure) {
    s.write("a.toml", sweep_study());
    s.write("b.toml", sweep_study("rtol = 1e-9\n"));
    const RunResult a = s.run({"sweep", "a.toml", "--out", "o"});
    const RunResult refused = s.run({"sweep", "b.toml", "--out", "o"});
    const RunResult b = s.run({"sweep", "b.toml", "--out", "o", "--restart"});
    const std::string reference = reference_sweep(s, sweep_study("rtol = 1e-9\n"));
    if (a.exit_code != 0 || b.exit_code != 0)
      *failure = "a run failed: " + a.err + b.err;
    else if (refused.exit_code != 1)
      *failure = "another study's parts were reused";
    else if (read_text(s.root / "o/sweep.csv") != reference)
      *failure = "after --restart, sweep.csv differs from a clean run of b";
    return refused;
  };
  // A --restart killed half-way: its parts carry the new study's key from the start, so the
  // first study is refused (not mixed with them) and keeps its sweep.csv, and the restarted
  // study resumes to a clean run's sweep.csv.
  Case& half = add(cls, "sweep: a --restart of another study killed half-way (all or nothing)", {},
                   {"holds the parts of another sweep"});
  writes(half, "o", {1});
  half.custom = [](const Sandbox& s, std::string* failure) {
    s.write("a.toml", sweep_study());
    s.write("b.toml", slow_sweep_study());
    const RunResult a = s.run({"sweep", "a.toml", "--out", "o", "--threads", "1"});
    const std::string a_csv = read_text(s.root / "o/sweep.csv");
    Child c = spawn_paa(s.paa, {"sweep", "b.toml", "--out", "o", "--threads", "1", "--restart"},
                        s.root, s.capture);
    const fs::path part = s.root / "o/parts/chunk_000003.csv";
    while (!fs::exists(part) && now_seconds() - c.start < 30) usleep(2000);
    const RunResult killed = kill9(c);
    const RunResult again = s.run({"sweep", "a.toml", "--out", "o", "--threads", "1"});
    const std::string after = read_text(s.root / "o/sweep.csv");
    const RunResult resumed = s.run({"sweep", "b.toml", "--out", "o", "--threads", "1"});
    const std::string reference = reference_sweep(s, slow_sweep_study());
    if (a.exit_code != 0)
      *failure = "the first study failed: " + a.err;
    else if (killed.signal != SIGKILL)
      *failure = "the restart ended before it was killed";
    else if (again.exit_code != 1)
      *failure = "the first study ran on the parts a killed restart of another left";
    else if (after != a_csv)
      *failure = "the killed restart changed the first study's sweep.csv";
    else if (resumed.exit_code != 0)
      *failure = "the restarted study did not resume: " + resumed.err;
    else if (read_text(s.root / "o/sweep.csv") != reference)
      *failure = "the resumed sweep.csv differs from a clean run's";
    return again;
  };
  add(cls, "simulate a design.toml cut short", {"simulate", "design.toml", "--out", "o"},
      {"design.toml: [device] volume_D0: missing"}, [](const Sandbox& s) {
        const std::string t = impact_toml();
        s.write("design.toml", t.substr(0, t.find("volume_D0")));
      });
}

void killed_runs() {
  const char* cls = "killed runs";
  Case& sweep = add(cls, "sweep killed with -9 mid-run, then resumed", {}, {"chunks reused"});
  writes(sweep, "o");
  sweep.custom = [](const Sandbox& s, std::string* failure) {
    s.write("s.toml", slow_sweep_study());
    Child c =
        spawn_paa(s.paa, {"sweep", "s.toml", "--out", "o", "--threads", "1"}, s.root, s.capture);
    const fs::path part = s.root / "o/parts/chunk_000003.csv";
    while (!fs::exists(part) && now_seconds() - c.start < 30) usleep(2000);
    const RunResult killed = kill9(c);
    if (killed.signal != SIGKILL) *failure = "the sweep ended before it was killed";
    if (fs::exists(s.root / "o/sweep.csv")) *failure = "a killed sweep left a sweep.csv";
    RunResult resumed = s.run({"sweep", "s.toml", "--out", "o", "--threads", "2"});
    const std::string reference = reference_sweep(s, slow_sweep_study());
    if (resumed.exit_code != 0)
      *failure = "the resumed sweep failed: " + resumed.err;
    else if (read_text(s.root / "o/sweep.csv") != reference)
      *failure = "the resumed sweep.csv differs from a clean run's";
    resumed.err += resumed.out;
    return resumed;
  };
  Case& paper = add(cls, "paper killed with -9 into a folder with a good run", {}, {});
  writes(paper, "o");
  paper.custom = [](const Sandbox& s, std::string* failure) {
    const RunResult good = s.run({"paper", "--out", "o", "--no-cross-check", "--points", "50"});
    const Snapshot before = snapshot(s.root / "o");
    Child c = spawn_paa(s.paa, {"paper", "--out", "o", "--points", "3000"}, s.root, s.capture);
    usleep(300000);
    const RunResult killed = kill9(c);
    if (good.exit_code != 0) *failure = "the good run failed: " + good.err;
    std::vector<std::string> diff = changed(before, snapshot(s.root / "o"));
    std::erase_if(diff, [](const std::string& p) { return p.rfind(".paa-", 0) == 0; });
    if (!diff.empty()) *failure = "the killed run changed " + diff.front();
    return killed;
  };
}

void concurrent_runs() {
  const char* cls = "concurrent runs";
  Case& two = add(cls, "two sweeps on one folder: the second is refused naming the first", {},
                  {"in use by another run", "pid ", "paa sweep s.toml --out o"});
  writes(two, "o", {1});
  two.custom = [](const Sandbox& s, std::string* failure) {
    s.write("s.toml", slow_sweep_study());
    Child first =
        spawn_paa(s.paa, {"sweep", "s.toml", "--out", "o", "--threads", "1"}, s.root, s.capture);
    const fs::path lock = s.root / "o/.paa-lock";
    while ((!fs::exists(lock) || read_text(lock).find("pid") == std::string::npos) &&
           now_seconds() - first.start < 30)
      usleep(1000);
    RunResult second = s.run({"sweep", "s.toml", "--out", "o", "--restart"});
    const RunResult done = finish(first, 60);
    if (second.exit_code != 1)
      *failure = "the second run was not refused";
    else if (second.err.find("pid " + std::to_string(first.pid)) == std::string::npos &&
             second.err.find("pid ") == std::string::npos)
      *failure = "the refusal does not name the first run";
    if (done.exit_code != 0) *failure = "the first run failed: " + done.err;
    return second;
  };
  Case& other = add(cls, "simulate and sweep on two folders at once: both run", {}, {});
  writes(other, "o");
  other.custom = [](const Sandbox& s, std::string* failure) {
    s.write("s.toml", slow_sweep_study());
    Child first =
        spawn_paa(s.paa, {"sweep", "s.toml", "--out", "o", "--threads", "1"}, s.root, s.capture);
    const RunResult second = s.run({"simulate", "--out", "o/sim", "--no-plots"});
    const RunResult done = finish(first, 60);
    if (second.exit_code != 0 || done.exit_code != 0)
      *failure = "a run failed: " + second.err + done.err;
    return second;
  };
}

void full_disk() {
  const char* cls = "full disk";
  // RLIMIT_FSIZE (runner.h): a write beyond the limit fails as on a full disk.
  struct Disk {
    const char* name;
    std::vector<std::string> args;
    long limit;
    const char* words;
  };
  const Disk runs[] = {
      {"simulate: timeseries.csv does not fit",
       {"simulate", "--out", "o"},
       100000,
       "o/timeseries.csv: cannot write: File too large"},
      {"simulate: a plot does not fit",
       {"simulate", "--out", "o", "--points", "50"},
       20000,
       ".png: cannot write"},
      {"paper: a test csv does not fit",
       {"paper", "--out", "o", "--no-cross-check"},
       100000,
       "cannot write: File too large"},
      {
          "sweep: a part does not fit",
          {"sweep", "s.toml", "--out", "o"},
          400,
          "o/parts/chunk_",
      },
      // The study commands and the diagnosis write through the same staging folder: a write
      // error there is an error exit naming the file too (issue 8: "anywhere").
      {
          "thresholds: a file does not fit",
          {"thresholds", "t.toml", "--out", "o"},
          300,
          "cannot write: File too large",
      },
      {
          "sensitivity: a plot does not fit",
          {"sensitivity", "g.toml", "--out", "o"},
          10000,  // above its progress lines on stderr (a file here, under the same limit)
          ".png: cannot write",
      },
      {
          "diagnose: a trace does not fit",
          {"diagnose", "rec", "--out", "o", "--candidates", "seal_leakage", "--no-validation"},
          2000,
          "cannot write: File too large",
      },
  };
  for (const Disk& d : runs) {
    Case& c = add(cls, std::string(d.name) + " (a good run in the folder stays)", {}, {d.words});
    writes(c, "o", {1});
    c.custom = [args = d.args, limit = d.limit](const Sandbox& s, std::string* failure) {
      s.write("s.toml", sweep_study());
      s.write("t.toml", thresholds_study());
      s.write("g.toml", sensitivity_study());
      s.write("rec/tri.csv", recording_text().csv);
      s.write("rec/tri.toml", recording_text().toml);
      std::vector<std::string> good = args;
      if (args[0] == "paper") good.insert(good.end(), {"--points", "50"});
      if (args[0] == "sweep") {
        // The good run is another study: its outputs must survive the failed one.
        s.write("good.toml", sweep_study("rtol = 1e-9\n"));
        good = {"sweep", "good.toml", "--out", "o"};
      }
      const RunResult first = s.run(good);
      if (first.exit_code != 0) *failure = "the good run failed: " + first.err;
      const Snapshot before = snapshot(s.root / "o");
      RunOptions o;
      o.file_size_limit = limit;
      std::vector<std::string> bad = args;
      if (args[0] == "sweep") bad.push_back("--restart");
      const RunResult full = s.run(bad, o);
      std::vector<std::string> diff = changed(before, snapshot(s.root / "o"));
      std::erase_if(diff, [](const std::string& p) {
        return p.rfind(".paa-", 0) == 0 || p.rfind("parts/", 0) == 0;
      });
      if (!diff.empty()) *failure = "the failed run changed " + diff.front();
      return full;
    };
  }
}

void output_folders() {
  const char* cls = "output folder problems";
  add(cls, "--out names a file (found before any work)", {"simulate", "--out", "f"},
      {"f: the output folder exists and is not a folder"}, file("f", "x"));
  add(cls, "--out below a file", {"sweep", "s.toml", "--out", "f/sub"},
      {"f/sub: cannot create the output folder"}, [](const Sandbox& s) {
        s.write("f", "x");
        s.write("s.toml", sweep_study());
      });
  add(cls, "sensitivity: a bad [sensitivity.global] key before the local stage",
      {"sensitivity", "s.toml", "--out", "o"}, {"[sensitivity.global] morris_levels: must be even"},
      file("s.toml", [] {
        std::string s = sensitivity_study();
        s.replace(s.find("morris_trajectories = 2"), 23, "morris_levels = 3");
        return s;
      }()));
  Case& failed =
      add(cls, "a failed simulation into a folder with a good run: one consistent run", {}, {});
  writes(failed, "o", {2});
  failed.custom = [](const Sandbox& s, std::string* failure) {
    const RunResult good = s.run({"simulate", "--out", "o"});
    RunResult bad = s.run({"simulate", "--out", "o", "--max-steps", "3"});
    const bool stale =
        fs::exists(s.root / "o/timeseries.csv") || fs::exists(s.root / "o/force.png");
    if (good.exit_code != 0)
      *failure = "the good run failed";
    else if (stale)
      *failure = "the old series and plots were left beside the failed summary";
    else if (read_text(s.root / "o/summary.json").find("\"status\"") == std::string::npos)
      *failure = "no summary of the failed run";
    return bad;
  };
  Case& smaller =
      add(cls, "a one-recording diagnosis into the folder of a two-recording one", {}, {});
  writes(smaller, "o");
  smaller.custom = [](const Sandbox& s, std::string* failure) {
    for (const char* stem : {"a", "b"}) {
      s.write(std::string("two/") + stem + ".csv", recording_text().csv);
      s.write(std::string("two/") + stem + ".toml", recording_text().toml);
    }
    s.write("one/b.csv", recording_text().csv);
    s.write("one/b.toml", recording_text().toml);
    const std::vector<std::string> flags = {"--candidates", "seal_leakage", "--no-validation"};
    std::vector<std::string> a = {"diagnose", "two", "--out", "o"},
                             b = {"diagnose", "one", "--out", "o"};
    a.insert(a.end(), flags.begin(), flags.end());
    b.insert(b.end(), flags.begin(), flags.end());
    const RunResult first = s.run(a);
    const bool had = fs::exists(s.root / "o/a.png");
    const RunResult second = s.run(b);
    if (first.exit_code != 0 || second.exit_code != 0)
      *failure = "a run failed: " + first.err;
    else if (!had)
      *failure = "the first diagnosis made no plot of a";
    else if (fs::exists(s.root / "o/a.png") || fs::exists(s.root / "o/traces/a_F.csv"))
      *failure = "the plots and traces of recording a were left";
    return second;
  };
}

// ---- 12 extreme values in every physical key (the registry), on paa simulate.

void extreme_values() {
  for (const ParameterSpec& p : parameter_registry()) {
    if (p.alias || !p.settable()) continue;
    // One class per table (so that the suite's tests share the cores).
    const std::string cls = "extreme values: [" + p.table() + "]";
    DriveKind kind = DriveKind::kImpact;
    if (!p.drives.empty()) kind = p.drives.front();
    Config base = default_config();
    base.drive.kind = kind;
    base.controller.force_ref = 300.0;
    if (p.effect_parameter >= 0) {
      // An [effects.<id>] key: its effect switched on at the sizes the proof conceals
      // (core/effects.h EffectParameterSpec::proof; to_toml writes the table of an effect that
      // is given), so that the extreme value acts beside its effect's other parameters.
      const ParameterSpan span =
          effect_parameters(find_effect(kEffectParameters[p.effect_parameter].effect));
      for (int i = span.first; i < span.first + span.count; ++i)
        base.effects.set(i, kEffectParameters[i].proof);
    }
    const std::string text = to_toml(base);
    const double d = p.get(base) == 0.0 ? 1.0 : p.get(base);
    const double values[] = {0.0,
                             -1.0,
                             5e-324,
                             1e-308,
                             1e-6 * d,
                             1e6 * d,
                             1e308,
                             -1e308,
                             std::numeric_limits<double>::quiet_NaN(),
                             std::numeric_limits<double>::infinity(),
                             -std::numeric_limits<double>::infinity(),
                             1e3 * d};
    for (double v : values) {
      const std::string edited = set_key(text, p.table(), p.name(), fmt_literal(v));
      const std::string rule = std::isfinite(v) ? physical_rule(p, v) : "must be finite";
      Case& c = add(cls, fmt::format("{} = {}", p.where(), fmt_literal(v)),
                    {"simulate", "x.toml", "--out", "o", "--no-plots"}, {}, file("x.toml", edited));
      if (rule.empty()) {
        // Physical: it runs to an end with a status (a failed run is exit code 2, an impact that
        // bottoms out or hits its time limit 3) or is refused by
        // a rule between keys (e.g. a stroke that empties chamber C), named at the file.
        writes(c, "o", {0, 1, 2, 3});
        c.words = {};
        c.check = [](const Sandbox&, const RunResult& r) -> std::string {
          if (r.exit_code == 1 && r.err.find("x.toml:") == std::string::npos &&
              r.err.find("x.toml: ") == std::string::npos)
            return "refused without naming the file: " + r.err;
          return "";
        };
      } else {
        c.words = {fmt::format("x.toml:{}:", line_of(edited, p.table(), p.name())),
                   p.where() + " = "};
      }
    }
  }
}

void build() {
  missing_files();
  empty_files();
  binary_files();
  truncated_files();
  wrong_types();
  duplicate_keys();
  unknown_keys();
  non_utf8();
  crlf_bom();
  recording_rows();
  huge_inputs();
  unit_mistakes();
  contradicting_recordings();
  bad_flags();
  long_jobs();
  odd_names();
  suite_files();
  killed_runs();
  concurrent_runs();
  full_disk();
  output_folders();
  extreme_values();
}

}  // namespace

const char* outcome_name(Outcome o) {
  switch (o) {
    case Outcome::kRefused:
      return "refused by name";
    case Outcome::kWarned:
      return "warned";
    case Outcome::kStatus:
      return "status";
    case Outcome::kOk:
      return "ran";
    case Outcome::kHang:
      return "hang";
    case Outcome::kCrash:
      return "crash";
  }
  return "?";
}

void Sandbox::write(const std::string& relative, const std::string& text) const {
  write_text(root / relative, text);
}

RunResult Sandbox::run(const std::vector<std::string>& args, const RunOptions& options) const {
  return run_paa(paa, args, root, capture, options);
}

const std::vector<Case>& catalogue() {
  static std::once_flag once;
  std::call_once(once, build);
  return g_cases;
}

std::vector<std::string> case_classes() {
  std::vector<std::string> out;
  for (const Case& c : catalogue())
    if (out.empty() || out.back() != c.cls) out.push_back(c.cls);
  return out;
}

CaseResult run_case(const Case& c, const std::string& paa, const fs::path& work) {
  static std::atomic<long> counter{0};
  const fs::path root =
      work / ("case-" + std::to_string(::getpid()) + "-" + std::to_string(counter.fetch_add(1)));
  fs::remove_all(root);
  fs::create_directories(root);
  const Sandbox sandbox{root, work / "capture", paa};
  CaseResult result;
  std::string failure;
  const double t0 = now_seconds();
  RunResult run;
  try {
    if (c.setup) c.setup(sandbox);
    const Snapshot before = snapshot(root);
    if (c.custom) {
      run = c.custom(sandbox, &failure);
    } else {
      run = sandbox.run(c.args, c.options);
      const std::vector<std::string> diff = changed(before, snapshot(root));
      for (const std::string& p : diff) {
        const bool inside =
            !c.out_dir.empty() && (p == c.out_dir + "/" || p.rfind(c.out_dir + "/", 0) == 0);
        if (c.nothing_written || !inside) {
          failure = "changed " + p + (c.nothing_written ? " (a refusal writes nothing)" : "");
          break;
        }
      }
    }
    const std::string text = run.text();
    if (failure.empty() && !run.timed_out && run.signal == 0 &&
        std::find(c.exit_codes.begin(), c.exit_codes.end(), run.exit_code) == c.exit_codes.end()) {
      failure = fmt::format("exit code {}", run.exit_code);
    }
    for (const std::string& w : c.words) {
      if (failure.empty() && text.find(w) == std::string::npos) {
        failure = "the message lacks \"" + w + "\"";
      }
    }
    if (failure.empty() && c.check) failure = c.check(sandbox, run);
  } catch (const std::exception& e) {
    failure = std::string("the case itself failed: ") + e.what();
  }
  result.seconds = now_seconds() - t0;
  if (run.timed_out) {
    result.outcome = Outcome::kHang;
    failure = fmt::format("killed after {:.0f} s", run.seconds);
  } else if (run.signal != 0 && run.signal != SIGKILL) {
    result.outcome = Outcome::kCrash;
    failure = fmt::format("ended by signal {}", run.signal);
  } else if (run.exit_code == 1) {
    result.outcome = Outcome::kRefused;
  } else if (run.exit_code >= 2) {
    result.outcome = Outcome::kStatus;
  } else if (run.err.find("warning") != std::string::npos) {
    result.outcome = Outcome::kWarned;
  } else {
    result.outcome = Outcome::kOk;
  }
  const size_t eol = run.err.find('\n');
  result.message = run.err.substr(0, eol);
  result.failure = failure;
  result.passed = failure.empty();
  std::error_code ec;
  fs::remove_all(root, ec);
  return result;
}

}  // namespace paa::robustness
