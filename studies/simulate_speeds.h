// simulate_speeds.h: `paa simulate CONFIG --speeds START:STOP:COUNT` (issue 12 item 3), one
// impact design run at many impact speeds in one call.
//
// Contract: the config's drive must be an impact (its mass and max_time are kept, the speed
// replaced); with [controller.force_ref_schedule] each speed runs at the scheduled threshold
// (core/relay_controller.h scheduled_force_ref, at the measured speed v (1 + speed_error)).
// Writes DIR/speeds.csv (one row per speed: speed, force_ref, outcome, stroke_used,
// peak_deceleration, absorbed_fraction, force_stroke_efficiency, peak_pressure, valve_switches;
// SI units, empty cells for undefined figures) and DIR/summary.json, all at once
// (studies/output_folder.h), and a table on `out`. Exit code 0 every impact stopped the body,
// 3 one bottomed out or hit its time limit, 2 one failed. A bad range or a non-impact config:
// InputError naming the flag or the file, nothing written.
#pragma once

#include <iosfwd>
#include <string>
#include <vector>

#include "studies/simulate_job.h"

namespace paa {

// "1:5:9" -> 1, 1.5, ..., 5 (COUNT >= 1; COUNT = 1 needs START = STOP); each speed in the
// registry's range of test.speed. Throws InputError naming --speeds.
std::vector<double> parse_speed_range(const std::string& text);

int run_simulate_speeds(const SimulateArgs& args, const std::vector<double>& speeds,
                        std::ostream& out);

}  // namespace paa
