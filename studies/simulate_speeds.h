// simulate_speeds.h: `paa simulate CONFIG --speeds START:STOP:COUNT` (issue 12 item 3), one
// impact design run at many impact speeds in one call, as a job (issue 10): run_simulate_speeds
// (setup and speeds to the runs: no file, no stderr); what is written of it is
// app/simulate_speeds_report.h, the command app/simulate_command.cpp.
//
// Contract: the config's drive must be an impact (its mass and max_time are kept, the speed
// replaced); with [controller.force_ref_schedule] each speed runs at the scheduled threshold
// (core/relay_controller.h scheduled_force_ref, at the measured speed v (1 + speed_error)).
// Exit code (simulate_speeds_exit_code) 0 every impact stopped the body, 3 one bottomed out or
// hit its time limit, 2 one failed. A bad range or a non-impact config: InputError naming the
// flag or the file, before any work.
#pragma once

#include <string>
#include <vector>

#include "studies/job_context.h"
#include "studies/simulate_job.h"

namespace paa {

// "1:5:9" -> 1, 1.5, ..., 5 (COUNT >= 1; COUNT = 1 needs START = STOP); each speed in the
// registry's range of test.speed. Throws InputError naming --speeds.
std::vector<double> parse_speed_range(const std::string& text);

// Throws InputError naming the config file when its drive is not an impact.
void check_speeds_setup(const SimulateSetup& setup);

struct SpeedRun {
  double speed = 0.0;      // [m/s] impact speed
  double force_ref = 0.0;  // [N] the threshold it ran at (scheduled or fixed)
  SimulationResult result;
};

struct SimulateSpeedsResult {
  std::vector<SpeedRun> runs;  // in the order of the speeds
};

// Each speed simulated with the setup's scenario and options, in order (progress: stage
// "paa simulate --speeds", one step per speed). Checks the setup first (check_speeds_setup).
SimulateSpeedsResult run_simulate_speeds(const SimulateSetup& setup,
                                         const std::vector<double>& speeds,
                                         const JobContext& context = {});
int simulate_speeds_exit_code(const SimulateSpeedsResult& result);

}  // namespace paa
