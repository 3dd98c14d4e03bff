// work_estimate.h: sizes checked before long work starts.
//
// Contract: a command that runs many simulations estimates its wall time before it starts
// (simulations x the measured time of one run of its base design / threads) and refuses a job
// estimated above kForceAboveSeconds unless --force is given; the message states the estimate
// and how it was made, e.g.
//   "paa sweep: 2.1e+06 simulations, about 3.4 h (one run of the base design took 11.7 ms,
//    on 2 threads): more than 30 min; rerun with --force to start it".
// A job above a hard count limit (the memory it would need) is refused whatever the flags.
// Assumed: the base design's run time is representative of the study's runs (a sweep's points
// may take longer or shorter: the estimate is an order of magnitude, and says so).
#pragma once

#include <string>

#include "core/config.h"
#include "core/simulate.h"

namespace paa {

constexpr double kForceAboveSeconds = 1800.0;  // [s] longer jobs need --force

// [s] wall time of one simulation of `config` with `options` (the fastest of a few runs when it
// is short; at least 1 us). A run that fails or throws counts with the time it took.
double time_one_simulation(const Config& config, const SimulationOptions& options);

// Throws std::invalid_argument (naming `command`, the count and the estimate) when
// simulations * seconds_per_run / threads > kForceAboveSeconds and !force.
void check_work(const std::string& command, double simulations, double seconds_per_run, int threads,
                bool force);

// A duration for a human: "42 s", "12 min", "3.4 h".
std::string human_duration(double seconds);

}  // namespace paa
