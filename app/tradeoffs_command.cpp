// tradeoffs_command.cpp: `paa tradeoffs [PROBLEM.toml]` (studies/tradeoffs.h): flags -> spec,
// run (app/study_command.h: warnings, a locked output folder, progress on the terminal), write
// (app/tradeoffs_report.h), exit code.
#include <fmt/format.h>

#include <cstdio>
#include <memory>
#include <stdexcept>
#include <string>

#include "app/cli_checks.h"
#include "app/commands.h"
#include "app/study_command.h"
#include "app/tradeoffs_report.h"
#include "core/distributed.h"
#include "core/input_error.h"
#include "core/text.h"
#include "studies/optimize.h"

namespace paa {

void register_tradeoffs(CLI::App& app) {
  struct Args {
    std::string problem_path;
    std::vector<std::string> sets;  // --set table.key=value (core/overrides.h)
    std::string out = "out/tradeoffs";
    std::string deceleration = "10:25:4";
    std::string stroke = "60:90:4";
    unsigned long seed = 1;
    long evaluations = 3000, adaptive_evaluations = 300;
    unsigned threads = 0;
    int robust_rounds = 2;
    bool plots = true;
    bool force = false;
  };
  auto a = std::make_shared<Args>();
  CLI::App* cmd = app.add_subcommand(
      "tradeoffs",
      "what each limit buys: the best fixed and adaptive designs against the deceleration limit "
      "and against the stroke limit (issue 12)");
  cmd->add_option("problem", a->problem_path,
                  "problem file (TOML, as paa optimize); default: "
                  "built-in");
  add_set_option(cmd, &a->sets, "problem file (or the built-in problem)");
  cmd->add_option("--out", a->out, "output folder")->capture_default_str();
  cmd->add_option("--deceleration-limits", a->deceleration,
                  "START:STOP:COUNT in g (9.80665 m/s^2), at the problem's stroke limit")
      ->capture_default_str();
  cmd->add_option("--stroke-limits", a->stroke,
                  "START:STOP:COUNT in mm, at the problem's deceleration limit")
      ->capture_default_str();
  cmd->add_option("--seed", a->seed, "seed of the stochastic stages (printed)")
      ->check(seed_check())
      ->capture_default_str();
  cmd->add_option("--evaluations", a->evaluations, "as paa optimize --evaluations")
      ->check(CLI::Range(1L, 1000000L))
      ->capture_default_str();
  cmd->add_option("--adaptive-evaluations", a->adaptive_evaluations,
                  "as paa optimize --adaptive-evaluations")
      ->check(CLI::Range(1L, 1000000L))
      ->capture_default_str();
  cmd->add_option("--robust-rounds", a->robust_rounds, "as paa optimize --robust-rounds")
      ->check(CLI::Range(1, 5))
      ->capture_default_str();
  cmd->add_option("--threads", a->threads, "worker threads (default: all cores)")
      ->check(threads_check());
  cmd->add_flag("--no-plots{false}", a->plots, "skip the PNG plots");
  cmd->add_flag("--force", a->force, "start a study estimated to run longer than 30 min");
  cmd->callback([a]() {
    TradeoffSpec spec;
    spec.problem =
        load_design_problem_or(a->problem_path, parse_overrides(a->sets), default_design_problem);
    spec.deceleration_limits =
        parse_limit_range(a->deceleration, "--deceleration-limits", kStandardGravity);
    spec.stroke_limits = parse_limit_range(a->stroke, "--stroke-limits", 1e-3);
    const double stroke = spec.problem.base.device.geometry.stroke;
    if (spec.stroke_limits.back() > stroke) {
      throw InputError("--stroke-limits " + a->stroke,
                       fmt::format("every stroke limit must be <= [device] stroke = {} mm",
                                   format_number(stroke * 1e3)));
    }
    // paa optimize's stages (studies/optimize.h optimizer_stage_settings).
    const StageSettings stages = optimizer_stage_settings(GlobalAlgorithm::kDirectL, a->seed,
                                                          a->evaluations, a->adaptive_evaluations);
    spec.fixed = stages.fixed;
    spec.adaptive = stages.adaptive;
    spec.robust_rounds = a->robust_rounds;
    std::string command = "paa tradeoffs";
    if (!a->problem_path.empty()) command += " " + a->problem_path;
    command += " --deceleration-limits " + a->deceleration + " --stroke-limits " + a->stroke +
               " --seed " + std::to_string(a->seed) + " --out " + a->out;
    spec.warnings = spec.problem.base.warnings;
    // Its evaluator's loops are split by MPI rank (optim/design_problem.h), but this command is
    // not rank-aware (every rank would lock and write the folder, and a rank refused the lock
    // would leave the others waiting): one process only, refused alike on every rank.
    if (process_count() > 1)
      throw std::runtime_error(fmt::format(
          "paa tradeoffs runs in one process, not on {} MPI ranks (under mpirun: paa sweep and "
          "paa optimize); run it without mpirun",
          process_count()));
    std::fprintf(stderr, "paa tradeoffs: %s, seed %lu, %zu points\n", spec.problem.source.c_str(),
                 a->seed, spec.deceleration_limits.size() + spec.stroke_limits.size());
    const TradeoffResult r = run_study_command(
        "tradeoffs", spec, a->out, static_cast<int>(a->threads),
        [&](const TradeoffSpec& s) { check_tradeoffs_work(s, a->threads, a->force); },
        run_tradeoffs,
        [&](const TradeoffResult& result, const std::string& dir) {
          write_tradeoffs(result, dir, a->plots, command);
        });
    std::printf("paa tradeoffs: wrote %s/tradeoffs.md, tradeoffs.csv, tradeoffs.json, designs/%s\n",
                a->out.c_str(),
                a->plots ? ", tradeoffs_deceleration.png, tradeoffs_stroke.png" : "");
    bool any = false;
    for (const TradeoffPoint& p : r.points) any = any || p.fixed.feasible || p.adaptive.feasible;
    if (!any) command_exit_code() = exit_code(ExitCode::kNegative);
  });
}

}  // namespace paa
