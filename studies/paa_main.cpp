// paa: the command line of the PAA Suite. One subcommand per study; `paa --help` lists them.
#include <cstdio>
#include <exception>

#include "studies/commands.h"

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
  paa::register_force_ref_scan(app);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "paa: error: %s\n", e.what());
    return 1;
  }
  return 0;
}
