// sweep.h: the design-space sweep job behind `paa sweep STUDY.toml [--out DIR] [--threads N]
// [--restart] [--throughput-report FILE]` (app/sweep_command.cpp; its reports:
// app/sweep_report.h). A design-space sweep: a full-factorial grid or a seeded Latin hypercube
// over config parameters (study_file.h names: "device.valve_area", "initial.pressure",
// "test.speed", ...), one simulate() per point, one CSV row per point.
//
// Study file: the config tables (core/config.h) give the base design; then
//   [sweep]
//   design = "grid" | "lhs"          # lhs: the ranged parameters are Latin-hypercube sampled,
//   samples = 64                     #   `samples` points, `seed`; parameters given by `values`
//   seed = 1                         #   are crossed with them (full factorial)
//   chunk_size = 32                  # points per part file (resume granularity)
//   rtol = 1e-8                      # integrator tolerance; integrator = "fast" | "cvode"
//   heatmap = { figure = "peak_deceleration", x = "initial.pressure", y = "device.valve_area" }
//                                    # x, y: grid parameters (a heat map) or lhs ranged ones (a
//                                    #   scatter plot of the samples); also the figure of the
//                                    #   report's "best feasible point"
//   [[sweep.parameter]]              # in order: the last one varies fastest
//   name = "initial.pressure"
//   min = 2e5                        # grid: min, max, points (linear) ...
//   max = 8e5
//   points = 7
//   values = [3.0, 5.0]              # ... or explicit values (grid and lhs)
//   [sweep.limits]                   # optional: figure = { min = .., max = .. }
//   stroke_used = { max = 0.095 }
//
// Row status: "ok"; "bottomed_out" (impact reached the end stop); "limit_broken: <figure> > x";
// "failure: <status>: <reason>" (figure cells empty: a failed run's figures are not used);
// "invalid: <rule>" (the point's parameters break a config rule; figure cells empty).
// A point is feasible when its status is "ok".
//
// The job (run_sweep) computes the chunks a SweepChunkStore does not hold and returns the merged
// CSV; the command line's store is the output folder's parts (app/sweep_parts.h
// run_sweep_in_folder):
// DIR (default out/sweep) gets parts/chunk_NNNNNN.csv (each a whole CSV written atomically as
// soon as it is computed: the resume state), parts/study.hash (the resume key,
// sweep_resume_key: a rerun with another study, drive CSV or program is refused unless
// --restart, which swaps in a fresh parts folder whole), sweep.csv, summary.md, heatmap_*.png
// (staged and moved in together at the end: app/output_folder.h; the folder is locked while
// the sweep runs). A rerun computes only the chunks without a valid part: every part is checked
// as strictly as user input (studies/sweep_part.h), and a short, cut or foreign one is reported and
// computed again. Before it starts, a sweep estimated above 30 min (work_estimate.h) needs
// --force. Rows are formatted by format_number (shortest
// round trip), so a serial, threaded or MPI run gives byte-identical files.
// MPI (built with PAA_WITH_MPI, run under mpirun; core/distributed.h distributed_for): the k-th
// chunk to compute goes to rank k mod size; rank 0 receives every part, writes the files and
// the merged csv.
#pragma once

#include <cstdint>
#include <functional>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "core/integrator.h"
#include "studies/study_file.h"

