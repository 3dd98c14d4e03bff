// paper_command.cpp: `paa paper [--out DIR] [--rtol X] [--points N] [--no-cross-check]
// [--no-plots]` (studies/paper.h): the flags checked, the output folder locked before any work,
// the tests run with progress on the terminal, the files (app/paper_report.h) written all at
// once (app/output_folder.h), the summary on stdout, exit code 2 when a simulation failed.
#include <iostream>
#include <memory>
#include <string>

#include "app/cli_checks.h"
#include "app/commands.h"
#include "app/output_folder.h"
#include "app/paper_report.h"
#include "app/terminal_context.h"

namespace paa {
namespace {

struct PaperArgs {
  std::string out_dir = "out/paper";
  PaperSpec spec;
  bool plots = true;
};

int paper_command(const PaperArgs& a) {
  check_paper_spec(a.spec);
  // Locked before any work, written all at once at the end (app/output_folder.h).
  OutputFolder folder(a.out_dir, "paper");
  TerminalContext terminal(1);
  const PaperResult result = run_paper(a.spec, terminal.context());
  terminal.finish();
  const std::vector<std::string> plot_errors =
      write_paper(result, folder.staging(), a.out_dir, a.plots);
  folder.commit();
  std::cout << paper_summary(result, a.out_dir, a.plots);
  for (const std::string& e : plot_errors) std::cerr << "paa paper: warning: plot: " << e << "\n";
  return paper_exit_code(result);
}

}  // namespace

void register_paper(CLI::App& app) {
  auto args = std::make_shared<PaperArgs>();
  CLI::App* cmd =
      app.add_subcommand("paper", "Reproduce the paper's Figures 9-12 (2 cycles per test)");
  cmd->add_option("--out", args->out_dir, "output folder")->capture_default_str();
  cmd->add_option("--rtol", args->spec.rtol, "relative tolerance of both paths")
      ->check(rtol_check())
      ->capture_default_str();
  cmd->add_option("--points", args->spec.points, "trajectory samples per test CSV")
      ->check(count_check(1, 1'000'000))
      ->capture_default_str();
  cmd->add_flag("--no-cross-check{false}", args->spec.cross_check, "skip the CVODE re-runs");
  cmd->add_flag("--no-plots{false}", args->plots, "skip the PNG plots");
  cmd->callback([args]() { command_exit_code() = paper_command(*args); });
}

}  // namespace paa
