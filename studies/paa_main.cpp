// paa: the command line of the PAA Suite. One subcommand per study; `paa --help` lists them.
#include <cstdio>
#include <exception>
#include <new>
#include <string>

#include "studies/cli_checks.h"
#include "studies/commands.h"
#include "studies/output_folder.h"

#ifdef PAA_WITH_MPI
#include <mpi.h>
// MPI runs (paa sweep under mpirun): initialised for the whole process, finalised on exit.
// PMPI_ names (the standard profiling entry points): Debian's sequential MUMPS, linked through
// Ipopt, exports fake MPI_Init / MPI_Comm_rank / MPI_Finalize that would shadow OpenMPI's.
struct MpiSession {
  MpiSession(int* argc, char*** argv) { PMPI_Init(argc, argv); }
  ~MpiSession() { PMPI_Finalize(); }
};
#endif

int main(int argc, char** argv) {
#ifdef PAA_WITH_MPI
  MpiSession mpi_session(&argc, &argv);
#endif
  // Who holds an output folder's lock (studies/output_folder.h): this command line.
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
  // Exit codes: 0 done; 1 bad input (a flag, a file, an output folder) or an error, with a
  // message naming it; 2 a simulation failed (simulate, paper); 3 simulate: the impact bottomed
  // out or hit its time limit, optimize: an infeasible problem; 4 no feasible design (optimize).
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e);
    return code == 0 ? 0 : 1;  // --help is not an error; every refused flag is exit code 1
  } catch (const std::bad_alloc&) {
    std::fprintf(stderr,
                 "paa: error: out of memory (std::bad_alloc): the job is larger than this "
                 "machine's memory; make the study, grid, sample count or --points smaller\n");
    return 1;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "paa: error: %s\n", paa::with_final_names(e.what()).c_str());
    return 1;
  }
  return paa::command_exit_code();
}
