// thresholds_command.cpp: `paa thresholds STUDY.toml [--out DIR] [--threads N] [--force]`
// (studies/thresholds.h): the study read, its warnings and size, the run, the files
// (app/thresholds_report.h) into a locked output folder written all at once.
#include <cstdio>
#include <memory>
#include <string>

#include "app/cli_checks.h"
#include "app/commands.h"
#include "app/study_command.h"
#include "app/thresholds_report.h"
#include "studies/thresholds.h"

namespace paa {
namespace {

struct ThresholdsArgs {
  std::string study;
  std::vector<std::string> sets;  // --set table.key=value (core/overrides.h)
  std::string out = "out/thresholds";
  int threads = 0;  // 0: every core
  bool force = false;
};

int thresholds_command(const ThresholdsArgs& a) {
  const ThresholdsResult result = run_study_command(
      "thresholds", read_thresholds(a.study, parse_overrides(a.sets)), a.out, a.threads,
      [&a](const ThresholdsSpec& s) { check_thresholds_work(s, a.threads, a.force); },
      run_thresholds, write_thresholds);
  std::printf("paa thresholds: %zu cells, %ld simulations; %s/thresholds.csv, thresholds.md\n",
              result.cells.size(), result.simulations, a.out.c_str());
  return exit_code(ExitCode::kDone);
}

}  // namespace

void register_thresholds(CLI::App& app) {
  auto* cmd = app.add_subcommand(
      "thresholds", "Optimal relay force_ref (and hysteresis) per body mass and impact speed");
  auto args = std::make_shared<ThresholdsArgs>();
  add_set_option(cmd, &args->sets, "study file");
  cmd->add_option("study", args->study, "study TOML file ([thresholds] and config tables)")
      ->required();
  cmd->add_option("--out", args->out, "output folder")->capture_default_str();
  cmd->add_option("--threads", args->threads, "worker threads (default: all cores)")
      ->check(threads_check());
  cmd->add_flag("--force", args->force, "start a table estimated to run longer than 30 min");
  cmd->callback([args] { command_exit_code() = thresholds_command(*args); });
}

}  // namespace paa
