// module.cpp: the Python module `paa` (README "Python"). Thin: each function turns its
// arguments into a request (jobs.h), runs the job without the GIL (runner.h) and converts the
// outcome (convert.h). Units: SI everywhere (m, s, Pa, K, kg, N, J), as in the suite's files.
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <filesystem>
#include <string>

#include "app/python/convert.h"
#include "app/python/errors.h"
#include "app/python/jobs.h"
#include "app/python/runner.h"
#include "app/python/toml_text.h"

namespace py = pybind11;
using namespace py::literals;

namespace paa::python {
namespace {

// A TOML document argument: None (the built-in default), a dict (-> TOML text, "<dict>"), an
// os.PathLike (a file), or a str: TOML text when it holds a newline or a '=' and names no
// existing file (assumed: no config fits on one line without a '='), otherwise a file path.
TomlInput toml_input(const py::object& value, const char* what) {
  TomlInput in;
  if (value.is_none()) return in;
  if (py::isinstance<py::dict>(value)) {
    in.source = "<dict>";
    in.text = to_toml_text(value.cast<py::dict>(), in.source);
    return in;
  }
  const py::object fspath = py::module_::import("os").attr("fspath");
  if (!py::isinstance<py::str>(value) && py::hasattr(value, "__fspath__")) {
    in.path = fspath(value).cast<std::string>();
    return in;
  }
  if (!py::isinstance<py::str>(value)) {
    throw py::type_error(std::string(what) + " must be a dict, a TOML text, a path or None, not " +
                         py::str(py::type::handle_of(value).attr("__name__")).cast<std::string>());
  }
  const std::string s = value.cast<std::string>();
  std::error_code ec;
  const bool is_file = s.find('\n') == std::string::npos && std::filesystem::exists(s, ec);
  if (!is_file && s.find_first_of("\n=") != std::string::npos) {
    in.source = "<string>";
    in.text = s;
  } else {
    in.path = s;
  }
  return in;
}

py::dict simulate(const py::object& config, const std::string& integrator, double rtol,
                  const std::string& model, std::optional<double> polytropic_exponent,
                  bool inlet_temperature_max, long points, long max_steps,
                  const py::object& progress) {
  SimulateRequest r;
  r.config = toml_input(config, "config");
  r.integrator = integrator;
  r.rtol = rtol;
  r.model = model;
  r.polytropic_exponent = polytropic_exponent;
  r.inlet_temperature_max = inlet_temperature_max;
  r.points = points;
  r.max_steps = max_steps;
  const SimulateOutcome out = run_job<SimulateOutcome>(
      progress, 1, [&](JobContext& context) { return simulate_job(r, context); });
  return py::dict("summary"_a = to_python(out.summary), "series"_a = table_columns(out.series),
                  "status"_a = to_python(out.summary.value("status", "")),
                  "exit_code"_a = out.exit_code, "text"_a = out.text);
}

py::dict sweep(const py::object& study, int threads, bool force, const py::object& progress) {
  SweepRequest r;
  r.study = toml_input(study, "study");
  if (!r.study.given()) throw py::value_error("study: a sweep needs a study (dict, text or path)");
  r.force = force;
  const SweepOutcome out = run_job<SweepOutcome>(
      progress, threads, [&](JobContext& context) { return sweep_job(r, context); });
  return py::dict("table"_a = table_columns(out.table), "run"_a = to_python(out.run),
                  "study"_a = to_python(out.study), "warnings"_a = string_list(out.warnings));
}

py::dict optimize(const py::object& problem, unsigned long seed, long evaluations,
                  long adaptive_evaluations, const std::string& global_algorithm, bool bound,
                  bool compare_global, int bound_intervals, int threads, bool force,
                  const py::object& progress) {
  OptimizeRequest r;
  r.problem = toml_input(problem, "problem");
  r.seed = seed;
  r.evaluations = evaluations;
  r.adaptive_evaluations = adaptive_evaluations;
  r.global = global_algorithm;
  r.bound = bound;
  r.compare_global = compare_global;
  r.bound_intervals = bound_intervals;
  r.force = force;
  const OptimizeOutcome out = run_job<OptimizeOutcome>(
      progress, threads, [&](JobContext& context) { return optimize_job(r, context); });
  py::dict tables, files;
  for (const auto& [name, table] : out.tables) tables[py::str(name)] = table_columns(table);
  for (const auto& [name, text] : out.files) files[py::str(name)] = py::str(text);
  return py::dict("status"_a = out.status, "reasons"_a = string_list(out.reasons),
                  "report"_a = to_python(out.report), "tables"_a = tables, "files"_a = files,
                  "warnings"_a = string_list(out.warnings));
}

py::dict diagnose(const py::object& recordings, double significance,
                  const std::vector<std::string>& candidates, bool validate, int threads,
                  const py::object& progress) {
  DiagnoseRequest r;
  r.recordings_dir = py::module_::import("os").attr("fspath")(recordings).cast<std::string>();
  r.significance = significance;
  r.candidates = candidates;
  r.validate = validate;
  const DiagnoseOutcome out = run_job<DiagnoseOutcome>(
      progress, threads, [&](JobContext& context) { return diagnose_job(r, context); });
  return py::dict("report"_a = to_python(out.report), "markdown"_a = out.markdown,
                  "warnings"_a = string_list(out.warnings));
}

}  // namespace
}  // namespace paa::python

