// work_estimate.cpp: estimates of long jobs (work_estimate.h).
#include "studies/work_estimate.h"

#include <fmt/format.h>

#include <algorithm>
#include <stdexcept>

#include "core/input_error.h"
#include "core/scenario.h"
#include "core/timer.h"

namespace paa {

double time_one_simulation(const Config& config, const SimulationOptions& options) {
  double best = 1e300;
  for (int run = 0; run < 3; ++run) {
    const Stopwatch clock;
    try {
      simulate(make_scenario(config), options);
    } catch (const std::exception&) {
    }
    const double dt = clock.seconds();
    best = std::min(best, dt);
    if (dt > 0.05) break;  // long enough to be measured once
  }
  return std::max(best, 1e-6);
}

std::string human_duration(double seconds) {
  if (seconds < 120) return fmt::format("{:.0f} s", seconds);
  if (seconds < 7200) return fmt::format("{:.0f} min", seconds / 60);
  if (seconds < 172800) return fmt::format("{:.1f} h", seconds / 3600);
  return fmt::format("{:.1f} days", seconds / 86400);
}

void check_work(const std::string& command, double simulations, double seconds_per_run, int threads,
                bool force) {
  const double estimate = simulations * seconds_per_run / std::max(threads, 1);
  if (estimate <= kForceAboveSeconds || force) return;
  throw InputError(fmt::format(
      "{}: {:.3g} simulations, about {} (one run of the base design took {:.3g} ms, on {} "
      "thread(s); an estimate: other runs may be faster or slower): more than {}; rerun with "
      "--force to start it, or make the job smaller",
      command, simulations, human_duration(estimate), 1e3 * seconds_per_run, threads,
      human_duration(kForceAboveSeconds)));
}

}  // namespace paa
