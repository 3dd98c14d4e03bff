// force_ref_scan_command.cpp: `paa force-ref-scan [PROBLEM.toml] [--out DIR] [--no-plots]`
// (studies/force_ref_scan.h): the problem read, the scan run, its files
// (app/force_ref_scan_report.h) into a locked output folder written all at once.
#include <cstdio>
#include <memory>
#include <string>

#include "app/cli_checks.h"
#include "app/commands.h"
#include "app/force_ref_scan_report.h"
#include "app/output_folder.h"
#include "app/terminal_context.h"
#include "studies/force_ref_scan.h"

namespace paa {
namespace {

struct ForceRefScanArgs {
  std::string problem_path;       // empty: the issue-3 problem with the ideal relay
  std::vector<std::string> sets;  // --set table.key=value (core/overrides.h)
  std::string out = "out/force-ref-scan";
  bool plots = true;
};

void force_ref_scan_command(const ForceRefScanArgs& a) {
  const DesignProblem problem =
      load_design_problem_or(a.problem_path, parse_overrides(a.sets), ideal_relay_design_problem);
  std::string command = "paa force-ref-scan";
  if (!a.problem_path.empty()) command += " " + a.problem_path;
  command += " --out " + a.out;
  OutputFolder folder(a.out, "force-ref-scan");  // locked before the work, written at the end
  TerminalContext terminal(1);
  const ForceRefScan scan = run_force_ref_scan(problem, ForceRefScanSettings{}, terminal.context());
  terminal.finish();
  for (const std::string& e : write_force_ref_scan(scan, folder.staging(), {a.plots, command}))
    std::fprintf(stderr, "paa force-ref-scan: warning: plots: %s\n", e.c_str());
  folder.commit();
  std::printf(
      "paa force-ref-scan: wrote %s/force_ref_scan.md, force_ref_scan.csv, "
      "force_ref_scan_full.csv, force_ref_scan_boundary.csv%s\n",
      a.out.c_str(), a.plots ? ", force_ref_scan.png, force_ref_scan_boundary.png" : "");
}

}  // namespace

void register_force_ref_scan(CLI::App& app) {
  auto args = std::make_shared<ForceRefScanArgs>();
  CLI::App* cmd = app.add_subcommand(
      "force-ref-scan",
      "the optimiser's force_ref scan through the valve-opening boundary, both paths (issue 9)");
  add_set_option(cmd, &args->sets, "problem file (or the built-in problem)");
  cmd->add_option(
      "problem", args->problem_path,
      "problem file (TOML, as paa optimize); default: the issue-3 problem with the ideal relay");
  cmd->add_option("--out", args->out, "output folder")->capture_default_str();
  cmd->add_flag("--no-plots{false}", args->plots, "skip the PNG plots");
  cmd->callback([args] { force_ref_scan_command(*args); });
}

}  // namespace paa