PYBIND11_MODULE(paa, m) {
  using namespace paa::python;
  m.doc() =
      "The PAA Suite from Python: simulate, sweep, optimize and diagnose a pneumatic adaptive "
      "absorber (README \"Python\"). Inputs are TOML documents given as a path, a TOML text or "
      "a dict of the same tables; results are dicts with the content of the command line's "
      "JSON and CSV files, the series and tables as numpy arrays. SI units throughout. "
      "Bad input raises paa.InputError (a ValueError) with the suite's message; a numerical "
      "failure is a status in the result. Long calls release the GIL, report progress to "
      "progress(stage, done, total) (total 0: unknown) and stop on Ctrl-C (KeyboardInterrupt).";
  m.attr("__version__") = PAA_VERSION;
  register_errors(m);

  m.def("simulate", &simulate, py::arg("config") = py::none(), py::kw_only(),
        py::arg("integrator") = "fast", py::arg("rtol") = 1e-8, py::arg("model") = "energy",
        py::arg("polytropic_exponent") = py::none(), py::arg("inlet_temperature_max") = false,
        py::arg("points") = 2000, py::arg("max_steps") = 0, py::arg("progress") = py::none(),
        R"(Simulates one configuration, as `paa simulate` does.

config: None (the built-in default), a dict of the config tables ({"device": {...}, ...}),
a TOML text, or a path. Options as the command line's flags: integrator "fast" | "cvode",
rtol, model "energy" | "polytropic", polytropic_exponent, inlet_temperature_max, points
(trajectory intervals), max_steps (0: the kernel's budget).

Returns a dict:
  summary    summary.json as a dict (status, figures in SI units, null -> None)
  series     timeseries.csv as numpy arrays, each key the CSV column's name with its SI unit:
             "t [s]", "z [m]", "zdot [m/s]", "F_e [N]", "F_gas [N]", "p_C [Pa]", "p_D [Pa]"
             (absolute), "T_C [K]", "T_D [K]", "m_C [kg]", "m_D [kg]", "valve [-]" (int, 1
             open); {} for a failed simulation (the command writes no timeseries.csv then)
  status     summary["status"] (completed, separated, returned, at_rest, bottomed_out,
             time_limit, integrator_failure, too_many_switches, non_physical,
             work_budget_exceeded)
  exit_code  the command's exit code (0, 2 failed, 3 bottomed out or time limit)
  text       the command's human summary)");

  m.def("sweep", &sweep, py::arg("study"), py::kw_only(), py::arg("threads") = 0,
        py::arg("force") = false, py::arg("progress") = py::none(),
        R"(Runs a design-space sweep, as `paa sweep` does (studies/sweep.h for the study tables).

study: a dict, a TOML text or a path. threads: worker threads (0: every core); the table is
the same for any count. force: start a sweep estimated above 30 minutes.

Returns a dict:
  table     sweep.csv as columns: point (int), the swept parameters, status (str), the figures
            (float, nan where a figure is undefined or the point failed); SI units, each
            key the CSV column's name with its unit ("initial.pressure [Pa]")
  run       points, computed, chunks, seconds, threads
  study     source, design, samples, seed, rtol, integrator, parameters, limits
  warnings  implausible values of the study)");

  m.def("optimize", &optimize, py::arg("problem") = py::none(), py::kw_only(), py::arg("seed") = 1,
        py::arg("evaluations") = 3000, py::arg("adaptive_evaluations") = 300,
        py::arg("global_algorithm") = "GN_DIRECT_L", py::arg("bound") = true,
        py::arg("compare_global") = true, py::arg("bound_intervals") = 100, py::arg("threads") = 0,
        py::arg("force") = false, py::arg("progress") = py::none(),
        R"(Optimises a design, as `paa optimize` does (optim/design_problem.h for the problem).

problem: None (the built-in default), a dict, a TOML text or a path. The options are the
command line's flags (evaluations, adaptive_evaluations, global_algorithm, seed, bound,
compare_global, bound_intervals, threads: 0 every core, force).

Returns a dict:
  status    "ok", "infeasible_problem" (nothing optimised: see reasons) or
            "no_feasible_design" (no design kept every limit; no design.toml)
  reasons   why no design can meet the problem's limits
  report    report.json as a dict (None for infeasible_problem)
  tables    speeds, history_fixed, history_adaptive: the CSV files as columns
  files     design.toml, design_adaptive.toml, report.md as text
  warnings  implausible values of the problem)");

  m.def("diagnose", &diagnose, py::arg("recordings"), py::kw_only(), py::arg("significance") = 10.0,
        py::arg("candidates") = std::vector<std::string>{}, py::arg("validate") = true,
        py::arg("threads") = 0, py::arg("progress") = py::none(),
        R"(Diagnoses a recording set, as `paa diagnose` does (RECORDINGS.md).

recordings: a folder of NAME.csv + NAME.toml pairs. significance, candidates (effect ids;
empty: all, see paa.effect_ids()), validate (leave-one-out), threads (0: every core).
Progress: one call per line of the diagnosis's log (stage = the line, total 0).

Returns a dict:
  report    report.json ("paa-diagnosis/1") as a dict
  markdown  report.md
  warnings  the recordings' warnings)");

  m.def("default_config", &default_config_toml,
        "The built-in default config (paa simulate without CONFIG) as TOML text; "
        "tomllib.loads() of it is a dict paa.simulate accepts.");
  m.def("effect_ids", &effect_ids_list, "The effect ids of RECORDINGS.md, in diagnosis order.");
  m.def(
      "to_toml", [](const py::dict& document) { return to_toml_text(document, "<dict>"); },
      py::arg("document"),
      "The TOML text a dict config becomes (the line numbers of a <dict> message refer to it).");
}
