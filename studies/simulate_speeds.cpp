// simulate_speeds.cpp: one impact design at many speeds (simulate_speeds.h).
#include "studies/simulate_speeds.h"

#include <fmt/format.h>

#include "core/input_error.h"
#include "core/parameters.h"
#include "core/relay_controller.h"
#include "core/simulate.h"
#include "core/text.h"

namespace paa {

std::vector<double> parse_speed_range(const std::string& text) {
  const std::vector<double> speeds = parse_start_stop_count(text, "--speeds");
  const ParameterSpec& spec = *find_parameter("test.speed");
  for (double v : {speeds.front(), speeds.back()}) {
    if (std::string rule = physical_rule(spec, v); !rule.empty())
      throw InputError(fmt::format("--speeds {}: {} m/s: {}", text, format_number(v), rule));
  }
  return speeds;
}

void check_speeds_setup(const SimulateSetup& setup) {
  if (setup.config.drive.kind != DriveKind::kImpact) {
    throw InputError(
        fmt::format("{}: --speeds needs an impact drive ([test] drive = \"impact\"), "
                    "got \"{}\"",
                    setup.config.source, drive_name(setup.config.drive.kind)));
  }
}

SimulateSpeedsResult run_simulate_speeds(const SimulateSetup& setup,
                                         const std::vector<double>& speeds,
                                         const JobContext& context) {
  check_speeds_setup(setup);
  SimulateSpeedsResult out;
  for (double v : speeds) {
    Scenario sc = setup.scenario;
    sc.drive.impact.speed = v;
    SpeedRun run;
    run.speed = v;
    run.force_ref = scheduled_force_ref(sc.controller, v);
    run.result = simulate(sc, setup.options);
    out.runs.push_back(std::move(run));
    context.report("paa simulate --speeds", static_cast<long>(out.runs.size()),
                   static_cast<long>(speeds.size()));
  }
  return out;
}

int simulate_speeds_exit_code(const SimulateSpeedsResult& result) {
  int code = 0;
  for (const SpeedRun& run : result.runs) {
    if (!run.result.ok()) {
      code = 2;
    } else if (!stopped_the_body(run.result.outcome) && code == 0) {
      code = 3;
    }
  }
  return code;
}

}  // namespace paa
