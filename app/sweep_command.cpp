// sweep_command.cpp: `paa sweep STUDY.toml [--out DIR] [--threads N] [--restart] [--force]
// [--throughput-report FILE]` (studies/sweep.h): the study read and its warnings, then either
// the sweep (run_sweep_in_folder with its reports, app/sweep_report.h) or the throughput
// measurement.
#include <fmt/format.h>

#include <cstdio>
#include <filesystem>
#include <memory>
#include <mutex>
#include <string>

#include "app/cli_checks.h"
#include "app/commands.h"
#include "app/io.h"
#include "app/sweep_parts.h"
#include "app/sweep_report.h"
#include "core/distributed.h"
#include "core/parallel.h"
#include "studies/study_file.h"
#include "studies/sweep.h"
#include "studies/work_estimate.h"

namespace paa {
namespace {

namespace fs = std::filesystem;

struct SweepArgs {
  std::string study;
  std::vector<std::string> sets;  // --set table.key=value (core/overrides.h)
  std::string out = "out/sweep";
  int threads = 0;  // 0: every core
  bool restart = false;
  bool force = false;
  std::string throughput;  // non-empty: the throughput report instead of the sweep
};

void throughput_command(const SweepArgs& a, const SweepStudy& s) {
  SimulationOptions probe;
  probe.integrator = s.integrator;
  probe.settings.rtol = s.rtol;
  // At least 2 s per thread count, and every point once on 1 and on 2 threads.
  check_work("paa sweep --throughput-report", 1.5 * sweep_point_count(s),
             time_one_simulation(s.base, probe), 1, a.force);
  const Throughput t = measure_sweep_throughput(s);
  for (const ThroughputRun& r : t.runs)
    std::printf("%d thread(s): %ld simulations in %.3f s (%.0f /s)\n", r.threads, r.simulations,
                r.seconds, r.rate());
  const fs::path file(a.throughput);
  make_directories(file.parent_path().empty() ? "." : file.parent_path().string());
  write_file_atomic(a.throughput, throughput_md(s, t,
                                                fmt::format("paa sweep {} --throughput-report {}",
                                                            a.study, a.throughput)));
}

void sweep_command(const SweepArgs& a) {
  const SweepStudy s = read_sweep_study(read_study(a.study, {"sweep"}, parse_overrides(a.sets)));
  for (const std::string& w : s.warnings)
    std::fprintf(stderr, "paa sweep: warning: %s\n", w.c_str());
  if (!a.throughput.empty()) return throughput_command(a, s);
  SweepRunOptions o;
  o.threads = a.threads;
  o.force = a.force;
  // The terminal's progress bar (rank 0), in points, made at the first chunk (when the points
  // this run computes are known).
  std::mutex progress_mutex;
  std::unique_ptr<Progress> progress;
  long shown = 0;
  if (process_rank() == 0) {
    o.on_progress = [&](long done, long total) {
      std::lock_guard<std::mutex> lock(progress_mutex);
      if (!progress) progress = std::make_unique<Progress>("paa sweep", total);
      if (done > shown) progress->advance(done - shown), shown = done;
    };
  }
  SweepFolderOptions f;
  f.out_dir = a.out;
  f.restart = a.restart;
  const int threads = a.threads > 0 ? a.threads : default_threads();
  f.write_reports = [&s, threads](const std::string& dir, const std::string& merged,
                                  const SweepRunReport& report) {
    write_sweep_reports(s, dir, merged, report, threads);
  };
  const SweepRunReport r = run_sweep_in_folder(s, o, f);
  if (progress) progress->finish();
  if (!r.root) return;
  std::printf(
      "paa sweep: %ld points (%s%s), %ld simulated now in %.2f s on %d MPI rank(s), %ld/%ld "
      "chunks reused; %s/sweep.csv, %s/summary.md\n",
      r.points, s.lhs ? "lhs, seed " : "grid", s.lhs ? std::to_string(s.seed).c_str() : "",
      r.computed, r.seconds, process_count(), r.chunks_skipped, r.chunks, a.out.c_str(),
      a.out.c_str());
}

}  // namespace

void register_sweep(CLI::App& app) {
  auto* cmd = app.add_subcommand(
      "sweep", "Design-space sweep (grid or Latin hypercube) of a study file, resumable");
  auto args = std::make_shared<SweepArgs>();
  add_set_option(cmd, &args->sets, "study file");
  cmd->add_option("study", args->study, "study TOML file ([sweep] table and config tables)")
      ->required();
  cmd->add_option("--out", args->out, "output folder (parts/, sweep.csv, summary.md, heat maps)")
      ->capture_default_str();
  cmd->add_option("--threads", args->threads, "worker threads (default: all cores)")
      ->check(threads_check());
  cmd->add_flag("--restart", args->restart,
                "discard the parts of another study (another file, drive CSV or program)");
  cmd->add_flag("--force", args->force, "start a sweep estimated to run longer than 30 min");
  cmd->add_option("--throughput-report", args->throughput,
                  "instead of the sweep: time every point on 1 and 2 threads, write FILE (md)");
  cmd->callback([args] { sweep_command(*args); });
}

}  // namespace paa
