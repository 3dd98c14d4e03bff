// diagnosis_fdr_command.cpp: `paa diagnosis-fdr [--out DIR] [--sets N] [--seed N] [--threads N]`
// (studies/diagnosis_fdr.h): the output folder locked, the study run with its lines on the
// terminal, fdr.csv and fdr.md (app/diagnosis_fdr_report.h) written all at once.
#include <cstdio>
#include <memory>
#include <string>

#include "app/cli_checks.h"
#include "app/commands.h"
#include "app/diagnosis_fdr_report.h"
#include "app/output_folder.h"
#include "app/terminal_context.h"

namespace paa {

namespace {
void run_command(const FdrSpec& spec, const std::string& out) {
  OutputFolder folder(out, "diagnosis-fdr");
  std::fprintf(stderr, "paa diagnosis-fdr: seed %lu, %d + %d sets\n", spec.seed, spec.sets,
               spec.sets);
  TerminalContext terminal(static_cast<unsigned>(spec.threads));
  const FdrResult r = run_diagnosis_fdr(spec, terminal.context());
  terminal.finish();
  folder.write("fdr.csv", fdr_csv(r));
  folder.write("fdr.md", fdr_markdown(r));
  folder.commit();
  std::printf("%s/fdr.md\n", out.c_str());
}
}  // namespace

void register_diagnosis_fdr(CLI::App& app) {
  auto spec = std::make_shared<FdrSpec>();
  auto out = std::make_shared<std::string>("out/diagnosis-fdr");
  CLI::App* cmd = app.add_subcommand(
      "diagnosis-fdr", "False-discovery rate of `paa diagnose` on sets with stand nuisances");
  cmd->add_option("--out", *out, "output folder")->capture_default_str();
  cmd->add_option("--sets", spec->sets, "sets of each kind (no-effect, single-effect)")
      ->check(CLI::Range(1, 1000))
      ->capture_default_str();
  cmd->add_option("--seed", spec->seed, "seed of the first set (set k uses seed + k)")
      ->check(seed_check())
      ->capture_default_str();
  cmd->add_option("--threads", spec->threads, "parallel simulations")
      ->check(threads_check())
      ->capture_default_str();
  cmd->callback([spec, out]() { run_command(*spec, *out); });
}

}  // namespace paa
