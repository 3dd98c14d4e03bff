// study_command.h: the steps every study command takes once its spec is read (app/*_command.cpp):
// the spec's warnings on stderr, the size check before work, the output folder locked
// (app/output_folder.h), the job run with progress on the terminal (app/terminal_context.h),
// its files written into the staging folder and moved in together.
#pragma once

#include <cstdio>
#include <string>

#include "app/output_folder.h"
#include "app/terminal_context.h"

namespace paa {

// `name` ("thresholds") names the command in messages ("paa thresholds: warning: ...") and the
// output folder's owner; check(spec) throws to refuse the job (work_estimate.h); run(spec,
// context) is the job; write(result, dir) its writer. Returns the result.
template <class Spec, class Check, class Run, class Write>
auto run_study_command(const std::string& name, const Spec& spec, const std::string& out,
                       int threads, Check&& check, Run&& run, Write&& write) {
  for (const std::string& w : spec.warnings)
    std::fprintf(stderr, "paa %s: warning: %s\n", name.c_str(), w.c_str());
  check(spec);
  OutputFolder folder(out, name);
  TerminalContext terminal(static_cast<unsigned>(threads));
  const auto result = run(spec, terminal.context());
  terminal.finish();
  write(result, folder.staging());
  folder.commit();
  return result;
}

}  // namespace paa
