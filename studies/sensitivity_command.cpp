// sensitivity_command.cpp: `paa sensitivity STUDY.toml [--out DIR] [--threads N] [--force]`
// (studies/sensitivity.h): the study read, its warnings and size, the run, the files
// (studies/sensitivity_report.h) into a locked output folder written all at once.
#include <cstdio>
#include <memory>
#include <string>

#include "studies/cli_checks.h"
#include "studies/commands.h"
#include "studies/output_folder.h"
#include "studies/sensitivity.h"
#include "studies/sensitivity_report.h"
#include "studies/terminal_context.h"

namespace paa {
namespace {

struct SensitivityArgs {
  std::string study;
  std::string out = "out/sensitivity";
  int threads = 0;  // 0: every core
  bool force = false;
};

int sensitivity_command(const SensitivityArgs& a) {
  const SensitivitySpec spec = read_sensitivity(a.study);
  for (const std::string& w : spec.warnings)
    std::fprintf(stderr, "paa sensitivity: warning: %s\n", w.c_str());
  check_sensitivity_work(spec, a.threads, a.force);
  OutputFolder folder(a.out, "sensitivity");
  if (spec.global) {
    std::printf("paa sensitivity: global seed %llu (Morris), %llu (Saltelli)\n",
                static_cast<unsigned long long>(spec.morris.seed),
                static_cast<unsigned long long>(spec.saltelli.seed));
  }
  TerminalContext terminal(static_cast<unsigned>(a.threads));
  const SensitivityResult result = run_sensitivity(spec, terminal.context());
  terminal.finish();
  write_sensitivity(result, folder.staging());
  folder.commit();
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
  cmd->add_option("study", args->study, "study TOML file ([sensitivity] and config tables)")
      ->required();
  cmd->add_option("--out", args->out, "output folder")->capture_default_str();
  cmd->add_option("--threads", args->threads, "worker threads (default: all cores)")
      ->check(threads_check());
  cmd->add_flag("--force", args->force, "start a study estimated to run longer than 30 min");
  cmd->callback([args] { command_exit_code() = sensitivity_command(*args); });
}

}  // namespace paa