namespace paa {

struct SweepParameter {
  std::string name;
  std::vector<double> values;  // explicit values or the grid's points
  bool ranged = false;         // lhs: sampled in [min, max]
  double min = 0, max = 0;     // [SI units of the parameter]
};

struct FigureLimit {
  std::string figure;
  double min = -std::numeric_limits<double>::infinity();
  double max = std::numeric_limits<double>::infinity();
};

struct SweepStudy {
  std::string source;
  std::string hash;
  Config base;
  bool lhs = false;
  int samples = 0;
  uint64_t seed = 1;
  int chunk_size = 32;
  double rtol = 1e-8;
  IntegratorKind integrator = IntegratorKind::kFast;
  std::vector<SweepParameter> parameters;
  std::vector<FigureLimit> limits;
  std::string heat_figure, heat_x, heat_y;  // empty: no heat map
  std::vector<std::string> warnings;        // implausible values (config and swept values)
};

// At most this many points per sweep (they are held in memory with their rows): larger designs
// are refused when the study is read, whatever the flags.
constexpr double kMaxSweepPoints = 1e7;

// Throws InputError naming the file, the key and the rule.
SweepStudy read_sweep_study(const StudyFile& file);

// The number of points of the design (computed without building them).
double sweep_point_count(const SweepStudy& study);

// The key a rerun's parts must carry to be reused: a hash of the parsed study (base config,
// design, parameters and their values, limits, rtol, integrator, chunk size), of the drive table
// a kinematic base names (its t and z values), and of the program (PAA_VERSION and the bytes of
// the running executable), so that parts of another study, another drive CSV or another build
// are never taken in.
std::string sweep_resume_key(const SweepStudy& study);

// The inputs of every point, in point order (one value per parameter).
std::vector<std::vector<double>> sweep_points(const SweepStudy& study);

// The config of one point (the base with the point's parameters applied).
Config point_config(const SweepStudy& study, const std::vector<double>& inputs);

// The figure names of the study's drive (figure_columns() of studies/summary.h), in column order.
std::vector<std::string> sweep_figure_names(const SweepStudy& study);

// CSV header: point, the parameters and the figures (figure_columns()) with their SI unit in the
// column name ("initial.pressure [Pa]", "stroke_used [m]", "valve_switches [-]":
// studies/display_units.h), status between them. The rows hold SI values (format_number).
std::vector<std::string> sweep_header(const SweepStudy& study);

// One point simulated: its CSV cells (as sweep_header).
std::vector<std::string> sweep_row(const SweepStudy& study, long index,
                                   const std::vector<double>& inputs);

struct SweepRunReport {
  long points = 0;
  long computed = 0;  // points simulated by this run (this rank)
  long chunks = 0;
  long chunks_skipped = 0;   // already on disk
  long chunks_rejected = 0;  // on disk but invalid (reported on stderr): computed again
  double seconds = 0;        // wall time of the computation
  bool root = true;          // false on MPI ranks other than 0 (they write nothing)
};

struct SweepRunOptions {
  int threads = 0;     // 0 = all cores
  bool force = false;  // start a sweep estimated above kForceAboveSeconds (work_estimate.h)
  // Progress: called after every chunk this run computes with (points computed so far by this
  // run, points it computes in all), from the worker threads, possibly at the same time (it must
  // be thread-safe). It may throw to stop the sweep: no further chunk is started and run_sweep
  // rethrows the exception once the running chunks are done (the store keeps those chunks).
  std::function<void(long done, long total)> on_progress;
};

// What one chunk's part must hold (studies/sweep_part.h), for a store to check a chunk it kept.
struct ExpectedPart;

// Where a sweep keeps its chunks (the resume state): run_sweep takes every chunk the store
// holds and gives it every chunk it computes. On MPI only rank 0 calls it. The command line
// keeps them in the parts folder (SweepPartsFolder, app/sweep_parts.h); an in-process caller may
// keep nothing (SweepNoStore).
class SweepChunkStore {
 public:
  virtual ~SweepChunkStore() = default;
  // Called once, first, with the study's resume key (sweep_resume_key); throws InputError (or
  // another exception naming the reason) when the store holds chunks of another sweep and may
  // not discard them.
  virtual void open(const std::string& resume_key) = 0;
  // The text of chunk c (a whole CSV, header and rows) if the store holds a valid one for
  // `expected`; an invalid one is not returned (the store reports it and counts it in
  // rejected()).
  virtual std::optional<std::string> load(long c, const ExpectedPart& expected) = 0;
  // Keeps chunk c as soon as it is computed, so that an interrupted run keeps every finished
  // chunk; called from the worker threads, possibly at the same time.
  virtual void save(long c, const std::string& text) = 0;
  virtual long rejected() const { return 0; }
};

// A store that keeps nothing: every chunk is computed (the Python module's sweep).
class SweepNoStore : public SweepChunkStore {
 public:
  void open(const std::string&) override {}
  std::optional<std::string> load(long, const ExpectedPart&) override { return std::nullopt; }
  void save(long, const std::string&) override {}
};

struct SweepResult {
  SweepRunReport report;
  // The merged sweep.csv (sweep_header, then every point's row in point order); empty on MPI
  // ranks other than 0.
  std::string csv;
};

// The sweep: every chunk the store does not hold is computed (on `threads` threads, and on MPI
// chunk c by rank c mod size, gathered on rank 0) and given to the store. No files, no terminal
// output: the store and the caller do the I/O. Throws InputError when the store refuses the
// study, and what on_progress throws.
SweepResult run_sweep(const SweepStudy& study, const SweepRunOptions& options,
                      SweepChunkStore& store);

}  // namespace paa
