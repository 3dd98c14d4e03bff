// paa: the command line of the PAA Suite. One subcommand per study; `paa --help` lists them.
#include <cstdio>
#include <exception>

#include "studies/commands.h"

int main(int argc, char** argv) {
  CLI::App app{"PAA Suite: simulate, optimise, study and diagnose pneumatic adaptive absorbers"};
  app.require_subcommand(1);
  paa::register_simulate(app);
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
