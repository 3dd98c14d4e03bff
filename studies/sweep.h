// sweep.h: `paa sweep STUDY.toml [--out DIR] [--threads N] [--restart]
//                                [--throughput-report FILE]`
// A design-space sweep: a full-factorial grid or a seeded Latin hypercube over config
// parameters (study_file.h names: "device.valve_area", "initial.pressure", "test.speed", ...),
// one simulate() per point, one CSV row per point.
//
// Study file: the config tables (core/config.h) give the base design; then
//   [sweep]
//   design = "grid" | "lhs"          # lhs: the ranged parameters are Latin-hypercube sampled,
//   samples = 64                     #   `samples` points, `seed`; parameters given by `values`
//   seed = 1                         #   are crossed with them (full factorial)
//   chunk_size = 32                  # points per part file (resume granularity)
//   rtol = 1e-8                      # integrator tolerance; integrator = "fast" | "cvode"
//   heatmap = { figure = "peak_deceleration", x = "initial.pressure", y = "device.valve_area" }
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
// Output in DIR (default sweep_out): parts/chunk_NNNNNN.csv (each a whole CSV written
// atomically), parts/study.hash (FNV-1a of the study file: a rerun with a changed file is
// refused unless --restart), sweep.csv (merged, atomically), summary.md, heatmap_*.png. A rerun
// computes only the chunks without a part file. Rows are formatted by format_number (shortest
// round trip), so a serial, threaded or MPI run gives byte-identical files.
// MPI (built with PAA_WITH_MPI, run under mpirun): chunk c is computed by rank c mod size; rank
// 0 receives every part, writes the files and the merged csv.
#pragma once

#include <CLI/CLI.hpp>
#include <cstdint>
#include <limits>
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
};

// Throws StudyError naming the file, the key and the rule.
SweepStudy read_sweep_study(const StudyFile& file);

// The inputs of every point, in point order (one value per parameter).
std::vector<std::vector<double>> sweep_points(const SweepStudy& study);

// The config of one point (the base with the point's parameters applied).
Config point_config(const SweepStudy& study, const std::vector<double>& inputs);

// CSV header: point, the parameter names, status, the figure columns (figure_columns()).
std::vector<std::string> sweep_header(const SweepStudy& study);

// One point simulated: its CSV cells (as sweep_header).
std::vector<std::string> sweep_row(const SweepStudy& study, long index,
                                   const std::vector<double>& inputs);

struct SweepRunOptions {
  std::string out_dir = "sweep_out";
  int threads = 0;       // 0 = all cores
  bool restart = false;  // discard parts of a different study file
  bool plots = true;     // summary.md and heat maps
  bool quiet = false;
};

struct SweepRunReport {
  long points = 0;
  long computed = 0;  // points simulated by this run (this rank)
  long chunks = 0;
  long chunks_skipped = 0;  // already on disk
  double seconds = 0;       // wall time of the computation
  bool root = true;         // false on MPI ranks other than 0 (they write nothing)
};

SweepRunReport run_sweep(const SweepStudy& study, const SweepRunOptions& options);

void register_sweep(CLI::App& app);

}  // namespace paa
