// optimize_command.cpp: `paa optimize` (app/optimize_command.h): flags to the spec, the
// pre-checks (the problem written out, what no design can do, the size of the job), the run
// (studies/optimize.h) with its progress and evaluation log, the files
// (app/optimize_report.h) and the exit code.
#include "app/optimize_command.h"

#include <fmt/format.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "app/cli_checks.h"
#include "app/commands.h"
#include "app/evaluation_log.h"
#include "app/io.h"
#include "app/optimize_report.h"
#include "app/output_folder.h"
#include "app/terminal_context.h"
#include "core/distributed.h"
#include "core/text.h"
#include "optim/design_problem.h"
#include "optim/nlopt_driver.h"
#include "studies/optimize.h"

namespace paa {

OptimizeSpec optimize_spec(const OptimizeArgs& a) {
  OptimizeSpec spec = read_optimize(a.problem_path, parse_overrides(a.sets));
  spec.seed = a.seed;
  spec.evaluations = a.evaluations;
  spec.adaptive_evaluations = a.adaptive_evaluations;
  spec.global = kGlobalAlgorithmNames.parse(a.global, "--global");
  spec.bound = a.bound;
  spec.compare_global = a.compare_global;
  spec.bound_intervals = a.bound_intervals;
  spec.samples = a.samples;
  spec.robust_rounds = a.robust_rounds;
  spec.ideal = a.ideal;
  return spec;
}

namespace {

void write_problem_file(const OptimizeArgs& a, const DesignProblem& problem) {
  write_file_atomic(a.write_problem,
                    "# Design problem of `paa optimize` (optim/design_problem.h), written by\n"
                    "# `paa optimize" +
                        one_line((a.problem_path.empty() ? std::string() : " " + a.problem_path) +
                                 " --write-problem " + a.write_problem) +
                        "`. SI units.\n" + design_problem_toml(problem));
  std::fprintf(stderr, "paa optimize: wrote %s\n", a.write_problem.c_str());
}

}  // namespace

int optimize_command(const OptimizeArgs& a) {
  const OptimizeSpec spec = optimize_spec(a);
  const DesignProblem& problem = spec.problem;
  // MPI (core/distributed.h): every rank runs the same job, each its share of every parallel
  // loop of the evaluation; rank 0 alone prints, logs and writes (`say` is silent elsewhere).
  const bool root = process_rank() == 0;
  const auto say = [root](const std::string& line) {
    if (root) std::fprintf(stderr, "paa optimize: %s\n", line.c_str());
  };
  if (!a.write_problem.empty()) {
    on_root([&] { write_problem_file(a, problem); });
    return exit_code(ExitCode::kDone);
  }
  say(fmt::format("{}, seed {}, global {}, {} evaluations", problem.source, a.seed, a.global,
                  a.evaluations));
  // 1. What no design can do: refused before the folder is touched.
  const std::vector<std::string> reasons = infeasibility_reasons(problem);
  if (!reasons.empty()) {
    for (const std::string& r : reasons)
      say(fmt::format("infeasible problem {}: {}", problem.source, r));
    say("nothing written");
    return exit_code(ExitCode::kNegative);
  }
  for (const std::string& w : problem.base.warnings) say("warning: " + w);
  // Rank 0 decides (a time estimate could differ between ranks) and every rank follows.
  on_root([&] { check_optimize_work(spec, a.threads, a.force, "paa optimize"); });
  // Locked before any work; nothing in the folder changes until the whole report is staged.
  // The evaluation log (resume: the log of an interrupted run of this problem, read whole).
  // Rank 0's only; a refusal there (a locked folder, the log of another problem) stops every
  // rank.
  std::unique_ptr<OutputFolder> folder;
  std::unique_ptr<EvaluationJournal> journal;
  on_root([&] {
    folder = std::make_unique<OutputFolder>(a.out_dir, "optimize");
    journal = std::make_unique<EvaluationJournal>(a.out_dir, optimize_log_key(spec), a.restart);
  });
  RankJournal rank_journal(journal.get());
  std::unique_ptr<TerminalContext> terminal;
  JobContext silent;  // ranks other than 0: no progress, no log lines
  silent.threads = a.threads;
  silent.evaluation_sink = &rank_journal;
  if (root) {
    for (const std::string& note : journal->summary().notes) say(note);
    terminal = std::make_unique<TerminalContext>(a.threads);
    TerminalContext* t = terminal.get();
    journal->set_note([t](const std::string& note) { t->context().say(note); });
    // One process: the journal itself (as before MPI); more: every rank asks rank 0.
    terminal->context().evaluation_sink =
        process_count() > 1 ? static_cast<EvaluationSink*>(&rank_journal) : journal.get();
    if (process_count() > 1)
      say(fmt::format("on {} MPI rank(s) x {} thread(s)", process_count(),
                      terminal->context().resolved_threads()));
  }
  OptimizeResult result = run_optimize(spec, root ? terminal->context() : silent);
  if (!root) return exit_code(result.any_feasible() ? ExitCode::kDone : ExitCode::kNegative);
  terminal->finish();
  const ResumeSummary& resumed = journal->summary();
  result.resume = {resumed.resumed,           resumed.log,     resumed.logged, resumed.replayed,
                   resumed.simulations_saved, resumed.diverged};
  if (resumed.resumed) {
    std::fprintf(stderr,
                 "paa optimize: resumed: %ld of %ld logged evaluations taken, %ld "
                 "simulations saved\n",
                 resumed.replayed, resumed.logged, resumed.simulations_saved);
  }
  for (const std::string& e : write_optimize(result, folder->staging(), {a.plots}))
    std::fprintf(stderr, "paa optimize: plot: %s\n", e.c_str());
  folder->commit();
  journal->finish();
  std::fprintf(stderr, "paa optimize: wrote %s (%ld simulations, %.1f s%s)\n", a.out_dir.c_str(),
               result.simulations, result.wall_time,
               process_count() > 1 ? fmt::format(" on {} MPI ranks", process_count()).c_str() : "");
  if (!result.any_feasible()) {
    std::fprintf(stderr, "paa optimize: no design kept every limit: no design.toml written\n");
    return exit_code(ExitCode::kNegative);
  }
  return exit_code(ExitCode::kDone);
}

void register_optimize(CLI::App& app) {
  auto args = std::make_shared<OptimizeArgs>();
  CLI::App* cmd = app.add_subcommand(
      "optimize",
      "design optimisation over an impact-speed range: fixed and adaptive force thresholds "
      "(NLopt), CVODE check, Ipopt bound; exit code 3 for an infeasible problem or no feasible "
      "design. Every evaluation is logged as it goes (DIR/evaluations.partial.csv, then "
      "evaluations.csv): an interrupted run (Ctrl-C, kill, power cut) rerun with the same "
      "problem and options on the same --out resumes from the log, with the same result bit for "
      "bit and without simulating the logged evaluations again (--restart: start afresh)");
  add_set_option(cmd, &args->sets, "problem file (or the built-in problem)");
  cmd->add_option("problem", args->problem_path,
                  "problem file (TOML: [problem], [design] and device tables); default: built-in");
  cmd->add_option("--out", args->out_dir, "output folder")->capture_default_str();
  cmd->add_option("--seed", args->seed, "seed of the stochastic stages (printed)")
      ->check(seed_check())
      ->capture_default_str();
  cmd->add_option("--evaluations", args->evaluations,
                  "global-stage design evaluations of the fixed mode (COBYLA: N/5)")
      ->check(CLI::Range(1L, 1000000L))
      ->capture_default_str();
  cmd->add_option("--adaptive-evaluations", args->adaptive_evaluations,
                  "global-stage design evaluations of the adaptive mode (COBYLA: N/3); each runs "
                  "the inner force_ref search at every speed (~70 simulations per speed)")
      ->check(CLI::Range(1L, 1000000L))
      ->capture_default_str();
  cmd->add_option("--global", args->global, "NLopt global algorithm")
      ->check(CLI::IsMember(kGlobalAlgorithmNames.names()))
      ->capture_default_str();
  cmd->add_option("--threads", args->threads, "worker threads (default: all cores)")
      ->check(threads_check());
  cmd->add_flag("--force", args->force, "start a job estimated to run longer than 30 min");
  cmd->add_option("--bound-intervals", args->bound_intervals,
                  "collocation intervals of the Ipopt bound")
      ->check(CLI::Range(10, 2000))
      ->capture_default_str();
  cmd->add_option("--write-problem", args->write_problem,
                  "write the problem (default: the built-in one) as TOML to this file and stop");
  cmd->add_flag("--no-compare-global{false}", args->compare_global,
                "skip the measured comparison of the global algorithms (fixed mode)");
  cmd->add_flag("--no-bound{false}", args->bound, "skip the Ipopt bound");
  cmd->add_option("--samples", args->samples,
                  "robust design: fresh seeded samples of the uncertain parameters each design "
                  "is checked on (CVODE); 0 skips")
      ->check(CLI::Range(0L, 100000L))
      ->capture_default_str();
  cmd->add_option("--robust-rounds", args->robust_rounds,
                  "robust design: most rounds of optimisation on a growing set of worst cases")
      ->check(CLI::Range(1, 5))
      ->capture_default_str();
  cmd->add_flag("--no-ideal{false}", args->ideal,
                "skip the ideal relay's optimum (what the ideal relay promises)");
  cmd->add_flag("--no-plots{false}", args->plots, "skip the PNG plots");
  cmd->add_flag("--restart", args->restart,
                "discard the evaluation log of an interrupted run in the output folder and start "
                "afresh (without it a rerun of the same problem resumes from the log, and the log "
                "of another problem is refused)");
  cmd->callback([args]() {
    // Exit code 3: infeasible problem, 4: no feasible design (after every file was written).
    command_exit_code() = optimize_command(*args);
  });
}

}  // namespace paa
