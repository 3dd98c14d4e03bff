// sensitivity_command.cpp: `paa sensitivity STUDY.toml [--out DIR] [--threads N] [--force]`
// (studies/sensitivity.h): the study read, its warnings and size, the run, the files
// (app/sensitivity_report.h) into a locked output folder written all at once.
#include <cstdio>
#include <memory>
#include <string>

#include "app/cli_checks.h"
#include "app/commands.h"
#include "app/sensitivity_report.h"
#include "app/study_command.h"
#include "studies/sensitivity.h"

namespace paa {
namespace {

struct SensitivityArgs {
  std::string study;
  std::vector<std::string> sets;  // --set table.key=value (core/overrides.h)
  std::string out = "out/sensitivity";
  int threads = 0;  // 0: every core
  bool force = false;
};

int sensitivity_command(const SensitivityArgs& a) {
  const SensitivitySpec spec = read_sensitivity(a.study, parse_overrides(a.sets));
  if (spec.global) {
    std::printf(
        "paa sensitivity: global seed %llu (Morris), %llu (Saltelli), %llu (Morris mu* "
        "bootstrap)\n",
        static_cast<unsigned long long>(spec.morris.seed),
        static_cast<unsigned long long>(spec.saltelli.seed),
        static_cast<unsigned long long>(spec.morris_bootstrap.seed));
  }
  run_study_command(
      "sensitivity", spec, a.out, a.threads,
      [&a](const SensitivitySpec& s) { check_sensitivity_work(s, a.threads, a.force); },
      run_sensitivity, write_sensitivity);
  std::printf("paa sensitivity: %s/sensitivity.md, local.csv%s\n", a.out.c_str(),
              spec.global ? ", global_morris.csv, global_sobol.csv" : "");
  return exit_code(ExitCode::kDone);
}

}  // namespace

void register_sensitivity(CLI::App& app) {
  auto* cmd = app.add_subcommand("sensitivity",
                                 "Local (CVODES / finite differences) and global (Morris, Sobol) "
                                 "sensitivity tables of a design point");
  auto args = std::make_shared<SensitivityArgs>();
  add_set_option(cmd, &args->sets, "study file");
  cmd->add_option("study", args->study, "study TOML file ([sensitivity] and config tables)")
      ->required();
  cmd->add_option("--out", args->out, "output folder")->capture_default_str();
  cmd->add_option("--threads", args->threads, "worker threads (default: all cores)")
      ->check(threads_check());
  cmd->add_flag("--force", args->force, "start a study estimated to run longer than 30 min");
  cmd->callback([args] { command_exit_code() = sensitivity_command(*args); });
}

}  // namespace paa
