// jobs.h: the adapter between the Python module and the suite's jobs. Every call into the
// suite's C++ functions made by app/python/ is in jobs.cpp, behind these few functions, so that
// pointing the module at renamed or split jobs (issue 10: read_x / run_x(spec, context) /
// to_json) changes that one file only. The types here are plain C++ (no Python): the jobs run
// on a worker thread without the GIL (runner.h).
//
// Contract of every *_job function: bad input throws paa::InputError (the suite's message:
// file, key or line, rule) before any work; a numerical outcome (a failed simulation, an
// infeasible problem) is a status in the outcome, never an exception; progress goes to
// JobContext::progress and a cancel request (JobContext::cancelled) makes the job throw
// Cancelled (runner.h) at its next progress point. A job split into run_x + to_json (issue 10:
// optimize, simulate, sweep) is called as a function and its result converted, nothing written
// (the sweep keeps no resume parts: SweepNoStore, studies/sweep.h).
#pragma once

#include <map>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

namespace paa::python {

class JobContext;  // runner.h

// A TOML document given as a file path or as text.
struct TomlInput {
  std::string path;            // non-empty: read this file (messages name it)
  std::string text;            // otherwise this text ...
  std::string source;          // ... named so in messages ("<string>", "<dict>")
  std::string base_dir = ".";  // a relative file name inside the text resolves here
  bool given() const { return !path.empty() || !source.empty(); }
};

// A CSV file of the suite as cells (header and rows of text, in file order).
struct Table {
  std::vector<std::string> header;
  std::vector<std::vector<std::string>> rows;
};

// paa simulate (studies/simulate_job.h, app/simulate_command.h). Defaults as the command line's.
struct SimulateRequest {
  TomlInput config;  // not given: the built-in default config
  std::string integrator = "fast";
  double rtol = 1e-8;
  std::string model = "energy";
  std::optional<double> polytropic_exponent;
  bool inlet_temperature_max = false;
  long points = 2000;
  long max_steps = 0;
};
struct SimulateOutcome {
  nlohmann::json summary;  // summary.json
  Table series;            // timeseries.csv (no rows for a failed simulation)
  std::string text;        // the command's human summary
  int exit_code = 0;       // the command's (0, 2, 3)
};
SimulateOutcome simulate_job(const SimulateRequest& request, JobContext& context);

// paa sweep (studies/sweep.h).
struct SweepRequest {
  TomlInput study;
  bool force = false;  // start a sweep estimated above 30 min
};
struct SweepOutcome {
  Table table;           // sweep.csv
  nlohmann::json run;    // points, computed, chunks, seconds
  nlohmann::json study;  // source, design, parameters, limits
  std::vector<std::string> warnings;
};
SweepOutcome sweep_job(const SweepRequest& request, JobContext& context);

// paa optimize (studies/optimize.h). Defaults as the command line's.
struct OptimizeRequest {
  TomlInput problem;  // not given: the built-in default problem
  unsigned long seed = 1;
  long evaluations = 3000;
  long adaptive_evaluations = 300;
  std::string global = "GN_DIRECT_L";
  bool bound = true;
  bool compare_global = true;
  int bound_intervals = 100;
  bool force = false;  // start an optimisation estimated above 30 min (work_estimate.h)
};
struct OptimizeOutcome {
  std::string status;                        // "ok", "infeasible_problem", "no_feasible_design"
  std::vector<std::string> reasons;          // infeasible_problem: why no design can do it
  nlohmann::json report;                     // report.json (null for infeasible_problem)
  std::map<std::string, Table> tables;       // speeds, history_fixed, history_adaptive
  std::map<std::string, std::string> files;  // design.toml, design_adaptive.toml, report.md
  std::vector<std::string> warnings;
};
OptimizeOutcome optimize_job(const OptimizeRequest& request, JobContext& context);

// paa diagnose (studies/diagnosis.h). Defaults as the command line's.
struct DiagnoseRequest {
  std::string recordings_dir;
  double significance = 10.0;
  std::vector<std::string> candidates;  // empty: every effect id
  bool validate = true;
};
struct DiagnoseOutcome {
  nlohmann::json report;  // report.json ("paa-diagnosis/1")
  std::string markdown;   // report.md
  std::vector<std::string> warnings;
};
DiagnoseOutcome diagnose_job(const DiagnoseRequest& request, JobContext& context);

// The built-in default config as TOML (paa simulate without CONFIG), and the effect ids.
std::string default_config_toml();
std::vector<std::string> effect_ids_list();

// TOML scalars as the suite writes them (shortest round-trip float, escaped basic string).
std::string toml_float_text(double value);
std::string toml_string_text(const std::string& text);

}  // namespace paa::python
