// jobs.cpp: the adapter (jobs.h). The only file of app/python/ that calls the suite's C++
// functions; each *_job says which job function it calls and which files it reads back.
#include "app/python/jobs.h"

#include <cmath>
#include <filesystem>
#include <sstream>

#include "app/diagnosis_report.h"
#include "app/io.h"
#include "app/optimize_report.h"
#include "app/python/runner.h"
#include "app/simulate_command.h"
#include "app/sweep_report.h"
#include "core/config.h"
#include "core/input_error.h"
#include "core/parallel.h"
#include "core/recording.h"
#include "core/text.h"
#include "core/toml_reader.h"
#include "optim/design_problem.h"
#include "optim/nlopt_driver.h"
#include "studies/diagnosis.h"
#include "studies/optimize.h"
#include "studies/study_file.h"
#include "studies/summary.h"
#include "studies/sweep.h"

namespace paa::python {

namespace fs = std::filesystem;

namespace {

// A CSV text the suite wrote (core/text.h split_csv_line), as cells; `name` in messages.
Table table_from_csv(const std::string& text, const std::string& name) {
  Table table;
  const std::vector<std::string> lines = text_lines(text);
  for (size_t i = 0; i < lines.size(); ++i) {
    std::vector<std::string> cells;
    if (!split_csv_line(lines[i], &cells))
      throw std::runtime_error(name + ":" + std::to_string(i + 1) + ": not a CSV line");
    if (i == 0) {
      table.header = std::move(cells);
    } else {
      table.rows.push_back(std::move(cells));
    }
  }
  return table;
}

}  // namespace

// paa simulate: the job (studies/simulate_job.h) called directly, nothing written: summary.json's
// content from simulate_summary_json, the series from timeseries_csv's text (the same cells as
// the command's timeseries.csv), the human summary and exit code as the command gives them. A
// TOML text is read by parse_config (the reader load_config uses for a file) and handed over in
// SimulateArgs::config.
SimulateOutcome simulate_job(const SimulateRequest& r, JobContext& context) {
  SimulateArgs args;
  if (!r.config.path.empty()) {
    args.config_path = r.config.path;
  } else if (r.config.given()) {
    args.config = parse_config(r.config.text, r.config.source, r.config.base_dir);
  }
  args.integrator = kIntegratorNames.parse(r.integrator, "integrator");
  args.rtol = r.rtol;
  args.gas_model = kGasModelNames.parse(r.model, "model");
  args.polytropic_exponent = r.polytropic_exponent;
  args.inlet_temperature_max = r.inlet_temperature_max;
  args.points = r.points;
  args.max_steps = r.max_steps;
  args.force = true;  // Assumption: the caller asked for the points; the array is in memory
  const SimulateSetup setup = simulate_setup(args);  // throws InputError before any work
  context.check_cancel();
  context.progress("simulate", 0, 1);
  const SimulateRun run = run_simulate_job(setup, args.points);
  SimulateOutcome out;
  out.exit_code = simulate_exit_code(run.result);
  out.text = simulate_human_summary(setup, run);
  out.summary = simulate_summary_json(setup, run);
  if (run.result.ok()) out.series = table_from_csv(timeseries_csv(run.trajectory), "timeseries");
  context.progress("simulate", 1, 1);
  return out;
}

// paa sweep: parse_study / read_study + read_sweep_study, then run_sweep() (studies/sweep.h)
// with a store that keeps nothing (no files); its CSV parsed in memory. Progress and cancel
// through SweepRunOptions::on_progress (after every chunk).
SweepOutcome sweep_job(const SweepRequest& r, JobContext& context) {
  const StudyFile file = r.study.path.empty() ? parse_study(r.study.text, r.study.source, {"sweep"})
                                              : read_study(r.study.path, {"sweep"});
  const SweepStudy study = read_sweep_study(file);
  context.check_cancel();
  SweepRunOptions options;
  options.threads = context.threads();
  options.force = r.force;
  options.on_progress = [&context](long done, long total) {
    context.progress("sweep", done, total);
    context.check_cancel();
  };
  SweepNoStore store;
  const SweepResult result = run_sweep(study, options, store);
  const SweepRunReport& report = result.report;
  SweepOutcome out;
  out.table = table_from_csv(result.csv, "sweep");
  // The fields of the sweep's JSON (app/sweep_report.h to_json), one definition for both.
  const nlohmann::json j = to_json(study, report, thread_count(context.threads()));
  out.run = j["run"];
  out.study = j["study"];
  out.warnings = study.warnings;
  return out;
}

// paa optimize: read_optimize / read_optimize_text, run_optimize (studies/optimize.h) and its
// report as values (app/optimize_report.h: to_json, the CSV tables, the design files and
// report.md as text); nothing written. Progress and cancel through paa::JobContext (a
// cancelled run's status is kCancelled: thrown here as Cancelled).
OptimizeOutcome optimize_job(const OptimizeRequest& r, JobContext& context) {
  OptimizeSpec spec = !r.problem.path.empty() ? read_optimize(r.problem.path)
                      : r.problem.given()
                          ? read_optimize_text(r.problem.text, r.problem.source, r.problem.base_dir)
                          : read_optimize("");
  spec.global = kGlobalAlgorithmNames.parse(r.global, "global");  // checked before any work
  spec.seed = r.seed;
  spec.evaluations = r.evaluations;
  spec.adaptive_evaluations = r.adaptive_evaluations;
  spec.bound = r.bound;
  spec.compare_global = r.compare_global;
  spec.bound_intervals = r.bound_intervals;
  paa::JobContext job;
  job.threads = static_cast<unsigned>(context.threads());
  job.cancel = context.cancel_flag();
  job.progress = [&context](const std::string& stage, long done, long total) {
    context.progress(stage, done, total);
  };
  OptimizeOutcome out;
  out.warnings = spec.problem.base.warnings;
  if (infeasibility_reasons(spec.problem).empty())  // as the command: the size of a feasible one
    check_optimize_work(spec, job.threads, r.force, "paa optimize");
  context.check_cancel();
  const OptimizeResult result = run_optimize(spec, job);
  if (result.status == OptimizeStatus::kCancelled) throw Cancelled();
  out.status = optimize_status_name(result.status);
  out.reasons = result.reasons;
  if (result.status == OptimizeStatus::kInfeasibleProblem) return out;
  out.report = to_json(result);
  out.tables["speeds"] = table_from_csv(speeds_csv(result), "speeds.csv");
  out.tables["history_fixed"] =
      table_from_csv(history_csv(result.robust.fixed), "history_fixed.csv");
  out.tables["history_adaptive"] =
      table_from_csv(history_csv(result.robust.adaptive), "history_adaptive.csv");
  if (const auto t = design_toml(result)) out.files["design.toml"] = *t;
  if (const auto t = design_adaptive_toml(result)) out.files["design_adaptive.toml"] = *t;
  out.files["report.md"] = optimize_report_md(result);
  return out;
}

// paa diagnose: load_recording_set (core/recording.h), diagnose() (studies/diagnosis.h) and
// report_json / report_markdown (app/diagnosis_report.h); nothing written. Progress: diagnose's log
// lines. Assumption (read in diagnosis.cpp): `log` is called on the calling thread, outside any
// parallel_for or try block, so Cancelled thrown from it leaves diagnose() at that line.
DiagnoseOutcome diagnose_job(const DiagnoseRequest& r, JobContext& context) {
  const std::vector<Recording> set = load_recording_set(r.recordings_dir);
  DiagnosisOptions options;
  options.threads = thread_count(context.threads());
  options.significance = r.significance;
  options.validate = r.validate;
  options.candidates = r.candidates;
  DiagnoseOutcome out;
  for (const Recording& rec : set) {
    out.warnings.insert(out.warnings.end(), rec.warnings.begin(), rec.warnings.end());
    out.warnings.insert(out.warnings.end(), rec.config.warnings.begin(), rec.config.warnings.end());
  }
  context.check_cancel();
  long lines = 0;
  const DiagnosisReport report = diagnose(set, options, [&](const std::string& line) {
    context.progress(line, ++lines, 0);
    context.check_cancel();
  });
  out.report = nlohmann::json::parse(report_json(report));
  out.markdown = report_markdown(report);
  return out;
}

std::string default_config_toml() { return to_toml(default_config()); }

std::vector<std::string> effect_ids_list() { return effect_ids(); }

std::string toml_float_text(double value) { return toml_float(value); }
std::string toml_string_text(const std::string& text) { return toml_string(text); }

}  // namespace paa::python
