// sweep_report.h: the reports of a sweep beside its sweep.csv (studies/sweep.h): summary.md
// (the study, the status of the points, the range of every figure over the feasible points, the
// heat maps, this run's throughput) and heatmap_<n>.png (one per combination of the other
// parameters' values, with their .dat and .gp); and the throughput report of
// `paa sweep --throughput-report FILE`. Everything comes from the merged CSV text and the run's
// report (the throughput: from its measurement). Output errors throw std::runtime_error naming
// the file; a gnuplot failure is a line in the report and a warning on stderr.
#pragma once

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "studies/sweep.h"

namespace paa {

// The provenance of a sweep (app/report_json.h provenance_json of its base config, with the seed
// where the design draws random numbers: a Latin hypercube); summary.md shows it as text.
nlohmann::json sweep_provenance_json(const SweepStudy& study);

// The sweep as JSON, one definition of its fields (the Python module's paa.sweep returns "study"
// and "run"): {"provenance" (sweep_provenance_json), "study": {"source", "design" ("grid" |
// "lhs"), "samples", "seed", "rtol", "integrator", "parameters": [{"name", "values" (SI),
// "ranged", and "min", "max" when ranged}], "limits": {figure: {"min", "max"} (null: open)}},
// "run": {"points", "computed", "chunks", "seconds", "threads" (the worker threads used)},
// "warnings": [...]}. The rows are sweep.csv's (SweepResult::csv), not repeated here.
nlohmann::json to_json(const SweepStudy& study, const SweepRunReport& report, int threads);

void write_sweep_reports(const SweepStudy& study, const std::string& dir, const std::string& merged,
                         const SweepRunReport& report, int threads);

// Every point simulated in memory on 1 and on 2 threads, passes repeated for at least 2 s of
// wall time per thread count (a timing of a few milliseconds would say nothing).
struct ThroughputRun {
  int threads = 0;
  long simulations = 0;
  double seconds = 0;  // [s] wall time
  double rate() const { return simulations / seconds; }
};
struct Throughput {
  size_t points = 0;
  std::vector<ThroughputRun> runs;  // 1 and 2 threads
  std::string load = "unknown";     // /proc/loadavg before the run
};
Throughput measure_sweep_throughput(const SweepStudy& study);
// `command` is the command line named in the report.
std::string throughput_md(const SweepStudy& study, const Throughput& t, const std::string& command);

}  // namespace paa
