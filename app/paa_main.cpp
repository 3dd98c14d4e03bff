// paa: the command line of the PAA Suite. One subcommand per study; `paa --help` lists them.
#include <cstdio>
#include <exception>
#include <new>
#include <string>

#include "app/cli_checks.h"
#include "app/commands.h"
#include "app/output_folder.h"
#include "core/distributed.h"
#include "core/version.h"

int main(int argc, char** argv) {
  // MPI runs (paa sweep and paa optimize under mpirun): initialised for the whole process,
  // finalised on exit; nothing without MPI (core/distributed.h).
  paa::ProcessSession session(&argc, &argv);
  // Who holds an output folder's lock (app/output_folder.h): this command line.
  std::string command_line;
  for (int i = 0; i < argc; ++i) command_line += (i ? " " : "") + std::string(argv[i]);
  paa::set_run_description(command_line);
  CLI::App app{"PAA Suite: simulate, optimise, study and diagnose pneumatic adaptive absorbers"};
  app.require_subcommand(1);
  paa::register_simulate(app);
  paa::register_optimize(app);
  paa::register_paper(app);
  paa::register_sweep(app);
  paa::register_thresholds(app);
  paa::register_sensitivity(app);
  paa::register_diagnose(app);
  paa::register_diagnosis_proof(app);
  paa::register_diagnosis_fdr(app);
  paa::register_force_ref_scan(app);
  paa::register_tradeoffs(app);
  paa::register_replay(app);
  app.set_version_flag("--version", paa::version_line());
  app.footer(std::string("\n") + paa::kExitCodeRule + "\n");  // the one rule (cli_checks.h)
  // Every command's --help ends with the same rule (a command with a footer of its own keeps it).
  for (CLI::App* sub : app.get_subcommands({}))
    if (sub->get_footer().empty()) sub->footer(std::string("\n") + paa::kExitCodeRule + "\n");
  // The first word that is not a flag names the command: an unknown one is said as such
  // (CLI11 alone would answer "A subcommand is required").
  if (argc > 1 && argv[1][0] != '-') {
    const std::string word = argv[1];
    bool known = false;
    std::string commands;
    for (const CLI::App* sub : app.get_subcommands({})) {
      known = known || sub->get_name() == word;
      commands += (commands.empty() ? "" : ", ") + sub->get_name();
    }
    if (!known) {
      std::fprintf(stderr, "paa: error: unknown command '%s' (the commands: %s; paa --help)\n",
                   word.c_str(), commands.c_str());
      return paa::exit_code(paa::ExitCode::kRefused);
    }
  }
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e);
    return paa::exit_code(code == 0 ? paa::ExitCode::kDone
                                    : paa::ExitCode::kRefused);  // --help is not an error
  } catch (const std::bad_alloc&) {
    std::fprintf(stderr,
                 "paa: error: out of memory (std::bad_alloc): the job is larger than this "
                 "machine's memory; make the study, grid, sample count or --points smaller\n");
    return paa::exit_code(paa::ExitCode::kRefused);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "paa: error: %s\n", paa::with_final_names(e.what()).c_str());
    return paa::exit_code(paa::ExitCode::kRefused);
  }
  return paa::command_exit_code();
}
